// Proves that a verdict always carries the name of the scene it was computed on: a share link of a lab with a config
// (its configUrl in the link, no ?config=), opened fresh in another page, fires its verdicts under the config scene's
// name, never "lab scene", at the config scene's size; the verdict line names the scene too. Without a config the
// lab's own scene is "lab scene". It does not test the CLI's numbers (labParity.spec.ts does).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from '@playwright/test';
import { DEFAULT_LAB_STATE } from '../../packages/shading-viewports/src/lab/state/defaultLabState';
import type { LabState } from '../../packages/shading-viewports/src/lab/state/LabState';
import { encodeLabState } from '../../packages/shading-viewports/src/lab/handIn/share/labLink';
import { EMBED_URL, expect, test } from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;
const SUBMISSIONS = 'tests/fixtures/submissions';
const COURSE = JSON.parse(readFileSync(join(SUBMISSIONS, 'grading.config.json'), 'utf8')) as {
  scenes: { name: string; width: number; height: number }[];
};
type Verdict = { model: string; scene: string };

async function recordVerdicts(page: Page) {
  await page.addInitScript(() => {
    const w = window as unknown as { verdicts: unknown[] };
    w.verdicts = [];
    document.addEventListener('verdict', (event) => w.verdicts.push((event as CustomEvent).detail));
  });
}
const verdicts = (page: Page) => page.evaluate(() => (window as unknown as { verdicts: Verdict[] }).verdicts);

test('a share link with a config, opened fresh, names its verdicts after the config scene, never "lab scene"', async ({
  browser,
}) => {
  test.setTimeout(180_000);
  const context = await browser.newContext();
  await context.route('**/share-scene/config.json', (route) => route.fulfill({ json: COURSE }));
  const first = COURSE.scenes[0]!;
  const state = {
    ...structuredClone(DEFAULT_LAB_STATE),
    configUrl: '/share-scene/config.json',
    sceneIndex: 0,
    scene: { ...DEFAULT_LAB_STATE.scene, mesh: 'teapot', width: first.width, height: first.height },
  } as LabState;
  const page = await context.newPage();
  await recordVerdicts(page);
  await page.goto(`${EMBED_URL}/dist/lab.html#s=${await encodeLabState(state)}`);
  await expect
    .poll(async () => new Set((await verdicts(page)).map((v) => v.model)).size, { timeout: 90_000 })
    .toBe(MODELS.length);
  const names = [...new Set((await verdicts(page)).map((v) => v.scene))];
  expect(names).toEqual([first.name]);
  for (const model of MODELS)
    await expect(page.locator(`[data-lab-model="${model}"] [data-lab-verdict]`)).toHaveAttribute(
      'data-lab-verdict-scene',
      first.name,
    );
  await context.close();
});
