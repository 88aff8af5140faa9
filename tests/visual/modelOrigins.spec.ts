// Proves the lab's rule for a config's model modules (docs/models.md), with two origins (the embed server's two
// ports): a config of the page's own origin loads its model's module and the lab grades the model (its starter, the
// model's own GLSL, passes); a config from another origin that names a module is refused with a sentence, and so is a
// same-origin config naming a module on another origin, with no module requested; the page's URL cannot allow an
// origin (lab.html takes no such parameter), the page's own `allow-model-origins` attribute can; embed.html loads no
// module at all. It does not test the CLI's loading (tests/cli/exampleModels.test.ts does).
import type { Page } from '@playwright/test';
import { EMBED_PARENT_URL, EMBED_URL, expect, test } from './support';

const CONFIG = '/fixtures/models/toon.json';

/** Every URL the page requests, from now on. */
function requests(page: Page): string[] {
  const urls: string[] = [];
  page.on('request', (request) => urls.push(request.url()));
  return urls;
}
const modules = (urls: string[]) => urls.filter((url) => url.endsWith('.mjs'));

/** The lab's first verdict of `model`, once it comes. */
async function verdictOf(page: Page, model: string) {
  const handle = await page.waitForFunction(
    (model) => {
      const events = (window as unknown as { modelVerdicts?: Array<{ model: string; passed: boolean }> }).modelVerdicts;
      return events?.find((e) => e.model === model) ?? null;
    },
    model,
    { timeout: 90_000 },
  );
  return (await handle.jsonValue()) as { model: string; passed: boolean };
}

async function recordVerdicts(page: Page) {
  await page.addInitScript(() => {
    const events: unknown[] = [];
    (window as unknown as { modelVerdicts: unknown[] }).modelVerdicts = events;
    document.addEventListener('verdict', (event) => events.push((event as CustomEvent).detail));
  });
}

const REFUSED_CONFIG =
  /is on another origin \(http:\/\/127\.0\.0\.1:\d+\) than this page \(http:\/\/127\.0\.0\.1:\d+\) and names a model module \(toon\)/;

test.describe("a config's model modules", () => {
  test("a config of the page's own origin loads its module; the lab grades the model", async ({ page }) => {
    const urls = requests(page);
    await recordVerdicts(page);
    await page.goto(`${EMBED_URL}/dist/lab.html?config=${encodeURIComponent(CONFIG)}`);
    const verdict = await verdictOf(page, 'toon');
    expect(verdict.passed, JSON.stringify(verdict)).toBe(true);
    expect(modules(urls)).toContain(`${EMBED_URL}/examples/models/toon.mjs`);
  });

  test('a config from another origin that names a module is refused, with a sentence; no module is requested', async ({
    page,
    allowConsoleErrors,
  }) => {
    allowConsoleErrors(/another origin/);
    const urls = requests(page);
    await page.goto(`${EMBED_URL}/dist/lab.html?config=${encodeURIComponent(EMBED_PARENT_URL + CONFIG)}`);
    await expect(page.getByRole('alert')).toContainText(REFUSED_CONFIG);
    expect(modules(urls)).toEqual([]);
  });

  test("a config of the page's origin naming a module on another origin is refused; nothing is requested", async ({
    page,
    allowConsoleErrors,
  }) => {
    allowConsoleErrors(/not on this page's origin/);
    const urls = requests(page);
    await page.route(`${EMBED_URL}/fixtures/models/foreign.json`, (route) =>
      route.fulfill({
        contentType: 'application/json',
        body: JSON.stringify({
          models: {
            toon: { module: `${EMBED_PARENT_URL}/examples/models/toon.mjs`, vertex: 'a.glsl', fragment: 'b.glsl' },
          },
          scenes: [{ mesh: 'sphere', width: 200, height: 200 }],
        }),
      }),
    );
    await page.goto(`${EMBED_URL}/dist/lab.html?config=/fixtures/models/foreign.json`);
    await expect(page.getByRole('alert')).toContainText(
      `the module ${EMBED_PARENT_URL}/examples/models/toon.mjs is not on this page's origin (${EMBED_URL}) nor on one the page allows (allow-model-origins), so it is not loaded`,
    );
    expect(modules(urls)).toEqual([]);
  });

  test("the page's URL cannot allow another origin", async ({ page, allowConsoleErrors }) => {
    allowConsoleErrors(/another origin/);
    const urls = requests(page);
    const other = encodeURIComponent(EMBED_PARENT_URL);
    await page.goto(
      `${EMBED_URL}/dist/lab.html?config=${encodeURIComponent(EMBED_PARENT_URL + CONFIG)}&allow-model-origins=${other}&allowModelOrigins=${other}`,
    );
    await expect(page.getByRole('alert').filter({ hasText: 'The grading config' })).toContainText(REFUSED_CONFIG);
    // lab.html names the parameters it does not take.
    await expect(page.getByRole('alert').filter({ hasText: 'Unknown URL parameter' })).toContainText(
      '"allow-model-origins", "allowModelOrigins"',
    );
    expect(modules(urls)).toEqual([]);
  });

  test("the page's own allow-model-origins attribute allows another origin's config and module", async ({ page }) => {
    const urls = requests(page);
    await recordVerdicts(page);
    await page.goto(`${EMBED_URL}/models.html`);
    await page.waitForFunction(() => (window as unknown as { modelsReady?: boolean }).modelsReady === true);
    // The page's own script writes the lab, with the origin its author allows.
    await page.evaluate(
      ({ other, config }) => {
        const lab = document.createElement('shading-lab');
        lab.setAttribute('allow-model-origins', other);
        lab.setAttribute('config', config);
        document.body.append(lab);
      },
      { other: EMBED_PARENT_URL, config: EMBED_PARENT_URL + CONFIG },
    );
    const verdict = await verdictOf(page, 'toon');
    expect(verdict.passed, JSON.stringify(verdict)).toBe(true);
    expect(modules(urls)).toContain(`${EMBED_PARENT_URL}/examples/models/toon.mjs`);
  });

  test('embed.html loads no module: a model of its URL that no module registered is an unknown model', async ({
    page,
    allowConsoleErrors,
  }) => {
    allowConsoleErrors(/toon/);
    const urls = requests(page);
    await page.goto(
      `${EMBED_URL}/dist/embed.html?mesh=sphere&models=phong,toon&module=${encodeURIComponent('/examples/models/toon.mjs')}&config=${encodeURIComponent(CONFIG)}`,
    );
    await expect(page.getByText(/toon/).first()).toBeVisible();
    expect(modules(urls)).toEqual([]);
    expect(urls.filter((url) => url.includes('/fixtures/models/'))).toEqual([]);
  });
});
