// shading-viewports/reference: a software rasteriser that draws what the component's shaders draw, in plain
// TypeScript, for reading and stepping through. Importing it runs nothing.
export { renderReference } from './renderReference';
export { renderReferenceFrame } from './renderReferenceFrame';
export type {
  InterpolationMode,
  NormalMatrixMode,
  ReferenceFrame,
  ReferenceMode,
  ReferenceOptions,
} from './referenceTypes';
export { rasterizeTriangle } from './rasterizeTriangle';
export type { FragmentCallback, PixelRectangle } from './rasterizeTriangle';
export { clipTriangle } from './clipTriangle';
export type { ClipVertex } from './clipTriangle';
export { perspectiveMatrix, referenceMatrices } from './referenceMatrices';
export type { ReferenceMatrices, ReferenceMatricesInput } from './referenceMatrices';
export { REFERENCE_SHADERS } from './referenceShaders';
export type { ReferenceShader, ReferenceUniforms } from './referenceShaders';
export { readMesh } from './readMesh';
export type { ReferenceMesh } from './readMesh';
