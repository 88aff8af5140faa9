// Proves that hand-ins open in plain lab.html, with no ?config=: the lab's own downloaded submission.zip, a folder of
// the course's .vert.glsl/.frag.glsl files (own-es300), .vert/.frag files, and a real student's folder (cs360-m0nil,
// whose bindings.json names only its own uniforms) each open, draw and pass; the bindings taken are the hand-in's
// (without a config, with the course's names it uses), never the starters' uKa and uNormalMatrix, so a downloaded
// bindings.json holds only names the hand-in uses; with a config it is the hand-in's own (and the lab's guesses of
// names it uses). A pick of files
// that holds no shader says which files it saw and which names it looked for. Zip and folder reading in Node:
// tests/unit/lab/submissionFiles.test.ts.
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import type { Page } from '@playwright/test';
import { readZip } from '../../packages/shading-viewports/src/lab/handIn/submission/zip';
import { EMBED_URL, expect, test } from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;
const SUBMISSIONS = resolve('tests/fixtures/submissions');
const COURSE = JSON.parse(readFileSync(join(SUBMISSIONS, 'grading.config.json'), 'utf8')) as object;
const read = (folder: string, name: string) => readFileSync(join(SUBMISSIONS, folder, name), 'utf8');
const work = mkdtempSync(join(tmpdir(), 'lab-open-'));

/** Every model shows a verdict or an error for its current text. */
async function settled(page: Page) {
  await page.waitForFunction(
    () => {
      const statuses = [...document.querySelectorAll('[data-lab-status]')].map((e) =>
        e.getAttribute('data-lab-status'),
      );
      return statuses.length === 3 && statuses.every((s) => s === 'ok' || s === 'error');
    },
    null,
    { timeout: 60_000 },
  );
}

type LabElement = HTMLElement & {
  getState(): { sources: Record<string, { vertexShader: string; fragmentShader: string }>; bindings: object };
};
const stateOf = (page: Page) => page.evaluate(() => (document.querySelector('shading-lab') as LabElement).getState());

/** Every model is drawn and judged (passes, with `pass`), and its sources are `folder`'s. */
async function opensAndPasses(page: Page, folder: string, pass = true) {
  await expect(page.locator('[data-lab-message]')).toContainText('Opened flat, gouraud, phong');
  await expect
    .poll(async () => (await stateOf(page)).sources.phong?.fragmentShader)
    .toBe(read(folder, 'phong.frag.glsl'));
  await settled(page);
  for (const model of MODELS) {
    const verdict = page.locator(`[data-lab-model="${model}"] [data-lab-verdict]`);
    await expect(verdict, model).toHaveAttribute('data-lab-status', 'ok', { timeout: 60_000 });
    if (pass) await expect(verdict, model).toHaveAttribute('data-lab-verdict', 'pass', { timeout: 60_000 });
  }
}

/** Every name `bindings` binds is a whole word of one of `folder`'s six sources. */
function expectUsed(bindings: { attributes?: object; uniforms?: object }, folder: string) {
  const text = MODELS.flatMap((m) => [read(folder, `${m}.vert.glsl`), read(folder, `${m}.frag.glsl`)]).join('\n');
  for (const name of [...Object.keys(bindings.attributes ?? {}), ...Object.keys(bindings.uniforms ?? {})])
    expect(text, name).toMatch(new RegExp(`\\b${name}\\b`));
}

/** Downloads the hand-in and returns its bindings.json. */
async function downloadedBindings(page: Page): Promise<{ uniforms?: Record<string, unknown> }> {
  const download = page.waitForEvent('download');
  await page.locator('[data-lab-action="download"]').click();
  const file = join(work, `download-${Date.now()}.zip`);
  await (await download).saveAs(file);
  const entries = await readZip(new Uint8Array(readFileSync(file)));
  const bindings = entries.find((e) => e.name === 'bindings.json')!;
  return JSON.parse(new TextDecoder().decode(bindings.bytes));
}

test('plain lab.html opens a folder of .vert.glsl/.frag.glsl files, then its own downloaded zip', async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto(`${EMBED_URL}/dist/lab.html`);
  await settled(page);
  await page.locator('[data-lab-input="folder"]').setInputFiles(join(SUBMISSIONS, 'own-es300'));
  await opensAndPasses(page, 'own-es300');
  const bindings = await downloadedBindings(page);
  expectUsed(bindings, 'own-es300');
  // The lab's own zip, in a fresh lab.
  const zip = join(work, 'submission.zip');
  const download = page.waitForEvent('download');
  await page.locator('[data-lab-action="download"]').click();
  await (await download).saveAs(zip);
  await page.goto(`${EMBED_URL}/dist/lab.html?fresh`);
  await settled(page);
  await page.locator('[data-lab-input="files"]').setInputFiles(zip);
  await opensAndPasses(page, 'own-es300');
  expect((await stateOf(page)).bindings).toEqual(bindings);
});

test('plain lab.html opens .vert/.frag files and a real student’s folder, and never keeps the starters’ bindings', async ({
  page,
}) => {
  test.setTimeout(180_000);
  const plain = join(work, 'plain');
  mkdirSync(plain, { recursive: true });
  for (const model of MODELS)
    for (const stage of ['vert', 'frag'])
      writeFileSync(join(plain, `${model}.${stage}`), read('own-es300', `${model}.${stage}.glsl`));
  await page.goto(`${EMBED_URL}/dist/lab.html`);
  await settled(page);
  await page
    .locator('[data-lab-input="files"]')
    .setInputFiles(MODELS.flatMap((m) => [join(plain, `${m}.vert`), join(plain, `${m}.frag`)]));
  await opensAndPasses(page, 'own-es300');

  await page.goto(`${EMBED_URL}/dist/lab.html?student`);
  await settled(page);
  await page.locator('[data-lab-input="folder"]').setInputFiles(join(SUBMISSIONS, 'cs360-m0nil'));
  await opensAndPasses(page, 'cs360-m0nil', false);
  const own = JSON.parse(read('cs360-m0nil', 'bindings.json')) as { uniforms: Record<string, string> };
  const bindings = await downloadedBindings(page);
  // Its own bindings, and the course's names it uses (no config gives them), nothing it does not use.
  expect(bindings.uniforms).toMatchObject(own.uniforms);
  expectUsed(bindings, 'cs360-m0nil');
  expect(Object.keys(bindings.uniforms ?? {})).not.toContain('uKa');
  expect(Object.keys(bindings.uniforms ?? {})).not.toContain('uNormalMatrix');
});

test('with a config, an opened hand-in’s bindings are its own bindings.json, none of the starters’', async ({
  page,
}) => {
  test.setTimeout(180_000);
  await page.route('**/open/config.json', (route) => route.fulfill({ json: COURSE }));
  await page.goto(`${EMBED_URL}/dist/lab.html?config=${encodeURIComponent('/open/config.json')}`);
  await settled(page);
  await page.locator('[data-lab-input="folder"]').setInputFiles(join(SUBMISSIONS, 'cs360-m0nil'));
  await opensAndPasses(page, 'cs360-m0nil', false);
  // Its own bindings.json, with at most the lab's guesses of the names it uses (uMMatrix…): none of the starters'.
  const bindings = await downloadedBindings(page);
  expect(bindings).toMatchObject(JSON.parse(read('cs360-m0nil', 'bindings.json')));
  expectUsed(bindings, 'cs360-m0nil');
});

test('a pick with no shader file says which files it saw and which names it looked for', async ({ page }) => {
  test.setTimeout(120_000);
  const notes = join(work, 'notes.txt');
  writeFileSync(notes, 'my notes');
  await page.goto(`${EMBED_URL}/dist/lab.html`);
  await settled(page);
  await page.locator('[data-lab-input="files"]').setInputFiles(notes);
  const message = page.locator('[data-lab-message]');
  await expect(message).toContainText(
    'Nothing was opened. No shader files were found among the 1 file picked (notes.txt)',
  );
  await expect(message).toContainText(
    'the lab looks for flat.vert.glsl and flat.frag.glsl (or flat.vert and flat.frag, or flat.vs.glsl and flat.fs.glsl, or flat.vs and flat.fs); gouraud.vert.glsl and gouraud.frag.glsl',
  );
  // One file of a pair: what the folder held and what is missing.
  const half = join(work, 'half');
  mkdirSync(half, { recursive: true });
  writeFileSync(join(half, 'phong.vert'), read('own-es300', 'phong.vert.glsl'));
  writeFileSync(join(half, 'README.md'), 'hi');
  await page.locator('[data-lab-input="folder"]').setInputFiles(half);
  await expect(message).toContainText('Nothing was opened from half/: among the 2 files picked (');
  await expect(message).toContainText('half/phong.frag is missing, so the phong model has no program');
});
