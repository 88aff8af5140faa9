// shading-viewports/testing: helpers for a user's own Playwright suite, e.g. grading a student's shader against the
// reference renderer in CI. Importing it runs nothing, and it needs no @playwright/test at run time.
export { waitForShadingReady } from './waitForShadingReady';
export type { WaitOptions } from './waitForShadingReady';
export { readViewportPixels } from './readViewportPixels';
export { compareWithReference } from './compareWithReference';
export type { CompareOptions, PixelsLike, ReferenceComparison } from './compareWithReference';
export { referenceMask } from './referenceMask';
export type { ReferenceMaskOptions } from './referenceMask';
export { decodePng } from './decodePng';
export type { RgbaImage } from './decodePng';
export type { PageLike } from './PageLike';
