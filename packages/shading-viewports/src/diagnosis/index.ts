// The diagnosis of a student's picture: the catalogue of the assignment's usual mistakes, each drawn by the reference
// renderer as a variant, and which of them a picture matches. React-free; used by the grading CLI in Node, and
// usable from a browser page. Importing it runs nothing.
export { MISTAKE_CATALOGUE } from './mistakeCatalogue';
export { diagnose } from './diagnose';
export { mistakeOptions } from './mistakeOptions';
export { variantShader } from './variantShader';
export { variantLighting } from './variantLighting';
export { differencePicture } from './differencePicture';
export type { Mistake } from './Mistake';
export type { MistakeChoices } from './MistakeChoices';
export type { Diagnosis } from './Diagnosis';
export type { DiagnoseOptions } from './DiagnoseOptions';
