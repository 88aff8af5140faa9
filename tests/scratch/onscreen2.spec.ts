import { test } from '@playwright/test';
import { decodePng, readViewportPixels, compareWithReference } from '../../packages/shading-viewports/src/testing';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import { parseCourseMesh } from '../../packages/shading-viewports/src/mesh/parseCourseMesh';
import { readFileSync } from 'node:fs';
test('vp2', async ({ page }) => {
  await page.goto('http://127.0.0.1:5374');
  await page.waitForFunction(() => typeof window.harness?.render === 'function');
  const css = { width: 241.6, height: 187.3 };
  const props = { mesh: 'teapot', antialias: false, controls: false, models: ['phong'], rotation: [0.1, 0.4, 0, 0.9] };
  await page.evaluate(({ css, props }) => window.harness.render([{ id: 'a', width: css.width, height: css.height, props }]), { css, props });
  await page.locator('#a [data-shading-viewports][data-ready="true"]').waitFor();
  const read = await readViewportPixels(page, 'phong', '#a');
  const onScreen = await page.evaluate(({ css, props }) => new Promise<string>((resolve) => {
    window.harness.render([{ id: 'a', width: css.width, height: css.height, props: { ...props, background: '#262627' } }]);
    requestAnimationFrame(() => resolve((document.querySelector('#a canvas') as HTMLCanvasElement).toDataURL('image/png')));
  }), { css, props });
  const shown = await decodePng(Buffer.from(onScreen.split(',')[1]!, 'base64'));
  let differing = 0, max = 0;
  for (let i = 0; i < read.data.length; i += 4) { const e = Math.max(...[0,1,2].map((k) => Math.abs(read.data[i+k]! - shown.data[i+k]!))); if (e > 1) differing++; max = Math.max(max, e); }
  const frame = renderReferenceFrame({ geometry: parseCourseMesh(JSON.parse(readFileSync('packages/shading-viewports/src/mesh/teapot.json','utf8'))), model: 'phong', width: 241, height: 187, rotation: props.rotation as never });
  const a = compareWithReference(read, frame), b = compareWithReference(shown, frame);
  console.log('REF', a.meanError.toFixed(3), (100*a.offFraction).toFixed(2), b.meanError.toFixed(3), (100*b.offFraction).toFixed(2));
  console.log('RESULT', read.width, shown.width, differing, max, shown.data[4*(90*241+120)], shown.data[4*(90*241+120)+2], shown.data[0], shown.data[2]);
});
