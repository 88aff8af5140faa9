// Proves the recipes of docs/grading.md in each system's layout (gradingRecipes.ts), in the course folder with the
// packed package installed (courseFolder.globalSetup.ts).
import { describeRecipes } from './gradingRecipes';
import { courseFolder } from './courseFolder';

describeRecipes(courseFolder);
