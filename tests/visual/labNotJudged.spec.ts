// Proves that the lab judges as fairly as the grader: a scene whose mask keeps too few pixels to compare is "not
// judged here", never "fail", with the reason in the student's words, in the verdict line, the live region and the
// verdict event (judged false, passed true), whatever the student's picture. The torus at 300 × 300 in flat shading
// (a share link) and a config scene drawn small on purpose (zoom 0.3, every model) are; the torus in Gouraud and Phong
// shading is judged and passes. The CLI's side (no points lost in any format): tests/cli/notJudged.test.ts.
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
  models: Record<string, { vertex: string; fragment: string }>;
  bindings: LabState['bindings'];
};
type Verdict = { model: string; scene: string; passed: boolean; judged: boolean; compared: number };

function sourcesOf(folder: string): LabState['sources'] {
  const read = (model: string, stage: string) =>
    readFileSync(join(SUBMISSIONS, folder, `${model}.${stage}.glsl`), 'utf8');
  return Object.fromEntries(
    MODELS.map((model) => [model, { vertexShader: read(model, 'vert'), fragmentShader: read(model, 'frag') }]),
  );
}

async function recordVerdicts(page: Page) {
  await page.addInitScript(() => {
    const w = window as unknown as { verdicts: unknown[] };
    w.verdicts = [];
    document.addEventListener('verdict', (event) => w.verdicts.push((event as CustomEvent).detail));
  });
}

/** The last verdict event of each model on `scene`, once every model has one. */
async function lastVerdicts(page: Page, scene: string): Promise<Record<string, Verdict>> {
  let last: Record<string, Verdict> = {};
  await expect
    .poll(
      async () => {
        const events = await page.evaluate(() => (window as unknown as { verdicts: Verdict[] }).verdicts);
        last = Object.fromEntries(events.filter((e) => e.scene === scene).map((e) => [e.model, e]));
        return Object.keys(last).sort();
      },
      { timeout: 90_000 },
    )
    .toEqual([...MODELS]);
  return last;
}

const verdictOf = (page: Page, model: string) => page.locator(`[data-lab-model="${model}"] [data-lab-verdict]`);
const numbersOf = (page: Page, model: string) => page.locator(`[data-lab-model="${model}"] [data-lab-numbers]`);

for (const folder of ['own-es300', 'own-es300-flipped-specular'])
  test(`the torus at 300 × 300: flat is not judged here (too few pixels), Gouraud and Phong are judged (${folder})`, async ({
    page,
  }) => {
    test.setTimeout(120_000);
    const state: LabState = {
      ...structuredClone(DEFAULT_LAB_STATE),
      sources: sourcesOf(folder),
      bindings: COURSE.bindings,
      scene: { ...DEFAULT_LAB_STATE.scene, mesh: 'torus' },
    } as LabState;
    await recordVerdicts(page);
    await page.goto(`${EMBED_URL}/dist/lab.html#s=${await encodeLabState(state)}`);
    const verdicts = await lastVerdicts(page, 'lab scene');
    expect(verdicts.flat).toMatchObject({ judged: false, passed: true });
    expect(verdicts.flat!.compared).toBeLessThan(0.04 * 300 * 300);
    await expect(verdictOf(page, 'flat')).toHaveAttribute('data-lab-verdict', 'not-judged');
    await expect(verdictOf(page, 'flat')).toHaveText('not judged here');
    await expect(numbersOf(page, 'flat')).toContainText(
      `not judged here: only ${verdicts.flat!.compared} of the 90000 pixels could be compared with the reference (3600 are needed), because at 300 × 300 pixels this mesh's triangles are so small`,
    );
    await expect(numbersOf(page, 'flat')).not.toContainText('fail');
    await expect(page.locator('[data-lab-announce]')).toContainText(
      'Flat is not judged here (too few pixels to compare)',
    );
    for (const model of ['gouraud', 'phong']) {
      expect(verdicts[model]!.judged, model).toBe(true);
      await expect(verdictOf(page, model)).toHaveAttribute('data-lab-verdict', /^(pass|fail)$/);
    }
    if (folder === 'own-es300')
      for (const model of ['gouraud', 'phong']) await expect(verdictOf(page, model)).toHaveText('pass');
  });

test('a config scene drawn small on purpose is not judged here in every model, under its own name', async ({
  page,
}) => {
  test.setTimeout(180_000);
  const scene = { name: 'teapot drawn small, 200 x 200', mesh: 'teapot', width: 200, height: 200, zoom: 0.3 };
  await page.route('**/not-judged/config.json', (route) =>
    route.fulfill({ json: { models: COURSE.models, bindings: COURSE.bindings, scenes: [scene] } }),
  );
  const state = { ...structuredClone(DEFAULT_LAB_STATE), sources: sourcesOf('own-es300-flipped-specular') };
  await recordVerdicts(page);
  await page.goto(
    `${EMBED_URL}/dist/lab.html?config=${encodeURIComponent('/not-judged/config.json')}#s=${await encodeLabState(state as LabState)}`,
  );
  const verdicts = await lastVerdicts(page, scene.name);
  for (const model of MODELS) {
    expect(verdicts[model], model).toMatchObject({ judged: false, passed: true });
    await expect(verdictOf(page, model)).toHaveAttribute('data-lab-verdict', 'not-judged');
    await expect(numbersOf(page, model)).toContainText('not judged here: only');
    await expect(numbersOf(page, model)).toContainText('a larger picture of this scene would be judged');
  }
  await expect(numbersOf(page, 'phong')).toContainText('the mesh covers too little of the picture');
});
