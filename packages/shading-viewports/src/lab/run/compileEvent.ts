import type { Problem } from '../../core/Problem';
import type { ShadingModel } from '../../models/shadingModels';
import type { ShaderCompileError } from '../../programs/ShaderCompileError';
import { NO_WEBGL } from './labMessages';

/** One error of a `compile` event: where it is (`stage`, `line` or null) and, beside its sentence, the problem's data. */
export interface CompileFailure {
  stage: ShaderCompileError['stage'];
  line: number | null;
  message: string;
  kind: Problem['kind'];
  name: string | null;
  severity: Problem['severity'];
  /** The driver's line, where `line` is another (a syntax error reported at the next statement). */
  reportedLine?: number;
}

/** The errors of a `compile` event: each problem with its line, or the error as a whole (a link error) without one. */
export function describeFailure(error: ShaderCompileError): CompileFailure[] {
  if (error.problems.length > 0)
    return error.problems.map((p) => ({
      stage: p.stage ?? error.stage,
      line: p.line,
      message: p.message,
      kind: p.kind,
      name: p.name,
      severity: p.severity,
      ...(p.reportedLine !== undefined && { reportedLine: p.reportedLine }),
    }));
  const kind = error.stage === 'vertex' || error.stage === 'fragment' ? 'compile' : error.stage;
  return [{ stage: error.stage, line: null, message: error.message, kind, name: null, severity: 'error' }];
}

/** `compile`: a model's program was compiled and drawn (`ok`), or failed, with its errors on the student's lines. */
export interface LabCompileEvent {
  model: ShadingModel;
  ok: boolean;
  /** Each problem: `stage`, `line` (or null) and `message`, with its `kind`, `name` and `severity` beside them. */
  errors: CompileFailure[];
}

/** The `compile` event of a model that cannot run here: the page has no WebGL. */
export function noWebglEvent(model: ShadingModel): LabCompileEvent {
  return {
    model,
    ok: false,
    errors: [{ stage: 'link', line: null, message: NO_WEBGL, kind: 'link', name: null, severity: 'error' }],
  };
}
