import type { Problem } from '../core/Problem';
import type { ShadingModel } from '../models/shadingModels';

/** Which step of building a shader program failed; `binding`: it linked, but its names do not match its bindings. */
export type ShaderStage = 'vertex' | 'fragment' | 'link' | 'include' | 'binding';

/** A place in the user's own source that the error points at: the stage, the line (1-based) and the message. */
export interface ShaderMark {
  stage: 'vertex' | 'fragment';
  line: number;
  message: string;
  /** `'warning'` for the driver's warnings (they do not stop the program), default: `'error'`. */
  severity?: 'error' | 'warning';
}

/**
 * A student shader (the `shaders` prop) that did not compile or link; `code` is `'SHADER_COMPILE'` (and
 * `'SHADER_BINDING'` for its subclass `ShaderBindingError`). The message is what the viewport shows: the driver's log,
 * line numbers counted in the user's own source, and the lines it points at. `problems` says the same as data.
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
  /** Each problem found, as data: its kind, stage, line in the user's own text, the name it is about and its sentence. */
  readonly problems: readonly Problem[];
  /** The problems that have a line of the user's own sources (numbered as the user wrote them). */
  readonly marks: readonly ShaderMark[];

  constructor(
    model: ShadingModel,
    stage: ShaderStage,
    log: string,
    message: string,
    problems: readonly Problem[] = [],
  ) {
    super(message);
    this.model = model;
    this.stage = stage;
    this.log = log;
    this.problems = problems;
    this.marks = problems.flatMap((p) =>
      p.stage !== null && p.line !== null
        ? [{ stage: p.stage, line: p.line, message: p.message, severity: p.severity }]
        : [],
    );
  }
}
