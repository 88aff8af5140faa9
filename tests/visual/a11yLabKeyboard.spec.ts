// Proves a keyboard-only journey in the lab: a shader edited from the keyboard changes the verdict read on screen, the
// arrow keys on a focused picture move the inspector's cursor and Enter pins it. It does not check the inspector's
// values (labInspector.spec.ts).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { DEFAULT_LAB_STATE } from '../../packages/shading-viewports/src/lab/state/defaultLabState';
import type { LabState } from '../../packages/shading-viewports/src/lab/state/LabState';
import { encodeLabState } from '../../packages/shading-viewports/src/lab/handIn/share/labLink';
import { tabTo } from './a11yAudit';
import { EMBED_URL, expect, test } from './support';

const SUBMISSIONS = 'tests/fixtures/submissions';

/** The lab's state with a correct submission's six files and the course's bindings, open on the flat fragment shader. */
function correctSubmission(): LabState {
  const config = JSON.parse(readFileSync(join(SUBMISSIONS, 'grading.config.json'), 'utf8')) as {
    bindings: LabState['bindings'];
  };
  const state = structuredClone({ ...DEFAULT_LAB_STATE, bindings: config.bindings }) as LabState;
  for (const model of ['flat', 'gouraud', 'phong'] as const) {
    const read = (stage: string) => readFileSync(join(SUBMISSIONS, 'own-es300', `${model}.${stage}.glsl`), 'utf8');
    state.sources[model] = { vertexShader: read('vert'), fragmentShader: read('frag') };
  }
  return { ...state, tab: 'flat.fragment' };
}

test('keyboard only in the lab: edit a shader, move the inspector with the arrow keys, pin it with Enter, read the verdict', async ({
  page,
}) => {
  test.setTimeout(150_000);
  const state = correctSubmission();
  await page.goto(`${EMBED_URL}/dist/lab.html#s=${await encodeLabState(state)}`);
  const flat = page.locator('[data-lab-model="flat"]');
  const verdict = flat.locator('[data-lab-verdict]');
  await expect(verdict).toHaveAttribute('data-lab-verdict', 'pass', { timeout: 60_000 });

  // Before the last '}' of the flat fragment shader (the end of main): half the brightness.
  const source = state.sources.flat!.fragmentShader;
  await tabTo(page, '[data-lab-editor] .cm-content');
  await page.keyboard.press('ControlOrMeta+End');
  for (let i = source.lastIndexOf('}'); i < source.length; i++) await page.keyboard.press('ArrowLeft');
  await page.keyboard.type(' fragColor.rgb *= 0.5;');
  await expect(verdict).toHaveAttribute('data-lab-verdict', 'fail', { timeout: 60_000 });
  await expect(verdict).toHaveText('fail');
  await expect(flat.locator('[data-lab-numbers]')).toContainText('mean error');

  const picture = '[data-lab-model="flat"] [data-lab-picture="student"]';
  await tabTo(page, `${picture}, ${picture} *`);
  const inspector = page.locator('[data-lab-inspector]');
  await page.keyboard.press('ArrowRight');
  await expect(inspector).not.toBeEmpty();
  const first = await inspector.innerText();
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowDown');
  await expect.poll(() => inspector.innerText(), { message: 'the arrow keys moved the cursor' }).not.toBe(first);
  await page.keyboard.press('Enter');
  await expect(inspector).toContainText('(pinned)');
  const pinned = await inspector.innerText();
  // Pinned: the focus leaves the picture and the inspector keeps that pixel.
  await page.keyboard.press('Tab');
  await expect.poll(() => inspector.innerText()).toBe(pinned);
});
