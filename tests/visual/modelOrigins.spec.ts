// Proves the lab's rule for a config's model modules, with two origins (the embed server's two ports): a config from
// another origin that names a module is refused with a sentence, and so is a same-origin config naming a module on
// another origin, with no module requested; the page's URL cannot allow an origin (lab.html takes no such
// parameter); embed.html loads no module at all. It does not test a module that loads (the lab drawing the model).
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

const REFUSED_CONFIG =
  /is on another origin \(http:\/\/127\.0\.0\.1:\d+\) than this page \(http:\/\/127\.0\.0\.1:\d+\) and names a model module \(toon\)/;

test.describe("a config's model modules", () => {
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
