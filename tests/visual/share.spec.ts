// Proves embedCode(): an instance changed by props, by its panel and by a drag gives an HTML tag that, pasted into a
// plain page with the standalone bundle, shows the same three pictures; the panel's embed-code button copies that tag
// and shows all three forms; the element's embedCode() says the same; a File mesh is named in the snippet. The
// iframe and JSX forms are read back in tests/unit/embedCode.test.ts; the iframe page itself in iframe.spec.ts.
import type { Page } from '@playwright/test';
import {
  EMBED_URL,
  canvasOf,
  countDifferent,
  expect,
  expectShaded,
  openHarness,
  pixelsOf,
  renderInstances,
  test,
  waitReady,
  type Pixels,
} from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;

async function drag(page: Page, model: string, dx: number, dy: number) {
  const box = (await canvasOf(page, 'a', model).boundingBox())!;
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 4 });
  await page.mouse.up();
}

/** A changed instance: props away from every default that shows, a shininess typed into its panel, a drag. */
async function changedInstance(page: Page) {
  await openHarness(page);
  await renderInstances(page, [
    {
      id: 'a',
      width: 1100,
      props: {
        mesh: 'teapot',
        light: { position: [-2, 3, 4], color: '#ffe0c0' },
        material: 'jade',
        zoom: 1.3,
        scale: [1.2, 0.8, 1],
        background: '#203040',
        debug: { phong: { wireframe: true } },
      },
    },
  ]);
  await waitReady(page, 'a');
  const shininess = page.locator('#a').getByLabel('shininess', { exact: true });
  await shininess.fill('30');
  await shininess.press('Enter');
  await waitReady(page, 'a');
  await drag(page, 'gouraud', 70, 25);
  await waitReady(page, 'a');
  // Two frames, so the drag's last move is on screen.
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
}

async function pictures(page: Page, root: string): Promise<Record<string, Pixels>> {
  const out: Record<string, Pixels> = {};
  for (const model of MODELS) out[model] = await pixelsOf(page.locator(`${root} [data-shading="${model}"] canvas`));
  return out;
}

test('embedCode().html pasted into a plain page shows the same three pictures as the changed instance', async ({
  page,
  context,
}) => {
  await changedInstance(page);
  const original = await pictures(page, '#a');
  const code = await page.evaluate(() => window.harness.embedCode('a'));
  // The panel's shininess and the drag are in it, as the store has them.
  expect(code.html).toContain('shininess="30"');
  expect(code.html).toMatch(/rotation="flat:0,0,0,1 gouraud:[-\d.e]+,[-\d.e]+,[-\d.e]+,[-\d.e]+ phong:0,0,0,1"/);

  const pasted = await context.newPage();
  await pasted.goto(`${EMBED_URL}/paste.html`);
  await pasted.locator('#slot').evaluate((slot, html) => (slot.innerHTML = html), code.html);
  await expect(pasted.locator('#slot [data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const again = await pictures(pasted, '#slot');
  for (const model of MODELS) {
    expectShaded(again[model]!, model);
    expect([again[model]!.width, again[model]!.height], model).toEqual([
      original[model]!.width,
      original[model]!.height,
    ]);
    expect(
      countDifferent(original[model]!, again[model]!, 1),
      `${model} differs from the instance it was copied from`,
    ).toBe(0);
  }
  // And it is not the default figure: the instance had changed.
  await pasted
    .locator('#slot')
    .evaluate((slot) => (slot.innerHTML = '<shading-viewports mesh="teapot"></shading-viewports>'));
  await expect(pasted.locator('#slot [data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const plain = await pictures(pasted, '#slot');
  for (const model of MODELS) expect(countDifferent(original[model]!, plain[model]!, 1), model).toBeGreaterThan(1000);
});

test('the embed-code button copies the tag and shows the HTML, iframe and React forms', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await changedInstance(page);
  const expected = await page.evaluate(() => window.harness.embedCode('a'));
  await page.locator('#a').getByRole('button', { name: 'embed code' }).click();
  const box = page.locator('#a [data-shading-embed-code]');
  await expect(box).toContainText('The HTML tag is on the clipboard.');
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(expected.html);
  await expect(box.locator('[data-embed-form="html"]')).toHaveValue(expected.html);
  await expect(box.locator('[data-embed-form="iframe"]')).toHaveValue(expected.iframe);
  await expect(box.locator('[data-embed-form="jsx"]')).toHaveValue(expected.jsx);
  await box.getByRole('button', { name: 'copy the iframe code' }).click();
  await expect.poll(() => page.evaluate(() => navigator.clipboard.readText())).toBe(expected.iframe);
  // The box sits in the panel's column, not over the pictures.
  const panel = (await page.locator('#a [data-shading-panel]').boundingBox())!;
  const boxRect = (await box.boundingBox())!;
  expect(boxRect.x).toBeGreaterThanOrEqual(panel.x - 0.5);
  await box.getByRole('button', { name: 'Close the embed code' }).click();
  await expect(box).toHaveCount(0);
});

test('the element’s embedCode() is its current state; a File mesh is named in the snippet', async ({ page }) => {
  await page.goto(`${EMBED_URL}/element.html`);
  const figure = page.locator('#figure');
  await expect(figure.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const lightX = figure.getByLabel('light x', { exact: true });
  await lightX.fill('-6');
  await lightX.press('Enter');
  await expect(figure.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const code = await figure.evaluate((element) =>
    (element as unknown as { embedCode(): { html: string; iframe: string } }).embedCode(),
  );
  expect(code.html).toBe('<shading-viewports mesh="teapot" light="-6,4,5" material="bronze"></shading-viewports>');
  // The standalone bundle points the iframe at the embed.html beside it.
  expect(code.iframe).toContain(`src="${EMBED_URL}/dist/embed.html?mesh=teapot&amp;light=-6,4,5&amp;material=bronze"`);

  await figure.evaluate((element) => {
    (element as unknown as { mesh: unknown }).mesh = new File(
      ['{"vertexPositions":[0,0,0,1,0,0,0,1,0],"indices":[0,1,2]}'],
      'triangle.json',
    );
  });
  await expect(figure.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const withFile = await figure.evaluate((element) =>
    (element as unknown as { embedCode(): { html: string; jsx: string } }).embedCode(),
  );
  expect(withFile.html).toContain('<!-- shading-viewports: the mesh was the local file "triangle.json"');
  expect(withFile.html).toContain('<shading-viewports mesh="triangle.json"');
  expect(withFile.jsx).toContain('{/* shading-viewports: the mesh was the local file "triangle.json"');
});
