// Proves the grading config's own models (docs/models.md) are read as the CLI and the lab read them: a module's model
// is registered before the check, so "models", "points" and the scenes' "uniforms" know it; a module that fails to
// load, exports no model or a model of another name is a sentence; a built-in model takes no module; and the lab's
// origin rule (lab/state/modelOrigins.ts) refuses a foreign config naming a module and a module of a foreign origin,
// unless the page allows that origin. It loads no real module (tests/cli/exampleModels.test.ts and
// tests/visual/modelOrigins.spec.ts do).
import { describe, expect, it } from 'vitest';
import { checkGradingConfig } from '../../packages/shading-viewports/src/grading/checkGradingConfig';
import { loadConfigModels, type ModuleLoader } from '../../packages/shading-viewports/src/grading/configModels';
import { foreignConfigSentence, labModuleLoader } from '../../packages/shading-viewports/src/lab/state/modelOrigins';

const GLSL = {
  vertexShader: 'void main() { gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }',
  fragmentShader: 'uniform float uBands;\nout vec4 fragColor;\nvoid main() { fragColor = vec4(uBands); }',
};
const definition = (name: string) => ({
  name,
  label: 'Cel',
  ...GLSL,
  uniforms: [{ name: 'uBands', type: 'float', value: 4 }],
  reference: { vertex: () => [], fragment: () => [0, 0, 0] as const },
});

/** A loader over an in-memory folder of modules: path → default export (or an Error to throw). */
function loader(files: Record<string, unknown>): ModuleLoader & { loaded: string[] } {
  const loaded: string[] = [];
  return {
    loaded,
    resolve: (module) => `/course/${module}`,
    load: async (path) => {
      loaded.push(path);
      const value = files[path];
      if (value instanceof Error) throw value;
      return { default: value };
    },
  };
}

const config = (models: Record<string, unknown>, scene: Record<string, unknown> = {}) => ({
  models,
  scenes: [{ mesh: 'sphere', width: 100, height: 100, ...scene }],
});

describe("a config's own models", () => {
  it("registers the module's model before the check: its entry, points and scene uniforms are taken", async () => {
    const input = {
      ...config(
        {
          phong: { vertex: 'p.vert', fragment: 'p.frag' },
          'cel-a': {
            module: 'cel.mjs',
            vertex: 'c.vert',
            fragment: 'c.frag',
            starters: { vertex: 's.vert', fragment: 's.frag' },
          },
        },
        { uniforms: { 'cel-a': { uBands: 3 } } },
      ),
      points: { 'cel-a': 5 },
    };
    const files = loader({ '/course/cel.mjs': definition('cel-a') });
    const { models, problems } = await loadConfigModels(input, files);
    expect(problems).toEqual([]);
    expect(models.map((m) => m.name)).toEqual(['cel-a']);
    expect(files.loaded).toEqual(['/course/cel.mjs']);
    const checked = checkGradingConfig(input, '/course', (file) => `/course/${file}`);
    expect(checked.problems).toEqual([]);
    expect(checked.config!.models['cel-a']).toEqual({
      vertex: 'c.vert',
      fragment: 'c.frag',
      module: '/course/cel.mjs',
      starters: { vertex: '/course/s.vert', fragment: '/course/s.frag' },
    });
    expect(checked.config!.points).toEqual({ 'cel-a': 5 });
    // Loading the same module again (a second config of the course) registers the same model: no problem.
    expect((await loadConfigModels(input, files)).problems).toEqual([]);
  });

  it('says in a sentence when a module fails to load, exports no model, or a model of another name', async () => {
    const input = config({
      'cel-b': { module: 'gone.mjs', vertex: 'a', fragment: 'b' },
      'cel-c': { module: 'number.mjs', vertex: 'a', fragment: 'b' },
      'cel-d': { module: 'other.mjs', vertex: 'a', fragment: 'b' },
      'cel-e': { module: 'bad.mjs', vertex: 'a', fragment: 'b' },
    });
    const { problems } = await loadConfigModels(
      input,
      loader({
        '/course/gone.mjs': new Error('Cannot find module /course/gone.mjs\n    at somewhere'),
        '/course/number.mjs': 42,
        '/course/other.mjs': definition('cel-other'),
        '/course/bad.mjs': { ...definition('cel-e'), label: '' },
      }),
    );
    expect(problems.map((p) => p.message)).toEqual([
      'models.cel-b: the module /course/gone.mjs cannot be loaded: Cannot find module /course/gone.mjs',
      'models.cel-c: the module /course/number.mjs: its default export must be a shading model or its definition, got 42',
      'models.cel-d: the module /course/other.mjs exports the model "cel-other"; name the entry after it',
      expect.stringMatching(/^models\.cel-e: the module \/course\/bad\.mjs: defineShadingModel "cel-e": label must be/),
    ]);
  });

  it('refuses a module for a built-in model, and names the way to give an unknown one', () => {
    const checked = checkGradingConfig(
      config({ phong: { module: 'p.mjs', vertex: 'a', fragment: 'b' }, sketchy: { vertex: 'a', fragment: 'b' } }),
      '/course',
      (f) => f,
    );
    expect(checked.problems.map((p) => p.message)).toEqual([
      'models.phong: phong is a built-in model, which takes no "module"',
      expect.stringContaining(`unknown shading model "sketchy"; use flat, gouraud, phong, blinn-phong`),
    ]);
    expect(checked.problems[1]!.message).toContain('or give a model of the course\'s own with its "module"');
  });
});

describe("the lab's origin rule for model modules", () => {
  const PAGE = 'https://course.example.org/lab.html';
  const json = config({ toon: { module: 'toon.mjs', vertex: 'a', fragment: 'b' } });

  it('refuses a config of another origin that names a module, unless the page allows that origin', () => {
    expect(foreignConfigSentence(json, 'https://course.example.org/grading.json', PAGE)).toBeNull();
    expect(foreignConfigSentence(json, 'https://evil.example.net/grading.json', PAGE)).toBe(
      "The grading config https://evil.example.net/grading.json is on another origin (https://evil.example.net) than this page (https://course.example.org) and names a model module (toon): a model's module runs as a script of this page, so the lab loads one only with a config of this page's own origin, or of an origin the page allows (allow-model-origins).",
    );
    expect(
      foreignConfigSentence(json, 'https://models.example.net/grading.json', PAGE, ['https://models.example.net/']),
    ).toBeNull();
    // A foreign config without a module is read as before (its scenes and tolerances are data).
    expect(
      foreignConfigSentence(config({ phong: { vertex: 'a', fragment: 'b' } }), 'https://evil.example.net/g.json', PAGE),
    ).toBeNull();
  });

  it('resolves a module next to the config, and refuses one of an origin the page does not allow', () => {
    const own = labModuleLoader('https://course.example.org/hw5/grading.json', PAGE);
    expect(own.resolve('models/toon.mjs')).toBe('https://course.example.org/hw5/models/toon.mjs');
    expect(() => own.resolve('https://cdn.example.net/toon.mjs')).toThrow(
      "the module https://cdn.example.net/toon.mjs is not on this page's origin (https://course.example.org) nor on one the page allows (allow-model-origins), so it is not loaded",
    );
    expect(() => own.resolve('data:text/javascript,export default 1')).toThrow(/is not on this page's origin/);
    const allowed = labModuleLoader('https://course.example.org/g.json', PAGE, [
      'https://cdn.example.net',
      'not a url',
    ]);
    expect(allowed.resolve('https://cdn.example.net/toon.mjs')).toBe('https://cdn.example.net/toon.mjs');
  });
});
