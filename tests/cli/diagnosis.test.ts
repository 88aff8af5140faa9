// Proves in Node that the mistake catalogue's variants are built on the registry's reference shaders (with no change,
// a variant draws exactly the registry's picture, in every model), that each mistake changes the picture of a scene
// chosen for it, and that diagnose names nothing for the correct picture or a far one, names a course's own mistake
// from its picture, and names neither of two mistakes that draw the same picture. It does not prove that GLSL programs
// with these mistakes are diagnosed (tests/cli/mistakesClass.ts does, through the CLI in Chromium). It also loads a
// course's own mistakes from a JS module as the config's `mistakes` names it.
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { loadCourseMistakes } from '../../packages/shading-viewports/src/cli/loadCourseMistakes';
import type { BufferGeometry } from 'three';
import {
  MISTAKE_CATALOGUE,
  mistakeOptions,
  variantShader,
  type Mistake,
} from '../../packages/shading-viewports/src/diagnosis';
import { describeDifference, diagnose } from '../../packages/shading-viewports/src/grading';
import { loadMesh } from '../../packages/shading-viewports/src/mesh/loadMesh';
import { SHADING_MODELS, type ShadingModel } from '../../packages/shading-viewports/src/models/shadingModels';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference/renderReferenceFrame';
import type { ReferenceFrame, ReferenceOptions } from '../../packages/shading-viewports/src/reference/referenceTypes';

let teapot: BufferGeometry;
let sphere: BufferGeometry;
const picture = (frame: ReferenceFrame) => ({ width: frame.width, height: frame.height, data: frame.pixels });
const differing = (a: ReferenceFrame, b: ReferenceFrame) => a.pixels.filter((v, i) => v !== b.pixels[i]).length;

beforeAll(async () => {
  teapot = await loadMesh('teapot');
  sphere = await loadMesh('sphere-low');
});

describe('the catalogue of mistakes', () => {
  it("names the issue's ten mistakes", () => {
    expect(MISTAKE_CATALOGUE.map((m) => m.id)).toEqual([
      'light-in-world-space',
      'normals-by-model-view',
      'not-renormalised',
      'no-guard',
      'mirrored-highlight',
      'half-vector',
      'per-vertex',
      'view-towards-light',
      'no-clamp',
      'no-ambient',
    ]);
  });

  it("draws the registry's own picture, pixel for pixel, when a variant changes nothing", () => {
    const scene = {
      geometry: teapot,
      width: 120,
      height: 100,
      light: { position: [-2, 3, 4] as const },
      material: 'ruby' as const,
      rotation: [0.2, 0.3, 0, 0.93] as const,
    };
    for (const model of SHADING_MODELS) {
      const own = renderReferenceFrame({ ...scene, model });
      const variant = renderReferenceFrame({ ...scene, model, shader: variantShader(model, {}) });
      expect(differing(own, variant), model).toBe(0);
    }
  });

  it('changes the picture with each mistake, in a scene where it shows', () => {
    // Non-uniform scale for the normal matrix, ambient for the clamp, the light behind for the guard.
    const scenes: Record<string, Omit<ReferenceOptions, 'geometry' | 'model'> & { model: ShadingModel }> = {
      'normals-by-model-view': { model: 'gouraud', width: 100, height: 100, scale: [1.5, 0.7, 1] },
      'no-guard': {
        model: 'phong',
        width: 100,
        height: 100,
        light: { position: [1, 1.5, -4] },
        material: { ambient: '#202020', diffuse: '#4060a0', specular: '#ffffff', shininess: 4 },
      },
    };
    for (const mistake of MISTAKE_CATALOGUE) {
      const { model, ...rest } = scenes[mistake.id] ?? {
        model: mistake.models?.[0] ?? 'phong',
        width: 100,
        height: 100,
        material: { ambient: '#333333', diffuse: '#8080c0', specular: '#ffffff', shininess: 8 },
      };
      const options = { geometry: mistake.id === 'per-vertex' ? sphere : teapot, model, ...rest };
      const variant = mistakeOptions(mistake, model);
      expect(variant, mistake.id).not.toBeNull();
      expect(
        differing(renderReferenceFrame(options), renderReferenceFrame({ ...options, ...variant })),
        mistake.id,
      ).toBeGreaterThan(100);
    }
  });

  it('leaves out the models a mistake cannot be made in', () => {
    const perVertex = MISTAKE_CATALOGUE.find((m) => m.id === 'per-vertex')!;
    expect(mistakeOptions(perVertex, 'gouraud')).toBeNull();
    expect(mistakeOptions(perVertex, 'flat')).toBeNull();
    expect(mistakeOptions(perVertex, 'phong')).not.toBeNull();
  });
});

describe('diagnose', () => {
  const scene = () => ({ geometry: teapot, light: { position: [3, 4, 5] as const }, material: 'gold' as const });

  it('names nothing for the correct picture, nor for a flat grey one far from every variant', () => {
    for (const model of ['flat', 'gouraud', 'phong'] as const) {
      const correct = renderReferenceFrame({ ...scene(), model, width: 110, height: 90 });
      expect(diagnose(picture(correct), scene(), model), model).toBeNull();
      const grey = { width: 110, height: 90, data: new Uint8ClampedArray(110 * 90 * 4).fill(128) };
      expect(diagnose(grey, scene(), model), model).toBeNull();
    }
  });

  it("names a course's own mistake from its picture, with both distances", () => {
    // A course's entry, written as a course would: two of the catalogue's changes made together.
    const mine: Mistake = {
      id: 'flipped-and-no-ambient',
      description: 'reflect(L, N) and no ambient term',
      choices: { reflectSign: 1, ambient: false },
    };
    const variant = mistakeOptions(mine, 'phong')!;
    const frame = renderReferenceFrame({ ...scene(), model: 'phong', width: 110, height: 90, ...variant });
    const found = diagnose(picture(frame), scene(), 'phong', { catalogue: [...MISTAKE_CATALOGUE, mine] });
    expect(found?.mistake.id).toBe('flipped-and-no-ambient');
    expect(found!.mistakeMean).toBe(0);
    expect(found!.correctMean).toBeGreaterThan(10);
    expect([found!.frame.width, found!.frame.height]).toEqual([110, 90]);
  });

  it('names neither of two mistakes that draw the same picture', () => {
    const twin: Mistake = {
      id: 'no-ambient-again',
      description: 'the ambient term left out (a second entry)',
      choices: { ambient: false },
    };
    const frame = renderReferenceFrame({
      ...scene(),
      model: 'gouraud',
      width: 110,
      height: 90,
      ...mistakeOptions(twin, 'gouraud')!,
    });
    expect(diagnose(picture(frame), scene(), 'gouraud')?.mistake.id).toBe('no-ambient');
    expect(diagnose(picture(frame), scene(), 'gouraud', { catalogue: [...MISTAKE_CATALOGUE, twin] })).toBeNull();
  });
});

describe('describeDifference', () => {
  const scene = () => ({ geometry: teapot, light: { position: [3, 4, 5] as const }, material: 'gold' as const });
  const drawn = (model: ShadingModel, id: string | null) => {
    const mistake = MISTAKE_CATALOGUE.find((m) => m.id === id);
    const variant = mistake ? mistakeOptions(mistake, model)! : {};
    return picture(renderReferenceFrame({ ...scene(), model, width: 120, height: 100, ...variant }));
  };

  it('says what differs without naming a line: the flipped R·V loses the highlight, no ambient darkens the picture', () => {
    for (const model of ['flat', 'gouraud', 'phong'] as const) {
      expect(describeDifference(drawn(model, null), scene(), model), model).toBeNull();
      // On a closed mesh the mirrored highlight falls on faces turned away: what shows is a highlight gone.
      expect(describeDifference(drawn(model, 'mirrored-highlight'), scene(), model), model).toBe(
        'What differs from the correct shading: the highlight is missing.',
      );
      expect(diagnose(drawn(model, 'mirrored-highlight'), scene(), model), model).toBeNull();
      const darker = describeDifference(drawn(model, 'no-ambient'), scene(), model);
      expect(darker, model).toMatch(/^What differs from the correct shading: .*(side|level) is darker/);
      expect(darker, model).not.toMatch(/brighter|missing/);
    }
  });

  it('names nothing for an all-white picture, which any mistake that saturates would match, and says it is brighter', () => {
    const white = { width: 120, height: 100, data: new Uint8ClampedArray(120 * 100 * 4).fill(255) };
    const saturating: Mistake = {
      id: 'too-bright',
      description: 'everything clipped',
      choices: { renormalize: false },
    };
    expect(diagnose(white, scene(), 'phong', { catalogue: [...MISTAKE_CATALOGUE, saturating] })).toBeNull();
    expect(describeDifference(white, scene(), 'phong')).toMatch(/the overall level is brighter, clipped at white/);
  });
});

describe("a course's own mistakes, from the config's JS module", () => {
  it("loads the default export's entries, and refuses a module that is not a list of mistakes with a sentence", async () => {
    const folder = mkdtempSync(join(tmpdir(), 'course-mistakes-'));
    try {
      writeFileSync(
        join(folder, 'mine.mjs'),
        "export default [{ id: 'x', description: 'the light flipped', models: ['phong'], choices: { reflectSign: 1 } }];\n",
      );
      writeFileSync(join(folder, 'bad.mjs'), "export default [{ id: 'x' }];\n");
      writeFileSync(join(folder, 'none.mjs'), 'export const mistakes = [];\n');
      expect(await loadCourseMistakes(join(folder, 'mine.mjs'))).toEqual([
        { id: 'x', description: 'the light flipped', models: ['phong'], choices: { reflectSign: 1 } },
      ]);
      expect(await loadCourseMistakes(null)).toEqual([]);
      await expect(loadCourseMistakes(join(folder, 'bad.mjs'))).rejects.toThrow(
        /^mistakes\[0\] in .*bad\.mjs must be \{ id, description, choices \}/,
      );
      await expect(loadCourseMistakes(join(folder, 'none.mjs'))).rejects.toThrow(
        /must export default an array of mistakes, got undefined/,
      );
    } finally {
      rmSync(folder, { recursive: true, force: true });
    }
  });
});
