import type { Problem } from '../core/Problem';
import type { ShadingModel } from '../models/shadingModels';
import { SHADING_MODEL_LABELS } from '../models/shadingModels';
import { ShaderCompileError } from './ShaderCompileError';

/**
 * A student program that linked but cannot be fed: an active attribute or uniform that nothing provides, or one
 * bound to a value of another type. `code` is `'SHADER_BINDING'`, `stage` is `'binding'`, `log` one problem a line,
 * `problems` one per attribute or uniform (kind `binding`, its `name`, and the line that declares it when known).
 */
export class ShaderBindingError extends ShaderCompileError {
  override readonly code = 'SHADER_BINDING' as const;
  override readonly name = 'ShaderBindingError';

  constructor(model: ShadingModel, problems: readonly Problem[]) {
    const list = problems.map((p) => `- ${p.message}`).join('\n');
    super(
      model,
      'binding',
      problems.map((p) => p.message).join('\n'),
      `${SHADING_MODEL_LABELS[model]} shading: the program's attributes and uniforms do not match its bindings.\n\n${list}`,
      problems,
    );
  }
}
