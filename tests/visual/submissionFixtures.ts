// The student programs of tests/fixtures/submissions as the `shaders` prop, read on the Node side the way the grading
// CLI reads a submission folder: each model's two files and the course config's bindings with the folder's own
// bindings.json over them. Not a test file.
import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';

export const SUBMISSIONS_DIR = 'tests/fixtures/submissions';

type Bindings = { attributes?: Record<string, unknown>; uniforms?: Record<string, unknown> };

/** A fixture submission's programs, per model, with their bindings. */
export function submissionShaders(name: string, models: readonly string[] = ['flat', 'gouraud', 'phong']) {
  const config = JSON.parse(readFileSync(join(SUBMISSIONS_DIR, 'grading.config.json'), 'utf8')) as {
    bindings: Bindings;
    models: Record<string, { vertex: string; fragment: string }>;
  };
  const ownFile = join(SUBMISSIONS_DIR, name, 'bindings.json');
  const own: Bindings = existsSync(ownFile) ? (JSON.parse(readFileSync(ownFile, 'utf8')) as Bindings) : {};
  const bindings = {
    attributes: { ...config.bindings.attributes, ...own.attributes },
    uniforms: { ...config.bindings.uniforms, ...own.uniforms },
  };
  const shaders: Record<string, { vertexShader: string; fragmentShader: string; bindings: Bindings }> = {};
  for (const model of models) {
    const files = config.models[model]!;
    shaders[model] = {
      vertexShader: readFileSync(join(SUBMISSIONS_DIR, name, files.vertex), 'utf8'),
      fragmentShader: readFileSync(join(SUBMISSIONS_DIR, name, files.fragment), 'utf8'),
      bindings,
    };
  }
  return shaders;
}
