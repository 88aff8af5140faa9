// The CLI's side of the grading config: the check is the grading core's (grading/), and its problems become the
// CLI's UsageError (exit code 2), one sentence a line.
import { checkBindings } from '../grading/checkBindings';
import { checkGradingConfig as checkConfig, type GradingConfig } from '../grading/checkGradingConfig';
import type { ConfigProblem } from '../grading/schema';
import type { ShaderBindings } from '../props/bindingVocabulary';

/** A mistake in how the CLI was called or configured: exit code 2, with this sentence. */
export class UsageError extends Error {
  override readonly name = 'UsageError';
}

/** The problems of a config as the CLI's UsageError: one sentence a line. */
export function usageError(problems: readonly ConfigProblem[]): UsageError {
  return new UsageError(problems.map((p) => p.message).join('\n'));
}

/** The `bindings` of a submission's bindings.json, checked (grading/checkBindings); a mistake is a UsageError. */
export function checkBindingsInput(where: string, input: unknown): ShaderBindings {
  const { bindings, problems } = checkBindings(where, input);
  if (!bindings) throw usageError(problems);
  return bindings;
}

/** A parsed grading config, checked by the grading core (grading/checkGradingConfig); every mistake is a UsageError. */
export function checkGradingConfig(
  input: unknown,
  directory: string,
  resolvePath: (file: string) => string,
): GradingConfig {
  const { config, problems } = checkConfig(input, directory, resolvePath);
  if (!config) throw usageError(problems);
  return config;
}
