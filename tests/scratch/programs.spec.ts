import { test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import { compareWithReference, readViewportPixels } from '../../packages/shading-viewports/src/testing';
import { TEST_GEOMETRIES } from '../visual/harness/src/testGeometries';

const dir = 'tests/fixtures/submissions';
const config = JSON.parse(readFileSync(`${dir}/grading.config.json`, 'utf8'));
function shadersOf(student: string) {
  let own: any = {};
  try { own = JSON.parse(readFileSync(`${dir}/${student}/bindings.json`, 'utf8')); } catch {}
  const bindings = { attributes: { ...config.bindings.attributes, ...own.attributes }, uniforms: { ...config.bindings.uniforms, ...own.uniforms } };
  const out: any = {};
  for (const model of ['flat', 'gouraud', 'phong']) out[model] = { vertexShader: readFileSync(`${dir}/${student}/${model}.vert.glsl`, 'utf8'), fragmentShader: readFileSync(`${dir}/${student}/${model}.frag.glsl`, 'utf8'), bindings };
  return out;
}
for (const student of ['own-es300', 'ntu-icg-s3131212']) {
  for (const [w, h] of [[320, 320], [298.67, 301.5]]) {
    test(`${student} ${w}x${h}`, async ({ page }) => {
      page.on('console', (m) => console.log('console:', m.type(), m.text().slice(0, 300)));
      await page.goto('http://127.0.0.1:5374');
      await page.waitForFunction(() => typeof window.harness?.render === 'function');
      const width = 3 * w + 4;
      await page.evaluate(([width, h, shaders]) => window.harness.render([{ id: 'a', geometry: 'sphere', width, height: h, props: { antialias: false, controls: false, shaders } }]), [width, h, shadersOf(student)] as const);
      await page.locator('#a [data-shading-viewports][data-ready="true"]').waitFor();
      for (const model of ['flat', 'gouraud', 'phong'] as const) {
        const err = await page.locator(`#a [data-shading="${model}"] [data-shading-error]`).allTextContents();
        if (err.length) { console.log(student, model, 'ERROR', err[0]!.slice(0, 600)); continue; }
        const pixels = await readViewportPixels(page, model, '#a');
        const frame = renderReferenceFrame({ geometry: TEST_GEOMETRIES.sphere(), model, width: pixels.width, height: pixels.height });
        const r = compareWithReference(pixels, frame, { sameTriangle: model === 'flat' });
        console.log(student, w, h, model, pixels.width, pixels.height, r.meanError.toFixed(3), (100 * r.offFraction).toFixed(2), r.passed);
      }
    });
  }
}
