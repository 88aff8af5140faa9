// Proves the figure's own accessibility promises (issue 29) from pixels and the accessibility tree: the focused
// viewport's ring and the model-label chip measured for contrast, the reset key, the demo's reflow at 320 px. It does
// not run the whole-site axe audit (a11y*.spec.ts) nor check the panel's controls.
import type { Page } from '@playwright/test';
import {
  canvasOf,
  countDifferent,
  DEMO_URL,
  EMBED_URL,
  HARNESS_URL,
  expect,
  openHarness,
  pixelsOf,
  renderInstances,
  shownPictures,
  test,
  waitReady,
  type Pixels,
} from './support';

/** WCAG relative luminance of an sRGB colour given in 0-255. */
function luminance([r, g, b]: readonly number[]): number {
  const channel = (c: number) => {
    const s = c / 255;
    return s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4;
  };
  return 0.2126 * channel(r!) + 0.7152 * channel(g!) + 0.0722 * channel(b!);
}

/** WCAG contrast ratio of two colours. */
function contrast(a: readonly number[], b: readonly number[]): number {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi! + 0.05) / (lo! + 0.05);
}

const at = (image: Pixels, x: number, y: number) => {
  const i = (y * image.width + x) * 4;
  return [image.data[i]!, image.data[i + 1]!, image.data[i + 2]!];
};

/**
 * The focus ring's contrast, sampled every 3 px along the four sides: at each place, the best contrast between a
 * focused pixel and the same pixel unfocused over the ring's depth (`depth` px in from the edge). The least of them.
 */
function ringContrast(focused: Pixels, unfocused: Pixels, depth: number): number {
  const width = Math.min(focused.width, unfocused.width);
  const height = Math.min(focused.height, unfocused.height);
  let least = Infinity;
  const best = (points: [number, number][]) =>
    Math.max(...points.map(([x, y]) => contrast(at(focused, x, y), at(unfocused, x, y))));
  const depths = Array.from({ length: depth }, (_, d) => d);
  for (let x = depth; x < width - depth; x += 3) {
    least = Math.min(least, best(depths.map((d) => [x, d])), best(depths.map((d) => [x, height - 1 - d])));
  }
  for (let y = depth; y < height - depth; y += 3) {
    least = Math.min(least, best(depths.map((d) => [d, y])), best(depths.map((d) => [width - 1 - d, y])));
  }
  return least;
}

async function figure(page: Page, props: Record<string, unknown>) {
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', geometry: 'sphere', width: 964, props: { controls: false, ...props } }]);
  await waitReady(page, 'a');
}

for (const background of ['#262626', '#ffffff', '#7f7f7f']) {
  test(`a viewport focused from the keyboard shows a ring of at least 3:1 (background ${background})`, async ({
    page,
  }) => {
    await figure(page, { background, antialias: false });
    const cell = page.locator('#a [data-shading="flat"]');
    const unfocused = await pixelsOf(cell);
    await page.keyboard.press('Tab');
    await expect(canvasOf(page, 'a', 'flat')).toBeFocused();
    const focused = await pixelsOf(cell);
    const measured = ringContrast(focused, unfocused, 4);
    expect(measured, `the focus ring's least contrast against what it covers`).toBeGreaterThanOrEqual(3);
    // The ring is only at the edge: the picture inside is unchanged.
    const inner = (image: Pixels) => ({
      width: image.width - 16,
      height: image.height - 16,
      data: Buffer.from(
        Array.from({ length: (image.width - 16) * (image.height - 16) }, (_, p) => {
          const x = 8 + (p % (image.width - 16));
          const y = 8 + Math.floor(p / (image.width - 16));
          return [...at(image, x, y), 255];
        }).flat(),
      ),
    });
    expect(countDifferent(inner(focused), inner(unfocused))).toBe(0);
    // Gone when focus moves on.
    await page.keyboard.press('Tab');
    expect(countDifferent(await pixelsOf(cell), unfocused)).toBe(0);
  });
}

test('a click that focuses a viewport draws no ring; an arrow key then does', async ({ page }) => {
  await figure(page, { antialias: false });
  const cell = page.locator('#a [data-shading="phong"]');
  await cell.click();
  await expect(canvasOf(page, 'a', 'phong')).toBeFocused();
  await expect(cell.locator('[data-shading-focus]')).toHaveCount(0);
  await page.keyboard.press('ArrowLeft');
  await expect(cell.locator('[data-shading-focus]')).toHaveCount(1);
});

/** The model label's chip: its most common colour (the chip) and the colour farthest from it in contrast (the text). */
function chipColours(image: Pixels): { chip: number[]; text: number[]; ratio: number } {
  const counts = new Map<string, number>();
  for (let i = 0; i < image.data.length; i += 4) {
    const key = `${image.data[i]},${image.data[i + 1]},${image.data[i + 2]}`;
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  const chip = [...counts.entries()]
    .sort((a, b) => b[1] - a[1])[0]![0]
    .split(',')
    .map(Number);
  let text = chip;
  for (const key of counts.keys()) {
    const colour = key.split(',').map(Number);
    if (contrast(colour, chip) > contrast(text, chip)) text = colour;
  }
  return { chip, text, ratio: contrast(text, chip) };
}

test('the model labels sit on an opaque chip of at least 4.5:1 over a white background and a light material', async ({
  page,
}) => {
  const chips: number[][] = [];
  for (const props of [
    { background: '#ffffff' },
    { background: '#ffffff', material: 'pearl', zoom: 4 },
    { material: 'white-plastic', zoom: 4, light: { position: [0, 0, 6] } },
  ]) {
    await figure(page, props);
    for (const model of ['flat', 'gouraud', 'phong']) {
      const label = page.locator(`#a [data-shading="${model}"] [data-shading-label]`);
      const { chip, text, ratio } = chipColours(await pixelsOf(label));
      expect(ratio, `${model} label over ${JSON.stringify(props)}: text ${text} on ${chip}`).toBeGreaterThanOrEqual(
        4.5,
      );
      chips.push(chip);
    }
  }
  // Opaque: the chip is the same colour whatever is drawn behind it.
  expect(new Set(chips.map(String)).size).toBe(1);
});

test('Home and 0 put the focused view back to its start, as a double-click does', async ({ page }) => {
  await figure(page, { antialias: false });
  const pictures = async () => {
    await waitReady(page, 'a');
    return shownPictures(page.locator('#a [data-shading] canvas'));
  };
  const asImage = (p: { width: number; height: number; data: number[] }) => ({ ...p, data: Buffer.from(p.data) });
  const start = await pictures();
  await canvasOf(page, 'a', 'gouraud').focus();
  for (const key of ['Home', '0']) {
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('ArrowDown');
    const turned = await pictures();
    expect(countDifferent(asImage(turned[1]!), asImage(start[1]!), 1), 'the keys turned it').toBeGreaterThan(500);
    await page.keyboard.press(key);
    const reset = await pictures();
    for (const slot of [0, 1, 2])
      expect(countDifferent(asImage(reset[slot]!), asImage(start[slot]!)), `${key}, slot ${slot}`).toBe(0);
  }
});

test('the demo reflows at 320 px: nothing scrolls sideways', async ({ page }) => {
  // Tall enough for the three stacked squares to be on screen (a viewport off screen does not draw, and is not ready).
  await page.setViewportSize({ width: 320, height: 1800 });
  await page.goto(DEMO_URL);
  await expect(page.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const widths = await page.evaluate(() => ({
    document: document.documentElement.scrollWidth,
    body: document.body.scrollWidth,
  }));
  expect(widths.document, 'the page scrolls sideways').toBeLessThanOrEqual(320);
  expect(widths.body).toBeLessThanOrEqual(320);
});

/** A value unlike the default for each prop that changes the picture, and what the Phong viewport's name then says. */
const CHANGES: Record<string, { value: unknown; says: string }> = {
  mesh: { value: 'cube', says: 'Phong shading of the cube, gold' },
  light: { value: { position: [-2, 1, 4] }, says: 'light at (-2, 1, 4)' },
  zoom: { value: 2, says: 'zoomed 2×' },
  material: { value: 'jade', says: 'of the sphere low, jade,' },
  scale: { value: [1.5, 0.5, 1], says: 'scaled (1.5, 0.5, 1)' },
  normalMatrix: { value: 'model-view', says: 'normals by the model-view matrix' },
  rotation: { value: [0, Math.sin(Math.PI / 12), 0, Math.cos(Math.PI / 12)], says: 'turned 30° about y' },
  background: { value: '#ffffff', says: 'on #ffffff' },
  mode: { value: 'points', says: 'drawn as points' },
  debug: { value: { phong: { normals: true } }, says: 'showing normals as colours' },
  // Own uniforms belong to a model made by defineShadingModel: checked on the toon model of harness/models.html.
  uniforms: { value: { toon: { uBands: 2 } }, says: 'uBands 2' },
};

const KEYS = 'Drag or use the arrow keys to turn it; double-click, Home or 0 resets it.';
const escape = (text: string) => text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');

test('each viewport is an image named after what it shows, and the name follows every prop that changes the picture', async ({
  page,
}) => {
  const base = { mesh: 'sphere-low', controls: false, antialias: false };
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', width: 964, props: base }]);
  await waitReady(page, 'a');
  const root = page.locator('#a');
  await expect(root.getByRole('figure', { name: 'Flat, Gouraud and Phong shading of the sphere low' })).toHaveCount(1);
  for (const model of ['Flat', 'Gouraud', 'Phong'])
    await expect(
      root.getByRole('img', { name: `${model} shading of the sphere low, gold, light at (3, 4, 5). ${KEYS}` }),
    ).toHaveCount(1);
  const phong = canvasOf(page, 'a', 'phong');
  // The props that change the picture, read from the prop table, with the mesh, the mode and the debug views.
  const { SCENE_PROP_NAMES } = await import('../../packages/shading-viewports/src/props/sceneProps');
  for (const name of ['mesh', ...SCENE_PROP_NAMES, 'mode', 'debug']) {
    const change = CHANGES[name];
    expect(change, `no change for the scene prop ${name}: add one to CHANGES`).toBeDefined();
    if (name === 'uniforms') continue;
    await renderInstances(page, [{ id: 'a', width: 964, props: { ...base, [name]: change!.value } }]);
    await expect(phong, name).toHaveAccessibleName(new RegExp(escape(change!.says)));
    await renderInstances(page, [{ id: 'a', width: 964, props: base }]);
    await expect(phong, `${name} back`).not.toHaveAccessibleName(new RegExp(escape(change!.says)));
  }

  const models = (props: Record<string, unknown>) =>
    page.evaluate((p) => window.modelsPage.render([{ id: 'm', models: ['toon'], props: p }]), props);
  await page.goto(`${HARNESS_URL}/models.html`);
  await page.waitForFunction(() => typeof window.modelsPage?.render === 'function');
  await models({ controls: false });
  const toon = page.locator('#m [data-shading="toon"] canvas');
  await expect(toon).toHaveAccessibleName(/^Toon shading of the mesh, gold, light at \(3, 4, 5\)\. /);
  await models({ controls: false, uniforms: CHANGES.uniforms!.value });
  await expect(toon).toHaveAccessibleName(new RegExp(escape(CHANGES.uniforms!.says)));
});

test('the name follows the arrow keys and the reset key after a pause, and not during a drag', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [{ id: 'a', width: 964, props: { mesh: 'sphere-low', controls: false } }]);
  await waitReady(page, 'a');
  const gouraud = page.locator('#a').getByRole('img', { name: /^Gouraud shading/ });
  await expect(gouraud).toHaveAccessibleName(/light at \(3, 4, 5\)\. /);
  await gouraud.focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await expect(gouraud).toHaveAccessibleName(/, turned 30° about y\. /);
  await page.keyboard.press('Home');
  await expect(gouraud).toHaveAccessibleName(/light at \(3, 4, 5\)\. /);

  const box = (await gouraud.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 60, box.y + box.height / 2, { steps: 4 });
  await waitReady(page, 'a');
  // Held still for twice the name's delay (400 ms) with the button down: the drag is not over, the name waits.
  await page.waitForTimeout(800);
  await expect(gouraud).toHaveAccessibleName(/light at \(3, 4, 5\)\. /);
  await page.mouse.up();
  await expect(gouraud).toHaveAccessibleName(/, turned \d+° about y\. /);
});

test('label and description name and describe the figure', async ({ page }) => {
  await openHarness(page);
  await renderInstances(page, [
    {
      id: 'a',
      width: 964,
      props: {
        mesh: 'sphere-low',
        controls: false,
        label: 'Figure 2: three shadings of a sphere',
        description: 'Look where the highlight is in each.',
      },
    },
  ]);
  await waitReady(page, 'a');
  const figureRole = page.locator('#a').getByRole('figure', { name: 'Figure 2: three shadings of a sphere' });
  await expect(figureRole).toHaveAccessibleDescription('Look where the highlight is in each.');
  // Read by screen readers, not drawn: no text of the page holds it.
  await expect(page.locator('#a')).not.toContainText('highlight');
});

test('the element: label and description attributes, and the text inside its tag, less its notes, kept as the description', async ({
  page,
}) => {
  await page.goto(`${EMBED_URL}/element.html`);
  await expect(page.locator('#figure [data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await page.evaluate(() => {
    document.querySelector('#figure')?.remove();
    const withText = document.createElement('shading-viewports');
    withText.id = 'text';
    withText.setAttribute('mesh', 'sphere-low');
    withText.setAttribute('controls', 'false');
    withText.setAttribute('label', 'Figure 1: the sphere');
    // Notes marked data-fallback (for a page whose script did not load), at any depth, and comments are not read.
    withText.innerHTML =
      'The sphere in <em>three</em> shadings.<!-- figure 1 -->\n   <p>Compare the highlights.<small data-fallback>' +
      ' (Script missing.)</small></p><span data-fallback>If this note stays, the script did not load.</span>';
    const withAttribute = document.createElement('shading-viewports');
    withAttribute.id = 'attribute';
    withAttribute.setAttribute('mesh', 'cube');
    withAttribute.setAttribute('controls', 'false');
    withAttribute.setAttribute('description', 'A cube, lit from the right.');
    withAttribute.textContent = 'Not this text.';
    document.body.append(withText, withAttribute);
  });
  const text = page.locator('#text').getByRole('figure', { name: 'Figure 1: the sphere' });
  await expect(text).toHaveAccessibleDescription('The sphere in three shadings. Compare the highlights.');
  const attribute = page
    .locator('#attribute')
    .getByRole('figure', { name: 'Flat, Gouraud and Phong shading of the cube' });
  await expect(attribute).toHaveAccessibleDescription('A cube, lit from the right.');
  // An attribute set later wins over the tag's text; removed, the text is back.
  await page.evaluate(() => document.querySelector('#text')?.setAttribute('description', 'Now this.'));
  await expect(text).toHaveAccessibleDescription('Now this.');
  await page.evaluate(() => document.querySelector('#text')?.removeAttribute('description'));
  await expect(text).toHaveAccessibleDescription('The sphere in three shadings. Compare the highlights.');
  // The element taken off the page gives its text back.
  const back = await page.evaluate(() => {
    const element = document.querySelector('#text')!;
    element.remove();
    return new Promise<string>((resolve) => queueMicrotask(() => queueMicrotask(() => resolve(element.innerHTML))));
  });
  expect(back).toContain('The sphere in <em>three</em> shadings.');
});
