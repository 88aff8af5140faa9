// The diagnosis of a student's picture: the catalogue of the assignment's usual mistakes, each drawn by the reference
// renderer as a variant, and the variants' options (which of them a picture matches is grading/diagnose.ts). React-free; used by the grading CLI in Node, and
// usable from a browser page. Importing it runs nothing.
export { MISTAKE_CATALOGUE } from './mistakeCatalogue';
export { mistakeOptions } from './mistakeOptions';
export { variantShader } from './variantShader';
export { variantLighting } from './variantLighting';
export type { Mistake } from './Mistake';
export type { MistakeChoices } from './MistakeChoices';
export type { Diagnosis } from './Diagnosis';
export type { DiagnoseOptions } from './DiagnoseOptions';
