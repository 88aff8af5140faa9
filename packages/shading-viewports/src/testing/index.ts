// shading-viewports/testing: helpers for a user's own Playwright suite, e.g. grading a student's shader against the
// reference renderer in CI. Importing it runs nothing, and it needs no @playwright/test at run time. The comparison,
// the mask and the picture type are the grading core's (grading/), the same the CLI and the lab judge with.
export { waitForShadingReady } from './waitForShadingReady';
export type { WaitOptions } from './waitForShadingReady';
export { readViewportPixels } from './readViewportPixels';
export { compareWithReference } from '../grading/compareWithReference';
export type { CompareOptions, PixelsLike, ReferenceComparison } from '../grading/compareWithReference';
export { referenceMask } from '../grading/referenceMask';
export type { ReferenceMaskOptions } from '../grading/referenceMask';
export { DEFAULT_TOLERANCES } from '../grading/tolerances';
export type { Tolerances } from '../grading/tolerances';
export { decodePng } from './decodePng';
export type { RgbaImage } from '../grading/RgbaImage';
export type { PageLike } from './PageLike';
