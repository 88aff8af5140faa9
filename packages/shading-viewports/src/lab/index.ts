// shading-viewports/lab: the shader lab — students write their shaders in the page and see them beside the
// reference, with the difference, the grader's verdict and the reason. React; CodeMirror loads with the first lab.
export { ShaderLab, COMPILE_DELAY_MS } from './ShaderLab';
export type { ShaderLabProps, ShaderLabHandle, LabCompileEvent, LabVerdictEvent } from './ShaderLab';
export type { LabState, LabScene, LabSources, LabConvention } from './LabState';
export type { LabInspection } from './inspectLabPixel';
export type { LabVerdict, LabTolerances } from './labVerdict';
export { DEFAULT_TOLERANCES } from './labVerdict';
export { defaultLabState, completeLabState } from './defaultLabState';
export { DEFAULT_LAB_SCENE } from './labDefaults';
export { encodeLabState, decodeLabState } from './share/labLink';
export { submissionFiles, submissionZip } from './submission/submissionFiles';
export { readSubmissionFiles } from './submission/readSubmissionFiles';
export { readZip, writeZip } from './submission/zip';
export { starterSources, starterBindings, LAB_CONVENTIONS } from './starters';
export { loadLabConfig } from './labConfig';
export type { LabConfig } from './labConfig';
export { readLabHash, followLabHash } from './page/labHash';
export { LAB_ELEMENT_NAME } from './element/defineShadingLabElement';
export { defineShadingLab } from './element/defineShadingLab';
