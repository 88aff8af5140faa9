// Proves in Node, with the reference renderer, that diagnose names no wrong mistake in scenes nobody chose (seeded
// random meshes, models, sizes, lights, materials, rotations, scales): over the class of one-change programs the
// catalogue does not list (tests/fixtures/unlisted-mistakes, drawn by shaders written in tests/cli/unlistedMistakes.ts)
// it names only what expected.json allows, and each of the catalogue's entries drawn as itself is named as itself and
// never as another, in at least one scene each. Pictures get a ±1-level rounding noise, as a GPU's. It does not run
// the GLSL of the fixtures (the CLI does, in Chromium); it proves that the changes made here draw the reference's
// picture when there is no change, so the class is the one the GLSL makes.
import type { BufferGeometry } from 'three';
import { beforeAll, describe, expect, it } from 'vitest';
import { MISTAKE_CATALOGUE, mistakeOptions, type Mistake } from '../../packages/shading-viewports/src/diagnosis';
import { describeDifference, diagnose } from '../../packages/shading-viewports/src/grading';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference/renderReferenceFrame';
import type { ReferenceFrame, ReferenceOptions } from '../../packages/shading-viewports/src/reference/referenceTypes';
import {
  CHANGES,
  changedShader,
  expectedOutcomes,
  loadMeshes,
  randomScenes,
  seeded,
  type RandomScene,
} from './unlistedMistakes';

const SCENES = 48;
let meshes: Record<string, BufferGeometry>;
beforeAll(async () => {
  meshes = await loadMeshes();
});

/** The frame's pixels with a seeded ±1 level on a third of the channel values, as a GPU rounds. */
function rounded(frame: ReferenceFrame, seed: number) {
  const random = seeded(seed);
  const data = new Uint8ClampedArray(frame.pixels);
  for (let i = 0; i < data.length; i++)
    if (i % 4 !== 3 && random() < 0.33) data[i] = (data[i] as number) + (random() < 0.5 ? -1 : 1);
  return { width: frame.width, height: frame.height, data };
}

/** A `render` that draws each of a scene's frames once (the CLI and the lab cache them the same way). */
function cached() {
  const frames = new Map<string, ReferenceFrame>();
  return (options: ReferenceOptions, mistake: Mistake | null) => {
    const key = mistake?.id ?? 'correct';
    let frame = frames.get(key);
    if (!frame) frames.set(key, (frame = renderReferenceFrame(options)));
    return frame;
  };
}

const sizeOf = (s: RandomScene) => ({ ...s.options, model: s.model, width: s.width, height: s.height });

describe('the diagnosis in scenes nobody chose', () => {
  it("names no wrong mistake in the issue's scenes: the teapot and a cube lit from (0, 0, 8) or (−3, 2, 4)", () => {
    const expected = expectedOutcomes();
    const scenes = [
      { mesh: 'teapot', light: [0, 0, 8], material: 'turquoise' },
      { mesh: 'cube', light: [-3, 2, 4], material: 'pearl' },
      { mesh: 'cube', light: [0, 0, 8], material: 'rubber' },
      { mesh: 'teapot', light: [3, 4, 5], material: 'gold' },
    ] as const;
    const wrong: string[] = [];
    for (const { mesh, light, material } of scenes) {
      for (const model of ['flat', 'gouraud', 'phong'] as const) {
        const options = { geometry: meshes[mesh]!, light: { position: light }, material };
        const render = cached();
        for (const [name, change] of Object.entries(CHANGES)) {
          const frame = renderReferenceFrame({
            ...options,
            model,
            width: 160,
            height: 140,
            shader: changedShader(model, change),
          });
          const found = diagnose(rounded(frame, 1), options, model, { render });
          if (found && !expected[name]!.mayName.includes(found.mistake.id))
            wrong.push(`${name} named ${found.mistake.id} (${mesh}, ${light}, ${material}, ${model})`);
        }
      }
    }
    expect(wrong).toEqual([]);
  });

  it('the class matches expected.json, and its shaders draw the reference picture when nothing is changed', () => {
    expect(Object.keys(expectedOutcomes()).sort()).toEqual(Object.keys(CHANGES).sort());
    for (const scene of randomScenes(meshes, 11, 8)) {
      const own = renderReferenceFrame(sizeOf(scene));
      const mine = renderReferenceFrame({ ...sizeOf(scene), shader: changedShader(scene.model, {}) });
      const off = own.pixels.filter((v, i) => Math.abs(v - (mine.pixels[i] as number)) > 1).length;
      expect(off, `${scene.mesh} ${scene.model}`).toBe(0);
    }
  });

  it('names no wrong mistake for any unlisted change, and names each catalogued one as itself', () => {
    const expected = expectedOutcomes();
    const wrong: string[] = [];
    const named: Record<string, number> = {};
    const shown: Record<string, number> = {};
    let diagnosed = 0;
    let described = 0;
    const scenes = randomScenes(meshes, 2026, SCENES);
    scenes.forEach((scene, s) => {
      const render = cached();
      const correct = render(sizeOf(scene), null);
      const run = (who: string, frame: ReferenceFrame, allowed: string[]) => {
        const differs = frame.pixels.some((v, i) => Math.abs(v - (correct.pixels[i] as number)) > 6);
        if (!differs) return null;
        shown[who] = (shown[who] ?? 0) + 1;
        diagnosed++;
        const picture = rounded(frame, 7 * s + diagnosed);
        const found = diagnose(picture, scene.options, scene.model, { render });
        if (found && !allowed.includes(found.mistake.id))
          wrong.push(
            `${who} named ${found.mistake.id} (scene ${s}: ${scene.mesh}, ${scene.model}, ${scene.width} x ${scene.height})`,
          );
        if (found) named[who] = (named[who] ?? 0) + 1;
        else if (describeDifference(picture, scene.options, scene.model, { render })) described++;
        return found;
      };
      for (const [name, change] of Object.entries(CHANGES)) {
        if (change.interpolatedNormalInFlat && scene.model !== 'flat') continue;
        const frame = renderReferenceFrame({ ...sizeOf(scene), shader: changedShader(scene.model, change) });
        run(name, frame, expected[name]!.mayName);
      }
      for (const mistake of MISTAKE_CATALOGUE) {
        const variant = mistakeOptions(mistake, scene.model);
        if (variant) run(mistake.id, render({ ...sizeOf(scene), ...variant }, mistake), [mistake.id]);
      }
    });
    console.log(
      `${SCENES} scenes; ${diagnosed} pictures that differ from the correct one diagnosed; wrong names: ${wrong.length}; ` +
        `described without a name: ${described}\n` +
        Object.keys(shown)
          .map((who) => `  ${who}: named in ${named[who] ?? 0} of the ${shown[who]} scenes where it shows`)
          .join('\n'),
    );
    expect(wrong).toEqual([]);
    for (const mistake of MISTAKE_CATALOGUE) expect(named[mistake.id] ?? 0, mistake.id).toBeGreaterThan(0);
    expect(named['view-flipped'] ?? 0).toBeGreaterThan(0);
  }, 300_000);
});
