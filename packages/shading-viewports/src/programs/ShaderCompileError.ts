import type { ShadingModel } from '../models/shadingModels';

/** Which step of building a shader program failed; `binding`: it linked, but its names do not match its bindings. */
export type ShaderStage = 'vertex' | 'fragment' | 'link' | 'include' | 'binding';

/** A place in the user's own source that the driver's log points at: the stage, the line (1-based) and the message. */
export interface ShaderMark {
  stage: 'vertex' | 'fragment';
  line: number;
  message: string;
}

/**
 * A student shader (the `shaders` prop) that did not compile or link; `code` is `'SHADER_COMPILE'` (and
 * `'SHADER_BINDING'` for its subclass `ShaderBindingError`). The message is what the viewport shows: the driver's log,
 * line numbers counted in the user's own source, and the lines it points at.
 */
export class ShaderCompileError extends Error {
  /** Stable error code. */
  readonly code: 'SHADER_COMPILE' | 'SHADER_BINDING' = 'SHADER_COMPILE';
  override readonly name: string = 'ShaderCompileError';
  /** The viewport's shading model. */
  readonly model: ShadingModel;
  /** The step that failed. */
  readonly stage: ShaderStage;
  /** The driver's info log as it came (for `include`, the missing file; for `binding`, one line per problem). */
  readonly log: string;
  /** The lines of the user's own sources the log points at (numbered as the user wrote them, whatever is put in front). */
  readonly marks: readonly ShaderMark[];

  constructor(
    model: ShadingModel,
    stage: ShaderStage,
    log: string,
    message: string,
    marks: readonly ShaderMark[] = [],
  ) {
    super(message);
    this.model = model;
    this.stage = stage;
    this.log = log;
    this.marks = marks;
  }
}
