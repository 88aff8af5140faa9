// A class made from the correct own-es300 programs by one change each, one submission per catalogued mistake, graded
// once by the packed CLI in Chromium (the tests read that one run): each is diagnosed as its mistake (in some failing
// scene, and never as another) and the correct program passes with no diagnosis. Registered by courseMistakes.test.ts;
// courseFolder.test.ts's shard test shows that --jobs 2 writes the same results as --jobs 1. The scenes are chosen so that every
// mistake shows (a non-uniform scale for the normal matrix, ambient light for the clamp, a light behind the sphere for
// the guard, a coarse sphere for per-vertex lighting).
import { cpSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import type { GradingResults } from '../../packages/shading-viewports/src/cli/gradingResults';

type Edit = [file: string, from: string, to: string];
const LIGHT = '(uVMatrix * vec4(uLightPos, 1.0)).xyz';
const EDITS: Record<string, Edit[]> = {
  'light-in-world-space': ['flat.frag.glsl', 'gouraud.vert.glsl', 'phong.frag.glsl'].map((f) => [
    f,
    LIGHT,
    'uLightPos',
  ]),
  'normals-by-model-view': ['gouraud.vert.glsl', 'phong.vert.glsl'].map((f) => [
    f,
    'mat3(uNormalMatrix) * aNormal',
    'mat3(uVMatrix * uMMatrix) * aNormal',
  ]),
  'not-renormalised': [['phong.frag.glsl', 'vec3 N = normalize(vNormalEye);', 'vec3 N = vNormalEye;']],
  'no-guard': ['flat.frag.glsl', 'gouraud.vert.glsl', 'phong.frag.glsl'].map((f) => [
    f,
    'if (NdotL > 0.0) color +=',
    'color +=',
  ]),
  'mirrored-highlight': ['flat.frag.glsl', 'gouraud.vert.glsl', 'phong.frag.glsl'].map((f) => [
    f,
    'normalize(-reflect(L, N))',
    'normalize(reflect(L, N))',
  ]),
  'half-vector': ['flat.frag.glsl', 'gouraud.vert.glsl', 'phong.frag.glsl'].flatMap((f): Edit[] => [
    [f, 'vec3 R = normalize(-reflect(L, N));', 'vec3 H = normalize(L + V);'],
    [f, 'dot(R, V)', 'dot(N, H)'],
  ]),
  'view-towards-light': [
    ['flat.frag.glsl', 'vec3 V = normalize(-vPosEye);', 'vec3 V = L;'],
    ['gouraud.vert.glsl', 'vec3 V = normalize(-posEye.xyz);', 'vec3 V = L;'],
    ['phong.frag.glsl', 'vec3 V = normalize(-vPosEye);', 'vec3 V = L;'],
  ],
  'no-clamp': [
    ...['flat.frag.glsl', 'gouraud.vert.glsl', 'phong.frag.glsl'].map((f): Edit => [f, 'max(NdotL, 0.0)', 'NdotL']),
    ['gouraud.vert.glsl', 'vColor = clamp(color, 0.0, 1.0);', 'vColor = color;'],
  ],
  'per-vertex': [],
  'no-ambient': ['flat.frag.glsl', 'gouraud.vert.glsl', 'phong.frag.glsl'].map((f) => [
    f,
    'vec3 color = uKa + ',
    'vec3 color = ',
  ]),
};
const SCENES = [
  { name: 'teapot', mesh: 'teapot', width: 221, height: 190 },
  {
    name: 'turned, orange light',
    mesh: 'teapot',
    width: 209,
    height: 208,
    light: { position: [-4, 1, 3], color: '#ff8040' },
    material: { ambient: '#1a1a1a', diffuse: 'rgb(60, 120, 200)', specular: '#cccccc', shininess: 24 },
    rotation: [0.2, 0.3, 0, 0.93],
  },
  {
    name: 'squashed sphere, grey ambient',
    mesh: 'sphere-low',
    width: 200,
    height: 200,
    scale: [1.5, 0.7, 1],
    light: { position: [-3, 2, -1] },
    material: { ambient: '#333333', diffuse: '#8080c0', specular: '#ffffff', shininess: 8 },
  },
  {
    name: 'sphere lit from behind',
    mesh: 'sphere',
    width: 180,
    height: 180,
    light: { position: [1, 1.5, -4] },
    material: { ambient: '#202020', diffuse: '#4060a0', specular: '#ffffff', shininess: 4 },
  },
];

/** Registers the test; `course()` is the packed course folder, `cli` runs `npx shading-viewports` there. */
export function describeMistakesClass(
  course: () => string,
  cli: (...args: string[]) => { code: number | null; stdout: string; stderr: string },
): void {
  describe('feedback that names the mistake', () => {
    let graded: { code: number | null; stdout: string; stderr: string };
    let results: GradingResults;
    beforeAll(() => {
      const own = join(course(), 'submissions', 'own-es300');
      const klass = join(course(), 'mistakes-class');
      cpSync(own, join(klass, 'correct'), { recursive: true });
      for (const [mistake, edits] of Object.entries(EDITS)) {
        cpSync(own, join(klass, mistake), { recursive: true });
        for (const [file, from, to] of edits) {
          const path = join(klass, mistake, file);
          const text = readFileSync(path, 'utf8');
          if (!text.includes(from)) throw new Error(`${mistake}: ${file} has no ${from}`);
          writeFileSync(path, text.replace(from, to));
        }
      }
      // The Phong program lit per vertex: the Gouraud program handed in as the Phong one.
      cpSync(join(own, 'gouraud.vert.glsl'), join(klass, 'per-vertex', 'phong.vert.glsl'));
      cpSync(join(own, 'gouraud.frag.glsl'), join(klass, 'per-vertex', 'phong.frag.glsl'));
      const config = JSON.parse(readFileSync(join(course(), 'grading.json'), 'utf8')) as Record<string, unknown>;
      writeFileSync(join(course(), 'mistakes.json'), JSON.stringify({ ...config, scenes: SCENES }));
      graded = cli('grade', 'mistakes-class', '--config', 'mistakes.json', '--out', 'mistakes');
      console.log(graded.stdout);
      results = JSON.parse(readFileSync(join(course(), 'mistakes', 'results.json'), 'utf8')) as GradingResults;
    }, 900_000);

    it('grades the class of 11: only the correct one passes', () => {
      expect(graded.code, graded.stderr).toBe(1);
      expect(graded.stdout).toMatch(/^grading 11 submissions in /m);
      expect(results.submissions.map((s) => s.name)).toEqual(['correct', ...Object.keys(EDITS)].sort());
      expect(results.submissions.filter((s) => s.passed).map((s) => s.name)).toEqual(['correct']);
    });

    it('diagnoses each one-change submission as its mistake, and the correct one as nothing', () => {
      for (const submission of results.submissions) {
        const name = submission.name;
        const scenes = Object.values(submission.models).flatMap((m) => m.scenes);
        for (const model of Object.values(submission.models)) expect(model.error, name).toBeNull();
        const named = [...new Set(scenes.flatMap((s) => (s.diagnosis ? [s.diagnosis.mistake] : [])))];
        // The mirrored highlight falls on faces turned away in these scenes: its picture is the highlight missing,
        // which proves no line, so it is named nowhere (and nothing else is named for it).
        expect(named, name).toEqual(name === 'correct' || name === 'mirrored-highlight' ? [] : [name]);
      }
    });
  });
}
