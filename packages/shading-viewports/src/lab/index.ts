// shading-viewports/lab: the shader lab — students write their shaders in the page and see them beside the
// reference, with the difference, the grader's verdict and the reason. React; CodeMirror loads with the first lab.
export { ShaderLab } from './ShaderLab';
export type { ShaderLabProps } from './ShaderLab';
export { COMPILE_DELAY_MS } from './run/usePrograms';
export type { ShaderLabHandle } from './useLabHandle';
export type { LabCompileEvent } from './run/compileEvent';
export type { LabVerdictEvent } from './run/verdictEvent';
export type { LabState, LabScene, LabSources, LabConvention } from './state/LabState';
export type { LabInspection } from './inspect/inspectLabPixel';
// The grading core's verdict and limits, under the names the lab has always exported.
export type { SceneVerdict as LabVerdict, Tolerances as LabTolerances } from '../grading';
export { DEFAULT_TOLERANCES } from '../grading';
export { defaultLabState, completeLabState } from './state/completeLabState';
export { DEFAULT_LAB_SCENE } from './state/defaultLabState';
export { encodeLabState, decodeLabState } from './handIn/share/labLink';
export { submissionFiles, submissionZip } from './handIn/submission/submissionFiles';
export { readSubmissionFiles } from './handIn/submission/readSubmissionFiles';
export { readZip, writeZip } from './handIn/submission/zip';
export { starterSources, starterBindings, LAB_CONVENTIONS } from './state/starters';
/** The built-in models' GLSL as the files in shaders/ are written: a starting point for student shaders. */
export { BUILT_IN_SHADERS } from '../programs/shaderSources';
export { loadLabConfig } from './state/labConfig';
export type { LabConfig } from './state/labConfig';
export { readLabHash, followLabHash } from './page/labHash';
export { LAB_ELEMENT_NAME } from './element/defineShadingLabElement';
export { defineShadingLab } from './element/defineShadingLab';
