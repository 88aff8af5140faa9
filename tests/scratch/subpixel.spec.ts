import { test } from '@playwright/test';
import { PNG } from 'pngjs';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import { compareWithReference } from '../../packages/shading-viewports/src/testing';
import { TEST_GEOMETRIES } from '../visual/harness/src/testGeometries';

const sizes: [number, number][] = [[320, 320], [299, 298], [298.67, 301.5], [241, 377]];
for (const [w, h] of sizes) {
  test(`size ${w}x${h}`, async ({ page }) => {
    await page.goto('http://127.0.0.1:5374');
    await page.waitForFunction(() => typeof window.harness?.render === 'function');
    await page.evaluate(([w, h]) => window.harness.render([{ id: 'a', geometry: 'sphere', width: w, height: h, props: { antialias: false, controls: false, models: ['phong'] } }]), [w, h]);
    await page.locator('#a [data-shading-viewports][data-ready="true"]').waitFor();
    const info = await page.evaluate(() => { const c = document.querySelector('#a canvas') as HTMLCanvasElement; const r = c.getBoundingClientRect(); return { cw: c.width, ch: c.height, rw: r.width, rh: r.height, sw: c.style.width }; });
    const png = PNG.sync.read(await page.locator('#a canvas').screenshot());
    const frame = renderReferenceFrame({ geometry: TEST_GEOMETRIES.sphere(), model: 'phong', width: png.width, height: png.height });
    const r = compareWithReference({ width: png.width, height: png.height, data: png.data }, frame);
    console.log(w, h, JSON.stringify(info), 'shot', png.width, png.height, r.meanError.toFixed(3), (100 * r.offFraction).toFixed(2));
  });
}
