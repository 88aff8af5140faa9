// Proves the lab's layout and keyboard use: at 1280 × 800 and on a 390 × 844 phone an edit typed into the editor changes
// the edited model's picture and verdict while both stay on the screen, without scrolling; at 320 px nothing scrolls
// sideways; the pictures take the arrow keys for the inspector's cursor (Enter pins it, Shift and an arrow turn the
// mesh) with a marker on the inspected pixel; the splitter resizes the editor from the keyboard; the heat map has a
// legend in words and numbers; a verdict is one line that names the first limit missed once; the inspector says when
// the colour is clamped. It does not check the inspector's numbers (labInspector.spec.ts) or the grading (lab.spec.ts).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from '@playwright/test';
import { PNG } from 'pngjs';
import { DEFAULT_LAB_STATE } from '../../packages/shading-viewports/src/lab/state/defaultLabState';
import type { LabState } from '../../packages/shading-viewports/src/lab/state/LabState';
import { encodeLabState } from '../../packages/shading-viewports/src/lab/handIn/share/labLink';
import { EMBED_URL, expect, shownPictures, test } from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;
const SUBMISSIONS = 'tests/fixtures/submissions';

type LabElement = HTMLElement & {
  getState(): LabState;
  inspect(model: string, x: number, y: number): { pixel: { lighting: Record<string, number[]> | null } | null } | null;
};

/** The course's correct programs (tests/fixtures/submissions/own-es300) with the course config's bindings. */
function correctState(): LabState {
  const config = JSON.parse(readFileSync(join(SUBMISSIONS, 'grading.config.json'), 'utf8')) as {
    bindings: LabState['bindings'];
  };
  const state = structuredClone({ ...DEFAULT_LAB_STATE, convention: 'course', bindings: config.bindings }) as LabState;
  for (const model of MODELS) {
    const read = (stage: string) => readFileSync(join(SUBMISSIONS, 'own-es300', `${model}.${stage}.glsl`), 'utf8');
    state.sources[model] = { vertexShader: read('vert'), fragmentShader: read('frag') };
  }
  return state;
}

/** Opens dist/lab.html (with a share link of `state`, or the starters) and waits for every model's first verdict. */
async function openLab(page: Page, state: LabState | null) {
  const hash = state ? `#s=${await encodeLabState(state)}` : '';
  await page.goto(`${EMBED_URL}/dist/lab.html${hash}`);
  await settled(page);
}

async function settled(page: Page) {
  await page.waitForFunction(
    () => {
      const statuses = [...document.querySelectorAll('[data-lab-status]')].map((e) =>
        e.getAttribute('data-lab-status'),
      );
      return statuses.length > 0 && statuses.every((s) => s === 'ok' || s === 'error');
    },
    null,
    { timeout: 60_000 },
  );
}

/** The element's box in the viewport, and whether all of it is inside the viewport. */
async function onScreen(page: Page, selector: string) {
  return page.locator(selector).evaluate((element) => {
    const r = element.getBoundingClientRect();
    return {
      box: [r.left, r.top, r.right, r.bottom],
      inside: r.left >= 0 && r.top >= 0 && r.right <= window.innerWidth && r.bottom <= window.innerHeight,
    };
  });
}

const studentCanvas = (model: string) => `[data-lab-model="${model}"] [data-lab-picture="student"] .sv-lab-live canvas`;

for (const screen of [
  { name: 'a 1280 × 800 screen', width: 1280, height: 800, scale: 1, mobile: false },
  { name: 'a 390 × 844 phone', width: 390, height: 844, scale: 2, mobile: true },
]) {
  test(`on ${screen.name}, an edit typed at the starter's TODO changes the edited model's picture and verdict, both on the screen, without scrolling`, async ({
    browser,
  }) => {
    test.setTimeout(120_000);
    const context = await browser.newContext({
      viewport: { width: screen.width, height: screen.height },
      deviceScaleFactor: screen.scale,
      isMobile: screen.mobile,
      hasTouch: screen.mobile,
    });
    const page = await context.newPage();
    // The starters (the course's), on the tab a new lab opens: the first model's fragment shader.
    await openLab(page, null);
    const edited = 'flat';
    await expect(page.locator(`[data-lab-strip="${edited}"]`)).toHaveAttribute('aria-pressed', 'true');
    // The first screen says what to do: a heading, the task in a sentence, and the starter's TODO in the editor.
    await expect(page.locator('.sv-lab-head h2')).toHaveText('Shader lab');
    await expect(page.locator('.sv-lab-head p')).toContainText('TODO');
    const todo = page.locator('[data-lab-editor] .cm-line', { hasText: 'TODO' });
    const line = page.locator('[data-lab-editor] .cm-line', { hasText: 'vec3 color = uKa;' });
    // On the phone the reference and the difference are a swipe away, in the pictures' own scrolling row.
    const wanted = [
      studentCanvas(edited),
      `[data-lab-model="${edited}"] [data-lab-verdict]`,
      `[data-lab-model="${edited}"] [data-lab-numbers]`,
      ...(screen.mobile ? [] : [`[data-lab-model="${edited}"] [data-lab-picture="reference"]`]),
    ];
    for (const selector of wanted)
      expect((await onScreen(page, selector)).inside, `${selector} on the first screen`).toBe(true);
    const todoBox = (await todo.boundingBox())!;
    expect(todoBox.y + todoBox.height, 'the TODO on the first screen').toBeLessThanOrEqual(screen.height);
    // On a phone, the edited model's picture is just above the editor.
    if (screen.mobile) {
      const picture = (await page.locator(`[data-lab-model="${edited}"] [data-lab-picture="student"]`).boundingBox())!;
      const editor = (await page.locator('[data-lab-editor]').boundingBox())!;
      expect(editor.y - (picture.y + picture.height), 'picture to editor').toBeLessThan(120);
      expect(editor.y).toBeGreaterThan(picture.y + picture.height);
    } else {
      // The editor is at least half the lab's width.
      const lab = (await page.locator('[data-shading-lab]').boundingBox())!;
      const editor = (await page.locator('[data-lab-editor]').boundingBox())!;
      expect(editor.width).toBeGreaterThanOrEqual((lab.width - 20 - 14) / 2 - 1);
      // The starter's TODO comment fits the editor's default width: one line, not wrapped.
      const lineHeight = await todo.evaluate((e) => parseFloat(getComputedStyle(e).lineHeight));
      expect(todoBox.height, 'the TODO line is not wrapped').toBeLessThan(1.5 * lineHeight);
    }

    const before = {
      numbers: await page.locator(`[data-lab-model="${edited}"] [data-lab-numbers]`).textContent(),
      pixels: (await shownPictures(page.locator(studentCanvas(edited))))[0]!,
    };
    // A student's edit: a tap or click at the end of the visible line after the TODO, then typing.
    await line.click();
    await page.keyboard.press('End');
    await page.keyboard.press('ArrowLeft');
    await page.keyboard.type(' * 0.5 + uKd');
    await expect(page.locator(`[data-lab-model="${edited}"] [data-lab-numbers]`)).not.toHaveText(before.numbers!, {
      timeout: 30_000,
    });
    await settled(page);
    const after = (await shownPictures(page.locator(studentCanvas(edited))))[0]!;
    let changed = 0;
    for (let i = 0; i < after.data.length; i += 4) if (Math.abs(after.data[i]! - before.pixels.data[i]!) > 8) changed++;
    expect(changed, 'pixels of the edited model’s picture that changed').toBeGreaterThan(1000);
    expect(await page.evaluate(() => [window.scrollX, window.scrollY]), 'the page did not scroll').toEqual([0, 0]);
    for (const selector of [...wanted, '[data-lab-editor] .cm-line:has-text("TODO")'])
      expect((await onScreen(page, selector)).inside, `${selector} on the screen after the edit`).toBe(true);
    await context.close();
  });
}

test('at 320 px nothing scrolls sideways: the draw select fits, the bindings table scrolls in its own box', async ({
  browser,
}) => {
  test.setTimeout(120_000);
  const context = await browser.newContext({ viewport: { width: 320, height: 640 } });
  const page = await context.newPage();
  const state = correctState();
  await openLab(page, state);
  await page.locator('[data-lab-bindings] summary').click();
  await expect(page.locator('[data-lab-bindings] table')).toBeVisible();
  await page.locator('[data-lab-mode]').selectOption('colors');
  const widths = await page.evaluate(() => ({
    scroll: document.scrollingElement!.scrollWidth,
    select: document.querySelector('[data-lab-mode]')!.getBoundingClientRect().right,
    table: document.querySelector('[data-lab-bindings] table')!.getBoundingClientRect().right,
  }));
  expect(widths.scroll).toBeLessThanOrEqual(320);
  expect(widths.select).toBeLessThanOrEqual(320);
  expect(widths.table).toBeLessThanOrEqual(320);
  await context.close();
});

test('the pictures take the arrow keys for the inspector’s cursor, Enter pins it, Shift and an arrow turn the mesh; a marker shows the pixel', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openLab(page, correctState());
  const lab = page.locator('shading-lab');
  const rotation = () => lab.evaluate((e) => (e as LabElement).getState().scene.rotation);
  const turned = await rotation();
  const picture = page.locator('[data-lab-model="flat"] [data-lab-picture="reference"] .sv-lab-pointer');
  await expect(picture).toHaveAttribute('aria-label', /arrow keys move the inspector’s cursor.*Enter pins it/);
  await expect(picture).toHaveAttribute('aria-label', /Shift and the arrow keys.*turn the mesh/);
  // Tab order reaches the picture (from the model strip before it).
  await page.locator('[data-lab-strip="phong"]').focus();
  let reached = false;
  for (let i = 0; i < 8 && !reached; i++) {
    await page.keyboard.press('Tab');
    reached = await picture.evaluate((e) => e === document.activeElement);
  }
  expect(reached, 'Tab reaches the flat reference picture').toBe(true);
  const inspector = page.locator('[data-lab-model="flat"] [data-lab-inspector]');
  await page.keyboard.press('ArrowRight');
  await expect(inspector).toContainText('Flat, pixel (150, 150)');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowDown');
  await expect(inspector).toContainText('Flat, pixel (151, 151)');
  await page.keyboard.press('Control+ArrowLeft');
  await expect(inspector).toContainText('Flat, pixel (141, 151)');
  await expect(inspector).toContainText('N·L');
  expect(await rotation(), 'the arrows alone do not turn the mesh').toEqual(turned);
  // The marker sits on that pixel in each of the model's three pictures.
  const markers = page.locator('[data-lab-model="flat"] [data-lab-marker]');
  await expect(markers).toHaveCount(3);
  const box = (await page.locator('[data-lab-model="flat"] [data-lab-picture="reference"]').boundingBox())!;
  const marker = (await markers.nth(1).boundingBox())!;
  expect(Math.abs(marker.x + marker.width / 2 - (box.x + 141.5))).toBeLessThanOrEqual(1);
  expect(Math.abs(marker.y + marker.height / 2 - (box.y + 151.5))).toBeLessThanOrEqual(1);
  // Enter pins it: a mouse moving over another picture no longer moves it; Enter again unpins.
  await page.keyboard.press('Enter');
  await expect(inspector).toHaveAttribute('data-lab-pinned', 'true');
  await expect(markers.first()).toHaveAttribute('data-lab-marker', 'pinned');
  const gouraud = page.locator('[data-lab-model="gouraud"] [data-lab-picture="reference"] .sv-lab-pointer');
  await gouraud.hover({ position: { x: 140, y: 160 } });
  await expect(inspector).toContainText('Flat, pixel (141, 151) (pinned)');
  await picture.focus();
  await page.keyboard.press('Enter');
  await expect(inspector).toHaveAttribute('data-lab-pinned', 'false');
  await gouraud.hover({ position: { x: 150.5, y: 160.5 } });
  await expect(page.locator('[data-lab-model="gouraud"] [data-lab-inspector]')).toContainText(
    /Gouraud, pixel \(1(49|50|51), 1(59|60|61)\)/,
  );
  // Shift and an arrow turn the mesh.
  await picture.focus();
  await page.keyboard.press('Shift+ArrowRight');
  await expect.poll(rotation).not.toEqual(turned);
  // Tab leaves the picture: no trap.
  await page.keyboard.press('Tab');
  expect(await picture.evaluate((e) => e === document.activeElement)).toBe(false);
});

test('the splitter resizes the editor from the keyboard, never below half the width', async ({ page }) => {
  await openLab(page, correctState());
  const splitter = page.locator('[data-lab-splitter]');
  await expect(splitter).toHaveAttribute('role', 'separator');
  await expect(splitter).toHaveAttribute('aria-valuenow', '50');
  const width = async () => (await page.locator('[data-lab-editor]').boundingBox())!.width;
  const start = await width();
  await splitter.focus();
  await page.keyboard.press('ArrowLeft');
  await expect(splitter).toHaveAttribute('aria-valuenow', '55');
  expect(await width()).toBeGreaterThan(start + 40);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await expect(splitter).toHaveAttribute('aria-valuenow', '50');
  expect(Math.abs((await width()) - start)).toBeLessThanOrEqual(1);
  await page.keyboard.press('End');
  await expect(splitter).toHaveAttribute('aria-valuenow', '75');
});

test('the heat map’s legend gives numbers and “not compared” in words; a failing verdict is one line naming the first limit missed once', async ({
  page,
}) => {
  await openLab(page, null);
  const legend = page.locator('[data-lab-model="flat"] [data-lab-legend]');
  await expect(legend).toBeVisible();
  await expect(legend).toContainText('0 levels off');
  await expect(legend).toContainText('more than 2 (red)');
  await expect(legend).toContainText('not compared');
  // The starters fail on the mean error: said once, with its number once.
  const numbers = (await page.locator('[data-lab-model="flat"] [data-lab-numbers]').textContent())!;
  expect(numbers).toMatch(/^mean error \d+\.\d{3} levels · .* — missed: mean error above 1(;|$)/);
  expect(numbers.match(/\d+\.\d{3} levels/g)).toHaveLength(1);
  expect(numbers.match(/mean error/g)).toHaveLength(2);
});

test('the inspector says when the terms add up to more than 1 and the colour shown is clamped', async ({ page }) => {
  const state = correctState();
  // A white light on a bright material: the terms pass 1 on the highlight.
  state.scene = { ...state.scene, material: 'silver' };
  state.scene.light = { ...state.scene.light, color: '#ffffff' };
  await openLab(page, state);
  const found = await page.evaluate(() => {
    const lab = document.querySelector('shading-lab') as LabElement;
    for (let y = 40; y < 260; y += 2)
      for (let x = 40; x < 260; x += 2) {
        const l = lab.inspect('phong', x, y)?.pixel?.lighting;
        if (l && [0, 1, 2].some((c) => l.ambient![c]! + l.diffuse![c]! + l.specular![c]! > 1.02)) return { x, y };
      }
    return null;
  });
  expect(found, 'a pixel whose terms add up to more than 1').not.toBeNull();
  await page
    .locator('[data-lab-model="phong"] [data-lab-picture="reference"] .sv-lab-pointer')
    .click({ position: { x: found!.x + 0.5, y: found!.y + 0.5 } });
  const inspector = page.locator('[data-lab-model="phong"] [data-lab-inspector]');
  await expect(inspector).toContainText(`Phong, pixel (${found!.x}, ${found!.y}) (pinned)`);
  await expect(inspector.locator('[data-lab-clamped]')).toContainText('clamped');
});

/** The WCAG contrast ratio of two sRGB colours (0–255). */
function contrast(a: number[], b: number[]): number {
  const lum = (c: number[]) =>
    [0, 1, 2]
      .map((i) => c[i]! / 255)
      .map((v) => (v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4))
      .reduce((sum, v, i) => sum + v * [0.2126, 0.7152, 0.0722][i]!, 0);
  const [hi, lo] = [lum(a), lum(b)].sort((x, y) => y - x);
  return (hi! + 0.05) / (lo! + 0.05);
}

test('the lab’s own controls show a focus ring of at least 3:1 against what they cover: a picture, the splitter, a model button', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openLab(page, correctState());
  for (const selector of [
    '[data-lab-model="flat"] [data-lab-picture="student"] .sv-lab-pointer',
    '[data-lab-splitter]',
    '[data-lab-strip="gouraud"]',
  ]) {
    // Each is on the first screen at 1280 × 800.
    const target = page.locator(selector);
    await page.evaluate(() => window.scrollTo(0, 0));
    const box = (await target.boundingBox())!;
    const viewport = page.viewportSize()!;
    // The element's box and 4 px round it, as far as it is on the screen (the splitter runs down the whole lab).
    const x0 = Math.max(0, Math.floor(box.x - 4));
    const y0 = Math.max(0, Math.floor(box.y - 4));
    const clip = {
      x: x0,
      y: y0,
      width: Math.min(viewport.width, Math.ceil(box.x + box.width + 4)) - x0,
      height: Math.min(viewport.height, Math.ceil(box.y + box.height + 4)) - y0,
    };
    const shot = async () => PNG.sync.read(await page.screenshot({ clip, animations: 'disabled', caret: 'hide' }));
    await page.locator('body').evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    const before = await shot();
    // Focus from the keyboard (Shift+Tab back from the next stop), so that :focus-visible applies.
    await target.focus();
    await page.keyboard.press('Tab');
    await page.keyboard.press('Shift+Tab');
    expect(await target.evaluate((e) => e === document.activeElement), selector).toBe(true);
    const after = await shot();
    const ring = (x: number, y: number) => {
      const i = 4 * (y * after.width + x);
      const a = [after.data[i]!, after.data[i + 1]!, after.data[i + 2]!];
      const b = [before.data[i]!, before.data[i + 1]!, before.data[i + 2]!];
      return contrast(a, b) >= 3;
    };
    // Across the middle row, and down the middle column where the whole box is on the screen: at least 2 pixels of
    // the ring on each side, each changed by 3:1 or more.
    const row = Math.floor(after.height / 2);
    const column = Math.floor(after.width / 2);
    const count = (from: number, to: number, at: (k: number) => boolean) => {
      let n = 0;
      for (let k = from; k < to; k++) if (at(k)) n++;
      return n;
    };
    expect(
      count(0, column, (x) => ring(x, row)),
      `${selector}: ring on the left`,
    ).toBeGreaterThanOrEqual(2);
    expect(
      count(column, after.width, (x) => ring(x, row)),
      `${selector}: ring on the right`,
    ).toBeGreaterThanOrEqual(2);
    if (box.y >= 0 && box.y + box.height <= viewport.height) {
      expect(
        count(0, row, (y) => ring(column, y)),
        `${selector}: ring at the top`,
      ).toBeGreaterThanOrEqual(2);
      expect(
        count(row, after.height, (y) => ring(column, y)),
        `${selector}: ring at the bottom`,
      ).toBeGreaterThanOrEqual(2);
    }
  }
});
