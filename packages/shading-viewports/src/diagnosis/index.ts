// The diagnosis of a student's picture: the catalogue of the assignment's usual mistakes, each drawn by the reference
// renderer as a variant, the variants' options, and the rule that says which candidate a picture proves (which of them a
// picture matches is grading/diagnose.ts; what differs when none is proved, grading/describeDifference.ts). React-free;
// used by the grading CLI in Node, and usable from a browser page. Importing it runs nothing.
export { MISTAKE_CATALOGUE } from './mistakeCatalogue';
export { mistakeOptions } from './mistakeOptions';
export { clearMatch } from './clearMatch';
export type { ClearMatch } from './clearMatch';
export { variantShader } from './variantShader';
export { variantLighting } from './variantLighting';
export type { Mistake } from './Mistake';
export type { MistakeChoices } from './MistakeChoices';
export type { Diagnosis } from './Diagnosis';
export type { DiagnoseOptions } from './DiagnoseOptions';
