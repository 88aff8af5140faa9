// Proves that a class with an endless loop and escaping links is graded by the packed CLI in Chromium without a hang
// or a leak (robustClass.ts), in the course folder with the packed package installed (courseFolder.globalSetup.ts).
import { cli, courseFolder } from './courseFolder';
import { describeRobustClass } from './robustClass';

describeRobustClass(courseFolder, cli);
