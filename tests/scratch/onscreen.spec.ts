import { test } from '@playwright/test';
test('vp', async ({ page }) => {
  await page.goto('http://127.0.0.1:5374');
  await page.waitForFunction(() => typeof window.harness?.render === 'function');
  const props = { mesh: 'teapot', antialias: false, controls: false, models: ['phong'], rotation: [0.1, 0.4, 0, 0.9] };
  await page.evaluate((props) => window.harness.render([{ id: 'a', width: 241.6, height: 187.3, props }]), props);
  await page.locator('#a [data-shading-viewports][data-ready="true"]').waitFor();
  console.log(await page.evaluate(() => { const c = document.querySelector('#a canvas') as HTMLCanvasElement; const gl = c.getContext('webgl2')!; return JSON.stringify({ w: c.width, h: c.height, vp: Array.from(gl.getParameter(gl.VIEWPORT)), css: c.style.width, rect: c.getBoundingClientRect().width }); }));
});
