// Proves the custom element on plain HTML pages served as static files (no bundler): one script tag defines
// <shading-viewports>; attributes render and update live with `ready` events; a broken mesh fires `error` with its
// message shown inside; a bad attribute warns and still renders; it works under a strict CSP; twelve figures on one
// page all render when scrolled to, without "Too many active WebGL contexts", and an off-screen figure keeps its canvas
// and its picture.
import type { Page } from '@playwright/test';
import { EMBED_URL, expect, expectShaded, pixelsOf, test, countDifferent } from './support';

/** Records the elements' `ready` and `error` events and the page's live WebGL contexts, from before any script runs. */
async function instrument(page: Page) {
  await page.addInitScript(() => {
    const log = {
      events: [] as Array<{ id: string; type: string; message?: string }>,
      live: 0,
      maxLive: 0,
      created: 0,
    };
    (window as unknown as { embedLog: typeof log }).embedLog = log;
    for (const type of ['ready', 'error']) {
      document.addEventListener(
        type,
        (event) => {
          const target = event.target as HTMLElement;
          if (target.localName !== 'shading-viewports') return;
          log.events.push({ id: target.id, type, message: (event as CustomEvent<Error>).detail?.message });
        },
        true,
      );
    }
    const getContext = HTMLCanvasElement.prototype.getContext;
    const seen = new WeakSet<object>();
    HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, kind: string, ...rest: unknown[]) {
      const context = (
        getContext as (this: HTMLCanvasElement, k: string, ...r: unknown[]) => RenderingContext | null
      ).call(this, kind, ...rest);
      if (context && kind.startsWith('webgl') && !seen.has(context)) {
        seen.add(context);
        log.created++;
        log.live++;
        log.maxLive = Math.max(log.maxLive, log.live);
        this.addEventListener('webglcontextlost', () => log.live--);
      }
      return context;
    } as typeof getContext;
  });
}

type EmbedLog = {
  events: Array<{ id: string; type: string; message?: string }>;
  live: number;
  maxLive: number;
  created: number;
};
const embedLog = (page: Page) => page.evaluate(() => (window as unknown as { embedLog: EmbedLog }).embedLog);

test('one script tag and one element: the figure renders and fires ready', async ({ page }) => {
  const messages: string[] = [];
  page.on('console', (m) => messages.push(m.text()));
  await instrument(page);
  await page.goto(`${EMBED_URL}/element.html`);
  const figure = page.locator('#figure');
  await expect(figure.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  for (const model of ['flat', 'gouraud', 'phong'])
    expectShaded(await pixelsOf(figure.locator(`[data-shading="${model}"] canvas`)), model);
  expect((await embedLog(page)).events.filter((e) => e.type === 'ready')).toHaveLength(1);
  expect(await page.evaluate(() => customElements.get('shading-viewports') !== undefined)).toBe(true);
  // The second copy of the script found the element defined and left it alone.
  expect(messages.filter((m) => /already been (defined|used)/i.test(m))).toEqual([]);
  await expect(figure.getByLabel('light x', { exact: true })).toHaveValue('3.0');
});

test('changing an attribute updates the picture live and fires ready again', async ({ page }) => {
  await instrument(page);
  await page.goto(`${EMBED_URL}/element.html`);
  const root = page.locator('#figure [data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  const before = await pixelsOf(page.locator('#figure [data-shading="phong"] canvas'));
  const readyRightAfter = await page.evaluate(() => {
    const element = document.getElementById('figure')!;
    element.setAttribute('light', '-4,1,3');
    element.setAttribute('light-color', '#ff8040');
    return element.querySelector('[data-shading-viewports]')!.getAttribute('data-ready');
  });
  expect(readyRightAfter).toBe('false');
  await expect(root).toHaveAttribute('data-ready', 'true');
  const after = await pixelsOf(page.locator('#figure [data-shading="phong"] canvas'));
  expect(countDifferent(before, after, 2)).toBeGreaterThan(1000);
  await expect.poll(async () => (await embedLog(page)).events.filter((e) => e.type === 'ready').length).toBe(2);
  await expect(page.locator('#figure').getByLabel('light x', { exact: true })).toHaveValue('-4.0');

  // models, material and controls follow too.
  await page.evaluate(() => {
    const element = document.getElementById('figure')!;
    element.setAttribute('models', 'phong,flat');
    element.setAttribute('material', 'jade');
    element.setAttribute('controls', 'false');
  });
  await expect(root).toHaveAttribute('data-ready', 'true');
  await expect(page.locator('#figure [data-shading]')).toHaveCount(2);
  await expect(page.locator('#figure [data-shading]').first()).toHaveAttribute('data-shading', 'phong');
  await expect(page.locator('#figure input')).toHaveCount(0);
});

test('a broken mesh fires error with the message that the element shows', async ({ page }) => {
  await instrument(page);
  await page.goto(`${EMBED_URL}/element.html`);
  await expect(page.locator('#figure [data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await page.evaluate(() =>
    document.getElementById('figure')!.setAttribute('mesh', '/fixtures/broken/index-out-of-range.json'),
  );
  const alert = page.locator('#figure [role="alert"]');
  await expect(alert).toContainText('indices[2] = 7 but the mesh has 3 vertices');
  const errors = (await embedLog(page)).events.filter((e) => e.type === 'error');
  expect(errors).toHaveLength(1);
  await expect(alert).toHaveText(errors[0]!.message!);
});

test('a bad attribute warns in the console and in the element, and the figure still renders', async ({ page }) => {
  const warnings: string[] = [];
  page.on('console', (m) => m.type() === 'warning' && warnings.push(m.text()));
  await instrument(page);
  await page.goto(`${EMBED_URL}/element.html`);
  await page.evaluate(() => {
    const element = document.getElementById('figure')!;
    element.setAttribute('zoom', 'big');
    element.setAttribute('light', '1,2');
  });
  await expect(page.locator('#figure [data-shading-attributes]')).toContainText('zoom="big" is not a number');
  await expect(page.locator('#figure [data-shading-attributes]')).toContainText('light="1,2" must be three numbers');
  expect(warnings.some((w) => w.includes('zoom="big" is not a number'))).toBe(true);
  await expect(page.locator('#figure [data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  expectShaded(await pixelsOf(page.locator('#figure [data-shading="phong"] canvas')), 'phong');
});

test('every prop is a property of the element: it wins over the attribute, works when set before the element is defined, and toPNG exports', async ({
  page,
}) => {
  await instrument(page);
  // A property set on the element before the script defines it (the upgrade case) must still arrive.
  await page.addInitScript(() => {
    document.addEventListener('DOMContentLoaded', () => {
      (document.getElementById('figure') as unknown as { models: string[] }).models = ['gouraud', 'phong'];
    });
  });
  await page.goto(`${EMBED_URL}/element.html`);
  const figure = page.locator('#figure');
  await expect(figure.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  await expect(figure.locator('[data-shading]')).toHaveCount(2);
  const before = await pixelsOf(figure.locator('[data-shading="phong"] canvas'));
  // An object only JavaScript can give: a student shader that paints everything one colour.
  await page.evaluate(() => {
    const element = document.getElementById('figure') as unknown as { shaders: unknown; zoom: number };
    element.shaders = {
      phong: {
        vertexShader: 'void main() { gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }',
        fragmentShader: 'out vec4 fragColor; void main() { fragColor = vec4(0.0, 1.0, 0.0, 1.0); }',
      },
    };
    element.zoom = 0.5;
    document.getElementById('figure')!.setAttribute('zoom', '2');
  });
  await expect(figure.locator('[data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  const green = await pixelsOf(figure.locator('[data-shading="phong"] canvas'));
  const centre = (Math.floor(green.height / 2) * green.width + Math.floor(green.width / 2)) * 4;
  expect([green.data[centre], green.data[centre + 1], green.data[centre + 2]]).toEqual([0, 255, 0]);
  // zoom 0.5 from the property, not 2 from the attribute: the teapot is small, its corner pixels are background.
  expect(countDifferent(before, green, 2)).toBeGreaterThan(0);
  const corner = (Math.round(green.height * 0.2) * green.width + Math.round(green.width * 0.2)) * 4;
  expect([green.data[corner], green.data[corner + 1], green.data[corner + 2]]).toEqual([38, 38, 38]);
  const png = await page.evaluate(async () => {
    const blob = await (document.getElementById('figure') as unknown as { toPNG(): Promise<Blob> }).toPNG();
    return { type: blob.type, size: blob.size };
  });
  expect(png.type).toBe('image/png');
  expect(png.size).toBeGreaterThan(1000);
});

test('works under a strict Content-Security-Policy (script-src self, no eval)', async ({ page }) => {
  const violations: string[] = [];
  page.on('console', (m) => /Content Security Policy|Refused to/i.test(m.text()) && violations.push(m.text()));
  const response = await page.goto(`${EMBED_URL}/csp-element.html`);
  expect(response?.headers()['content-security-policy']).toBe("script-src 'self'");
  const root = page.locator('#figure [data-shading-viewports]');
  await expect(root).toHaveAttribute('data-ready', 'true');
  const box = (await page.locator('#figure [data-shading="phong"] canvas').boundingBox())!;
  expect(box.height).toBeCloseTo(340, 0);
  expectShaded(await pixelsOf(page.locator('#figure [data-shading="phong"] canvas')), 'phong');
  expect(violations).toEqual([]);
});

test('twelve figures on one page: each renders when scrolled to, and back up, within the context limit', async ({
  page,
}) => {
  // 24 visits of three viewports each: about 80 s on two shared cores, too close to the default 90 s.
  test.setTimeout(180_000);
  const messages: string[] = [];
  page.on('console', (m) => messages.push(m.text()));
  await instrument(page);
  await page.goto(`${EMBED_URL}/many.html`);
  const ids = Array.from({ length: 12 }, (_, i) => `f${i + 1}`);
  const visit = async (id: string) => {
    await page.locator(`#${id}`).scrollIntoViewIfNeeded();
    await expect(page.locator(`#${id} [data-shading-viewports]`)).toHaveAttribute('data-ready', 'true');
    for (const model of ['flat', 'gouraud', 'phong']) {
      const canvas = page.locator(`#${id} [data-shading="${model}"] canvas`);
      await expect(canvas).toHaveCount(1);
      expectShaded(await pixelsOf(canvas), `${id} ${model}`);
    }
  };
  for (const id of ids) await visit(id);
  for (const id of [...ids].reverse()) await visit(id);
  const log = await embedLog(page);
  console.log(
    `12 figures: at most ${log.maxLive} live WebGL contexts, ${log.created} created while scrolling down and back up`,
  );
  expect(log.maxLive).toBeLessThanOrEqual(15);
  expect(messages.filter((m) => /too many active webgl contexts/i.test(m))).toEqual([]);
  // An off-screen figure keeps its one canvas (no still image swapped in), and that canvas still shows its last
  // picture when scrolled back: judged right away, before anything could draw it again.
  await page.locator('#f1').scrollIntoViewIfNeeded();
  await expect(page.locator('#f12')).not.toBeInViewport();
  for (const model of ['flat', 'gouraud', 'phong']) {
    await expect(page.locator(`#f12 [data-shading="${model}"] canvas`)).toHaveCount(1);
    await expect(page.locator(`#f12 [data-shading="${model}"] img`)).toHaveCount(0);
  }
  await page.locator('#f12').scrollIntoViewIfNeeded();
  for (const model of ['flat', 'gouraud', 'phong'])
    expectShaded(await pixelsOf(page.locator(`#f12 [data-shading="${model}"] canvas`)), `f12 ${model} scrolled back`);
});
