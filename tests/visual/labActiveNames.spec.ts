// Proves the lab's activeNames compiles and links real student programs as written in Chromium's WebGL2 and lists
// their active attributes and uniforms with GLSL type names (arrays by name and size, unused names left out), returns
// the driver's compile and link logs when they fail, and that proposeBindings on what it lists gives the bindings the
// submissions ship. It does not draw anything (studentPrograms.spec.ts does).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from '@playwright/test';
import type { ActiveNamesResult } from '../../packages/shading-viewports/src/lab/bindings/activeNames';
import { proposeBindings } from '../../packages/shading-viewports/src/lab/bindings/proposeBindings';
import { SUBMISSIONS_DIR, submissionShaders } from './submissionFixtures';
import { expect, openHarness, test } from './support';

async function activeNamesIn(page: Page, vertexSource: string, fragmentSource: string): Promise<ActiveNamesResult> {
  return page.evaluate(
    ([vs, fs]) => {
      const gl = document.createElement('canvas').getContext('webgl2');
      if (!gl) throw new Error('no WebGL2');
      const result = window.harness.activeNames(gl, vs!, fs!);
      gl.getExtension('WEBGL_lose_context')?.loseContext();
      return result;
    },
    [vertexSource, fragmentSource],
  );
}

/** name:type (name[size] for an array), sorted: drivers list active variables in their own order. */
const listed = (names: readonly { name: string; type: string; size?: number }[]) =>
  names.map((n) => `${n.name}${n.size ? `[${n.size}]` : ''}:${n.type}`).sort();

test.beforeEach(async ({ page }) => {
  await openHarness(page);
});

test('lists the active names of real submissions, in GLSL ES 3.00 and 1.00', async ({ page }) => {
  const es300 = submissionShaders('own-es300', ['phong']).phong!;
  const phong = await activeNamesIn(page, es300.vertexShader, es300.fragmentShader);
  expect(phong.ok).toBe(true);
  if (!phong.ok) return;
  expect(listed(phong.attributes)).toEqual(['aNormal:vec3', 'aPosition:vec3']);
  expect(listed(phong.uniforms)).toEqual([
    'uKa:vec3',
    'uKd:vec3',
    'uKs:vec3',
    'uLightColor:vec3',
    'uLightPos:vec3',
    'uMMatrix:mat4',
    'uNormalMatrix:mat4',
    'uPMatrix:mat4',
    'uShininess:float',
    'uVMatrix:mat4',
  ]);
  // What the lab proposes for these names is the course config's bindings (uLightColor and uShininess are the package's own).
  const { rows } = proposeBindings(phong);
  expect(rows.every((r) => r.problem === null)).toBe(true);
  expect(Object.fromEntries(rows.map((r) => [r.name, r.source]))).toEqual({
    ...es300.bindings.attributes,
    ...es300.bindings.uniforms,
  });

  const es100 = submissionShaders('own-es100', ['gouraud']).gouraud!;
  const gouraud = await activeNamesIn(page, es100.vertexShader, es100.fragmentShader);
  expect(gouraud.ok).toBe(true);
  if (!gouraud.ok) return;
  expect(listed(gouraud.attributes)).toEqual(['aVertexNormal:vec3', 'aVertexPosition:vec3']);
  expect(listed(gouraud.uniforms)).toEqual([
    'uAmbient:vec3',
    'uDiffuse:vec3',
    'uLightColor:vec3',
    'uLightPosEye:vec4',
    'uMVMatrix:mat4',
    'uNMatrix:mat3',
    'uPMatrix:mat4',
    'uShininess:float',
    'uSpecular:vec3',
  ]);

  // The cs360 Phong program: objColor is a vec4; its own bindings.json over the course's names.
  const cs360 = submissionShaders('cs360-m0nil', ['phong']).phong!;
  const own = await activeNamesIn(page, cs360.vertexShader, cs360.fragmentShader);
  expect(own.ok).toBe(true);
  if (!own.ok) return;
  expect(listed(own.uniforms)).toEqual([
    'objColor:vec4',
    'uAmbientColor:vec3',
    'uMMatrix:mat4',
    'uPMatrix:mat4',
    'uVMatrix:mat4',
    'ulightpos:vec3',
  ]);
  const proposed = proposeBindings(own).rows;
  for (const r of proposed)
    expect(r.source, r.name).toBe(
      (r.kind === 'attribute' ? cs360.bindings.attributes : cs360.bindings.uniforms)?.[r.name],
    );
});

test('leaves unused names out and lists an array by its name and size', async ({ page }) => {
  const vertex =
    '#version 300 es\nin vec3 aPosition;\nin vec3 aUnused;\nuniform mat4 uMVP;\nuniform float uNever;\nvoid main() { gl_Position = uMVP * vec4(aPosition, 1.0); }';
  const fragment =
    '#version 300 es\nprecision highp float;\nuniform vec3 uLights[3];\nout vec4 fragColor;\nvoid main() { fragColor = vec4(uLights[0] + uLights[2], 1.0); }';
  const result = await activeNamesIn(page, vertex, fragment);
  expect(result).toEqual({
    ok: true,
    attributes: [{ name: 'aPosition', type: 'vec3' }],
    uniforms: expect.arrayContaining([
      { name: 'uMVP', type: 'mat4' },
      { name: 'uLights', type: 'vec3', size: 3 },
    ]),
  });
  if (result.ok) expect(result.uniforms).toHaveLength(2);
});

test('returns the compile log of a failing stage and the link log of programs that do not link', async ({ page }) => {
  // The NTU flat shader calls dFdx under an extension WebGL2 does not offer GLSL ES 1.00.
  const ntu = submissionShaders('ntu-icg-s3131212', ['flat']).flat!;
  const failed = await activeNamesIn(page, ntu.vertexShader, ntu.fragmentShader);
  expect(failed.ok).toBe(false);
  if (!failed.ok) expect(Object.values(failed.logs).join('\n')).toMatch(/dFdx|GL_OES_standard_derivatives|extension/i);

  // own-es300's flat program with a mediump fragment stage: uVMatrix is in both stages at other precisions.
  const flat = submissionShaders('own-es300', ['flat']).flat!;
  const mediump = readFileSync(join(SUBMISSIONS_DIR, 'own-es300', 'flat.frag.glsl'), 'utf8').replace(
    'precision highp float;',
    'precision mediump float;',
  );
  expect(mediump).not.toBe(flat.fragmentShader);
  const unlinked = await activeNamesIn(page, flat.vertexShader, mediump);
  expect(unlinked).toMatchObject({ ok: false, logs: { link: expect.stringMatching(/uVMatrix/) } });
});
