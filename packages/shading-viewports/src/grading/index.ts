// The grading core, shared by the CLI (Node), the lab (a browser) and shading-viewports/testing: the config's schema
// and check, the tolerances, the mask, the comparison, the verdict, the merging of bindings, the diagnosis and the
// picture type. It imports no React and nothing of Node; a problem is data, never a thrown exit code.
export { checkGradingConfig, gradingJsonSchema } from './checkGradingConfig';
export type { CheckedGradingConfig, GradingConfig } from './checkGradingConfig';
export type { GradingScene, ModelFiles } from './configFields';
export { checkBindings } from './checkBindings';
export type { CheckedBindings } from './checkBindings';
export type { ConfigProblem, JsonSchema } from './schema';
export { DEFAULT_TOLERANCES, sameTriangleFor } from './tolerances';
export type { Tolerances } from './tolerances';
export { referenceMask } from './referenceMask';
export type { ReferenceMaskOptions } from './referenceMask';
export { compareWithReference } from './compareWithReference';
export { notJudgedReason } from './notJudgedReason';
export type { TooFewPixels } from './notJudgedReason';
export type { CompareOptions, PixelsLike, ReferenceComparison } from './compareWithReference';
export { differencePicture } from './differencePicture';
export { sceneVerdict } from './sceneVerdict';
export type { SceneVerdict } from './sceneVerdict';
export { mergeBindings } from './mergeBindings';
export { diagnose } from './diagnose';
export { describeDifference } from './describeDifference';
export type { RgbaImage } from './RgbaImage';
