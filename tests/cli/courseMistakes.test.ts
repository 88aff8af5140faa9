// Proves that a class of one-mistake programs, graded by the packed CLI in Chromium, is diagnosed mistake by mistake
// (mistakesClass.ts), in the course folder with the packed package installed (courseFolder.globalSetup.ts).
import { cli, courseFolder } from './courseFolder';
import { describeMistakesClass } from './mistakesClass';

describeMistakesClass(courseFolder, cli);
