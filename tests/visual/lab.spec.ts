// Proves the shader lab (dist/lab.html, <shading-lab>, the demo's lab page) does what a student needs of it: a wrong
// sign in the Phong fragment shader fails and the heat map is red where the highlight is, the fix passes; an error on
// line N is marked on line N with and without #version; a missing ';', a link error and a warning (alone, in a program
// that compiles, too) are marked where the student reads them; a source of no code is an error, not the built-in shaders; a share link restores the exact
// state; a downloaded hand-in,
// graded by the CLI, gives the lab's numbers to 3 decimals; lab.html in a sandboxed iframe on another origin posts ready
// and verdicts; the 390 px phone layout has the edited model's pictures just above the editor and no sideways scroll
// (the layout at 1280 px, the keyboard's inspector and the 320 px reflow are in labLayout.spec.ts). The inspector's
// values against an oracle are in labInspector.spec.ts.
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium, type Page } from '@playwright/test';
import { CHROMIUM_ARGS } from '../../playwright.config';
import { DEFAULT_LAB_STATE } from '../../packages/shading-viewports/src/lab/state/defaultLabState';
import type { LabState } from '../../packages/shading-viewports/src/lab/state/LabState';
import { encodeLabState } from '../../packages/shading-viewports/src/lab/handIn/share/labLink';
import { MATERIAL_PRESETS } from '../../packages/shading-viewports/src/core/materialPresets';
import { loadMesh } from '../../packages/shading-viewports/src/mesh/loadMesh';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import { DEMO_URL, EMBED_PARENT_URL, EMBED_URL, expect, shownPictures, test } from './support';

const MODELS = ['flat', 'gouraud', 'phong'] as const;
const SUBMISSIONS = 'tests/fixtures/submissions';

type Verdict = {
  model: string;
  scene: string;
  meanError: number;
  offFraction: number;
  worstError: number;
  passed: boolean;
};
type LabElement = HTMLElement & {
  getState(): LabState;
  verdicts(): Record<string, Verdict>;
  inspect(model: string, x: number, y: number): unknown;
};

/**
 * A lab state with six files of a folder: a fixture submission in the course's names (with the course config's
 * bindings), or the starters of three's names (shaders/starters/three, no bindings).
 */
function stateOf(folder: string): LabState {
  const three = folder === 'starters/three';
  const directory = three ? join('shaders', folder) : join(SUBMISSIONS, folder);
  const config = JSON.parse(readFileSync(join(SUBMISSIONS, 'grading.config.json'), 'utf8')) as {
    bindings: LabState['bindings'];
  };
  const state: LabState = structuredClone({
    ...DEFAULT_LAB_STATE,
    convention: three ? 'three' : 'course',
    bindings: three ? {} : config.bindings,
  }) as LabState;
  for (const model of MODELS) {
    const read = (stage: 'vert' | 'frag') => readFileSync(join(directory, `${model}.${stage}.glsl`), 'utf8');
    state.sources[model] = { vertexShader: read('vert'), fragmentShader: read('frag') };
  }
  return state;
}

/** Records the lab's bubbling events (compile, verdict) on window.labEvents from the first one on. */
async function recordEvents(page: Page) {
  await page.addInitScript(() => {
    const events: unknown[] = [];
    (window as unknown as { labEvents: unknown[] }).labEvents = events;
    for (const type of ['compile', 'verdict'])
      document.addEventListener(type, (event) => events.push({ type, ...(event as CustomEvent).detail }));
  });
}

const eventsOf = (page: Page) =>
  page.evaluate(() => (window as unknown as { labEvents: Array<Record<string, unknown>> }).labEvents);

/** Opens dist/lab.html with these URL parameters and this state (a share link), and waits for every model's first verdict or error. */
async function openLab(page: Page, state: LabState | null, query = '') {
  await recordEvents(page);
  const hash = state ? `#s=${await encodeLabState(state)}` : '';
  await page.goto(`${EMBED_URL}/dist/lab.html${query ? `?${query}` : ''}${hash}`);
  await waitSettled(page);
}

/** Every model shows a verdict or an error for its current text. */
async function waitSettled(page: Page) {
  await page.waitForFunction(
    () => {
      const statuses = [...document.querySelectorAll('[data-lab-status]')].map((e) =>
        e.getAttribute('data-lab-status'),
      );
      return statuses.length > 0 && statuses.every((s) => s === 'ok' || s === 'error' || s === 'unavailable');
    },
    null,
    { timeout: 60_000 },
  );
}

/** Types `text` over the whole of one tab's source, from the keyboard, as a student would. */
async function typeSource(page: Page, tab: string, text: string) {
  await page.locator(`[data-lab-tab="${tab}"]`).click();
  await page.locator('[data-lab-editor] .cm-content').click();
  await page.keyboard.press('ControlOrMeta+A');
  await page.keyboard.insertText(text);
}

/** Waits for a new verdict (or failed compile) of `model` after `count` events. */
async function nextResult(page: Page, model: string, count: number) {
  await page.waitForFunction(
    ({ model, count }) =>
      (window as unknown as { labEvents: Array<{ type: string; model: string; ok?: boolean }> }).labEvents
        .slice(count)
        .some((e) => e.model === model && (e.type === 'verdict' || e.ok === false)),
    { model, count },
    { timeout: 30_000 },
  );
  const events = await eventsOf(page);
  return events.slice(count).filter((e) => e.model === model);
}

/** A canvas's pixels, read in the page. */
async function canvasPixels(page: Page, selector: string) {
  const [picture] = await shownPictures(page.locator(selector));
  if (!picture) throw new Error(`no canvas ${selector}`);
  return picture;
}

test('V pointing towards the light in the Phong fragment shader fails and is named, the heat map is red where the highlight is, and fixing it passes', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const state = stateOf('own-es300');
  state.tab = 'phong.fragment';
  // A light on the upper left: a scene in which V = L draws a picture no other catalogued mistake draws.
  state.scene.light.position = [-3, 2, 4];
  await openLab(page, state);
  for (const model of MODELS)
    await expect(page.locator(`[data-lab-model="${model}"] [data-lab-verdict]`)).toHaveAttribute(
      'data-lab-verdict',
      'pass',
    );

  const correct = state.sources.phong!.fragmentShader;
  expect(correct).toContain('vec3 V = normalize(-vPosEye);');
  const before = (await eventsOf(page)).length;
  await typeSource(page, 'phong.fragment', correct.replace('vec3 V = normalize(-vPosEye);', 'vec3 V = L;'));
  const failed = await nextResult(page, 'phong', before);
  expect(failed.find((e) => e.type === 'verdict')).toMatchObject({ model: 'phong', passed: false });
  await expect(page.locator('[data-lab-model="phong"] [data-lab-verdict]')).toHaveAttribute('data-lab-verdict', 'fail');
  // The other models were not touched.
  for (const model of ['flat', 'gouraud'])
    await expect(page.locator(`[data-lab-model="${model}"] [data-lab-verdict]`)).toHaveAttribute(
      'data-lab-verdict',
      'pass',
    );
  // The mistake is named, as the grader's diagnosis names it, and said to a screen reader.
  await expect(page.locator('[data-lab-model="phong"] [data-lab-diagnosis]')).toHaveAttribute(
    'data-lab-diagnosis',
    'view-towards-light',
  );
  await expect(page.locator('[data-lab-announce]')).toContainText(
    'Phong fails: looks like V pointing towards the light',
  );

  // The highlight: where the specular term adds more than 24 levels to the reference (the reference drawn here with and
  // without the material's specular colour). Red there in the heat map.
  const difference = await canvasPixels(page, '[data-lab-model="phong"] [data-lab-picture="difference"] canvas');
  const teapot = await loadMesh(
    JSON.parse(readFileSync('packages/shading-viewports/src/mesh/primitives/teapot.json', 'utf8')),
  );
  const gold = MATERIAL_PRESETS.gold;
  const scene = {
    geometry: teapot,
    model: 'phong' as const,
    width: difference.width,
    height: difference.height,
    light: { position: state.scene.light.position },
  };
  const lit = renderReferenceFrame({ ...scene, material: gold });
  const unlit = renderReferenceFrame({ ...scene, material: { ...gold, specular: [0, 0, 0] } });
  let highlight = 0;
  let redThere = 0;
  let redElsewhere = 0;
  let elsewhere = 0;
  for (let p = 0; p < lit.width * lit.height; p++) {
    if (lit.triangle[p]! < 0) continue;
    const red = difference.data[4 * p] === 255 && difference.data[4 * p + 1] === 0 && difference.data[4 * p + 2] === 0;
    const specular = Math.max(...[0, 1, 2].map((c) => lit.pixels[4 * p + c]! - unlit.pixels[4 * p + c]!));
    if (specular > 24) {
      highlight++;
      if (red) redThere++;
    } else if (specular === 0) {
      elsewhere++;
      if (red) redElsewhere++;
    }
  }
  expect(highlight).toBeGreaterThan(100);
  expect(redThere / highlight, 'share of the highlight that is red').toBeGreaterThan(0.8);
  // Where the right picture has no highlight at all, V = L is red only where it draws its own wrong one.
  expect(redElsewhere / elsewhere, 'share of the unhighlighted mesh that is red').toBeLessThan(0.5);

  const count = (await eventsOf(page)).length;
  await typeSource(page, 'phong.fragment', correct);
  const fixed = await nextResult(page, 'phong', count);
  expect(fixed.find((e) => e.type === 'verdict')).toMatchObject({ model: 'phong', passed: true });
  await expect(page.locator('[data-lab-model="phong"] [data-lab-verdict]')).toHaveAttribute('data-lab-verdict', 'pass');
  await expect(page.locator('[data-lab-model="phong"] [data-lab-diagnosis]')).toHaveCount(0);
});

test('an error on line N is marked on line N, in a #version 300 es program and in a shader body of three’s names', async ({
  page,
}) => {
  test.setTimeout(120_000);
  // Course names, a complete program (three puts its own #version and defines in front of it).
  const course = stateOf('own-es300');
  await openLab(page, course);
  const lines = course.sources.phong!.fragmentShader.split('\n');
  const line = 19;
  lines.splice(line - 1, 0, '  vec3 oops = notDeclaredAnywhere;');
  let before = (await eventsOf(page)).length;
  await typeSource(page, 'phong.fragment', lines.join('\n'));
  const compile = (await nextResult(page, 'phong', before)).find((e) => e.type === 'compile') as {
    ok: boolean;
    errors: Array<{ stage: string; line: number; message: string }>;
  };
  expect(compile.ok).toBe(false);
  expect(compile.errors[0]).toMatchObject({ stage: 'fragment', line });
  expect(compile.errors[0]!.message).toContain('notDeclaredAnywhere');
  await expectMarkedLine(page, line, 'notDeclaredAnywhere');
  // The last good picture stays, marked out of date; the verdict says it does not compile, and the error is announced.
  await expect(page.locator('[data-lab-model="phong"] [data-lab-stale]')).toBeVisible();
  await expect(page.locator('[data-lab-model="phong"] .sv-lab-last-good')).toBeVisible();
  await expect(page.locator('[data-lab-model="phong"] [data-lab-verdict]')).toHaveAttribute('data-lab-status', 'error');
  await expect(page.locator('[data-lab-announce]')).toContainText('notDeclaredAnywhere');
  await expect(page.locator('[data-lab-tab="phong.fragment"]')).toHaveClass(/sv-lab-tab-failed/);

  // Three's names: the starter's shader body, which the package compiles with three's prefix and our includes.
  await page.goto('about:blank');
  const three = stateOf('starters/three');
  await openLab(page, three);
  const body = three.sources.gouraud!.vertexShader.split('\n');
  const bodyLine = 14;
  body.splice(bodyLine - 1, 0, '  float broken = 1.0 +;');
  before = (await eventsOf(page)).length;
  await typeSource(page, 'gouraud.vertex', body.join('\n'));
  const bodyCompile = (await nextResult(page, 'gouraud', before)).find((e) => e.type === 'compile') as {
    ok: boolean;
    errors: Array<{ stage: string; line: number }>;
  };
  expect(bodyCompile.ok).toBe(false);
  expect(bodyCompile.errors[0]).toMatchObject({ stage: 'vertex', line: bodyLine });
  await expectMarkedLine(page, bodyLine, '');
});

test('a source of no code (comments only, or emptied) is a compile error that says so, never the built-in shaders passing', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await openLab(page, stateOf('own-es300'));
  for (const [text, words] of [
    ['// TODO: the Phong model\n/* nothing yet */\n', 'holds only comments'],
    ['', 'is empty'],
  ] as const) {
    const before = (await eventsOf(page)).length;
    if (text) await typeSource(page, 'phong.fragment', text);
    else {
      await page.locator('[data-lab-editor] .cm-content').click();
      await page.keyboard.press('ControlOrMeta+A');
      await page.keyboard.press('Backspace');
    }
    const compile = (await nextResult(page, 'phong', before)).find((e) => e.type === 'compile') as {
      ok: boolean;
      errors: Array<{ stage: string; message: string }>;
    };
    expect(compile.ok, words).toBe(false);
    expect(compile.errors[0]!.message, words).toContain(`the fragment shader ${words}`);
    await expect(page.locator('[data-lab-model="phong"] [data-lab-verdict]')).toHaveAttribute(
      'data-lab-status',
      'error',
    );
    // No verdict of this text: the phong verdict, if any, is the last good program's, marked out of date.
    const events = (await eventsOf(page)).slice(before);
    expect(events.filter((e) => e.type === 'verdict' && e.model === 'phong')).toEqual([]);
  }
});

test('a missing semicolon, a link error and a warning are each marked where the student reads them', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const course = stateOf('own-es300');
  await openLab(page, course);
  const fragment = course.sources.phong!.fragmentShader;
  const lines = fragment.split('\n');
  const compileAfter = async (tab: string, text: string) => {
    const before = (await eventsOf(page)).length;
    await typeSource(page, tab, text);
    return (await nextResult(page, 'phong', before)).find((e) => e.type === 'compile') as {
      ok: boolean;
      errors: Array<{ stage: string; line: number | null; message: string; severity: string; reportedLine?: number }>;
    };
  };

  // Line 21 loses its ';': the driver reports line 22 ('vec3' : syntax error); the mark is on 21, the driver's line said.
  expect(lines[20]).toBe('  vec3 V = normalize(-vPosEye);');
  const noSemicolon = [...lines];
  noSemicolon[20] = '  vec3 V = normalize(-vPosEye)';
  const syntax = await compileAfter('phong.fragment', noSemicolon.join('\n'));
  expect(syntax.ok).toBe(false);
  expect(syntax.errors[0]).toMatchObject({ stage: 'fragment', line: 21, reportedLine: 22 });
  expect(syntax.errors[0]!.message).toContain("'vec3' : syntax error");
  expect(syntax.errors[0]!.message).toContain('line 22');
  await expectMarkedLine(page, 21, 'ERROR: 0:22');

  // The fragment's varying renamed (vNormalEye → vNormal): the link fails; its declarations are marked in both tabs.
  const renamed = fragment.replace(/\bvNormalEye\b/g, 'vNormal');
  const link = await compileAfter('phong.fragment', renamed);
  expect(link.ok).toBe(false);
  expect(link.errors.map((e) => [e.stage, e.line])).toEqual([
    ['fragment', 5],
    ['vertex', 12],
  ]);
  expect(link.errors[0]!.message).toContain('vNormal');
  await expectMarkedLine(page, 5, 'did not link');
  await page.locator('[data-lab-tab="phong.vertex"]').click();
  await expectMarkedLine(page, 12, 'did not link');
  await expect(page.locator('[data-lab-tab="phong.vertex"]')).toHaveClass(/sv-lab-tab-failed/);
  await expect(page.locator('[data-lab-tab="phong.fragment"]')).toHaveClass(/sv-lab-tab-failed/);

  // A warning alone compiles ("operation result is undefined"): no "does not compile", marked as a warning.
  const marked = (kind: string) =>
    page.evaluate((kind) => {
      const content = document.querySelector('[data-lab-editor] .cm-content') as HTMLElement;
      const rows = [...content.querySelectorAll(':scope > .cm-line')];
      const ranges = [...content.querySelectorAll(`.cm-lintRange-${kind}`)];
      return [...new Set(ranges.map((range) => rows.indexOf(range.closest('.cm-line') as Element) + 1))];
    }, kind);
  const warned = [...lines];
  warned.splice(18, 0, '  vec3 W = normalize(vec3(0.0));');
  warned[26] = '  fragColor = vec4(clamp(color + W, 0.0, 1.0), 1.0);';
  const before = (await eventsOf(page)).length;
  await typeSource(page, 'phong.fragment', warned.join('\n'));
  await nextResult(page, 'phong', before);
  await expect(page.locator('[data-lab-model="phong"] [data-lab-verdict]')).not.toHaveAttribute(
    'data-lab-status',
    'error',
  );
  await expect(page.locator('[data-lab-model="phong"] [data-lab-verdict]')).not.toContainText('does not compile');
  await expect.poll(() => marked('warning')).toEqual([19]);
  expect(await marked('error')).toEqual([]);
  // With an error beside it, the warning is marked as a warning (another colour) and the error as an error.
  warned.splice(19, 0, '  vec3 E = notDeclaredAnywhere;');
  const both = await compileAfter('phong.fragment', warned.join('\n'));
  expect([...new Set(both.errors.map((e) => `${e.line}: ${e.severity}`))]).toEqual(['19: warning', '20: error']);
  await expect.poll(() => marked('warning')).toEqual([19]);
  expect(await marked('error')).toEqual([20]);
  const colour = (kind: string) =>
    page.evaluate(
      (kind) =>
        getComputedStyle(document.querySelector(`[data-lab-editor] .cm-lintRange-${kind}`) as Element)
          .textDecorationColor,
      kind,
    );
  expect(await colour('warning')).not.toBe(await colour('error'));
});

/** The editor shows a lint mark on exactly line `line` (1-based) of the open tab, with a message holding `text`. */
async function expectMarkedLine(page: Page, line: number, text: string) {
  await expect(page.locator('[data-lab-editor] .cm-lintRange-error').first()).toBeVisible();
  const marked = await page.evaluate(() => {
    const content = document.querySelector('[data-lab-editor] .cm-content') as HTMLElement;
    const lines = [...content.querySelectorAll(':scope > .cm-line')];
    return [
      ...new Set(
        [...content.querySelectorAll('.cm-lintRange-error')].map(
          (range) => lines.indexOf(range.closest('.cm-line') as Element) + 1,
        ),
      ),
    ];
  });
  expect(marked).toEqual([line]);
  // The gutter marker sits on the same line number.
  const gutterLine = await page.evaluate(() => {
    const marker = document.querySelector('[data-lab-editor] .cm-lint-marker-error') as HTMLElement;
    const top = marker.getBoundingClientRect().top;
    const numbers = [
      ...document.querySelectorAll('[data-lab-editor] .cm-lineNumbers .cm-gutterElement'),
    ] as HTMLElement[];
    return numbers.find((n) => Math.abs(n.getBoundingClientRect().top - top) < 3)?.textContent;
  });
  expect(gutterLine).toBe(String(line));
  if (text) await expect(page.locator('[data-lab-errors]')).toContainText(text);
}

test('a share link restores the exact state: sources, bindings, scene, turn, tab', async ({ page, context }) => {
  test.setTimeout(120_000);
  await openLab(page, null, 'convention=course');
  await typeSource(
    page,
    'gouraud.fragment',
    '#version 300 es\nprecision highp float;\n// mine, with ünïcode\nin vec3 vColor;\nout vec4 fragColor;\nvoid main() { fragColor = vec4(vColor.bgr, 1.0); }\n',
  );
  await page.getByLabel('light x').fill('-2.5');
  await page.locator('[data-lab-control="material"]').selectOption('ruby');
  // A drag on a picture turns the mesh.
  const surface = page.locator('[data-lab-model="phong"] [data-lab-picture="reference"] .sv-lab-pointer');
  await surface.scrollIntoViewIfNeeded();
  const picture = (await surface.boundingBox())!;
  await page.mouse.move(picture.x + 100, picture.y + 150);
  await page.mouse.down();
  await page.mouse.move(picture.x + 160, picture.y + 120, { steps: 5 });
  await page.mouse.up();
  await waitSettled(page);
  // Shift and the arrow keys on a focused picture turn it too (the arrows alone move the inspector's cursor).
  const rotationNow = () =>
    page.evaluate(() => (document.querySelector('shading-lab') as LabElement).getState().scene.rotation);
  const dragged = await rotationNow();
  await page.locator('[data-lab-model="flat"] [data-lab-picture="difference"] .sv-lab-pointer').focus();
  await page.keyboard.press('Shift+ArrowRight');
  await expect.poll(rotationNow).not.toEqual(dragged);
  await waitSettled(page);
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await page.locator('[data-lab-action="share"]').click();
  await expect(page.locator('[data-lab-message]')).toContainText('Link copied');
  const link = page.url();
  expect(link).toMatch(/#s=1\./);
  const state = await page.evaluate(() => (document.querySelector('shading-lab') as LabElement).getState());
  expect(state.scene.light.position[0]).toBe(-2.5);
  expect(state.scene.material).toBe('ruby');
  expect(state.scene.rotation).not.toEqual([0, 0, 0, 1]);
  expect(state.tab).toBe('gouraud.fragment');

  const other = await context.newPage();
  await recordEvents(other);
  await other.goto(link);
  await waitSettled(other);
  const restored = await other.evaluate(() => (document.querySelector('shading-lab') as LabElement).getState());
  expect(restored).toEqual(state);
  await expect(other.locator('[data-lab-tab="gouraud.fragment"]')).toHaveAttribute('aria-selected', 'true');
  await expect(other.locator('[data-lab-editor] .cm-content')).toContainText('ünïcode');
});

test('a downloaded submission, graded by the CLI, gives the lab’s numbers to 3 decimals in every scene of the config', async ({
  page,
}) => {
  test.setTimeout(240_000);
  // A submission that fails (so the numbers are not all zero), graded in the lab with the course's config.
  const state = stateOf('own-es300-flipped-specular');
  await openLab(page, state, `config=${encodeURIComponent('../fixtures/submissions/grading.config.json')}`);
  await expect(page.locator('[data-lab-control="scene"]').locator('option')).toHaveCount(3);
  const scenes = await page.locator('[data-lab-control="scene"]').locator('option').allTextContents();
  const lab: Record<string, Verdict> = {};
  for (const [index, name] of scenes.entries()) {
    if (index > 0) await page.locator('[data-lab-control="scene"]').selectOption(String(index));
    for (const model of MODELS)
      await expect(page.locator(`[data-lab-model="${model}"] [data-lab-verdict]`)).toHaveAttribute(
        'data-lab-verdict-scene',
        name,
        { timeout: 60_000 },
      );
    await waitSettled(page);
    const verdicts = await page.evaluate(() => (document.querySelector('shading-lab') as LabElement).verdicts());
    for (const model of MODELS) {
      expect(verdicts[model]!.scene).toBe(name);
      lab[`${name}/${model}`] = verdicts[model]!;
    }
  }

  const download = page.waitForEvent('download');
  await page.locator('[data-lab-action="download"]').click();
  const zip = await download;
  expect(zip.suggestedFilename()).toBe('submission.zip');
  const folder = mkdtempSync(join(tmpdir(), 'lab-handin-'));
  const zipPath = join(folder, 'submission.zip');
  await zip.saveAs(zipPath);
  const student = join(folder, 'class', 'student');
  execFileSync('python3', [
    '-c',
    'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])',
    zipPath,
    student,
  ]);
  const out = join(folder, 'out');
  // Exit code 1: graded, and some submission failed (this one does); 2 would be a usage error.
  const graded = spawnSync(
    'node',
    [
      'packages/shading-viewports/dist/cli.js',
      'grade',
      join(folder, 'class'),
      '--config',
      join(SUBMISSIONS, 'grading.config.json'),
      '--out',
      out,
    ],
    { encoding: 'utf8' },
  );
  expect(graded.status, graded.stderr).toBe(1);
  const results = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8')) as {
    submissions: Array<{ models: Record<string, { scenes: Verdict[] & Array<{ name: string }> }> }>;
  };
  const submission = results.submissions[0]!;
  let compared = 0;
  for (const model of MODELS) {
    for (const scene of submission.models[model]!.scenes as unknown as Array<Verdict & { name: string }>) {
      const mine = lab[`${scene.name}/${model}`]!;
      expect(mine, `${scene.name}/${model}`).toBeDefined();
      expect(mine.meanError.toFixed(3), `${scene.name}/${model} mean`).toBe(scene.meanError.toFixed(3));
      expect(mine.offFraction.toFixed(3), `${scene.name}/${model} off`).toBe(scene.offFraction.toFixed(3));
      expect(mine.worstError, `${scene.name}/${model} worst`).toBe(scene.worstError);
      expect(mine.passed).toBe(scene.passed);
      compared++;
    }
  }
  expect(compared).toBe(9);
  // Not all equal to nothing: the flipped specular fails somewhere.
  expect(Object.values(lab).some((v) => !v.passed)).toBe(true);
  writeFileSync(join(folder, 'lab.json'), JSON.stringify(lab));
});

test('lab.html in a sandboxed iframe on another origin posts ready, compile and verdict messages', async ({ page }) => {
  test.setTimeout(120_000);
  const link = await encodeLabState(stateOf('own-es300'));
  const src = `${EMBED_URL}/dist/lab.html#s=${link}`;
  await page.goto(`${EMBED_PARENT_URL}/lms.html?src=${encodeURIComponent(src)}&width=1300&height=900`);
  expect(await page.locator('iframe').getAttribute('sandbox')).toBe('allow-scripts allow-same-origin');
  await page.waitForFunction(
    () =>
      (window as unknown as { messages: Array<{ data: { type?: string } }> }).messages.some(
        (m) => m.data.type === 'ready',
      ),
    null,
    { timeout: 90_000 },
  );
  const messages = await page.evaluate(
    () => (window as unknown as { messages: Array<{ origin: string; data: Record<string, unknown> }> }).messages,
  );
  const origin = new URL(EMBED_URL).origin;
  expect(messages.every((m) => m.origin === origin)).toBe(true);
  const verdicts = messages.filter((m) => m.data.type === 'verdict').map((m) => m.data);
  for (const model of MODELS)
    expect(verdicts.find((v) => v.model === model)).toMatchObject({
      source: 'shading-viewports',
      model,
      scene: 'lab scene',
      passed: true,
    });
  expect(messages.filter((m) => m.data.type === 'compile' && m.data.ok === true)).toHaveLength(3);
  expect(messages.filter((m) => m.data.type === 'error')).toEqual([]);
});

test('on a 390 px phone: the edited model’s pictures just above the editor, the others below it, no sideways scroll, a tap inspects a pixel', async ({
  browser,
}) => {
  test.setTimeout(120_000);
  const context = await browser.newContext({
    viewport: { width: 390, height: 844 },
    deviceScaleFactor: 2,
    isMobile: true,
    hasTouch: true,
  });
  const page = await context.newPage();
  await openLab(page, stateOf('own-es300'));
  const width = await page.evaluate(() => ({
    scroll: document.documentElement.scrollWidth,
    client: document.documentElement.clientWidth,
  }));
  expect(width.scroll, 'no sideways scroll').toBeLessThanOrEqual(width.client);
  // The lab opens on Flat's fragment shader: Flat's pictures come first, then the editor, then Gouraud and Phong.
  const edited = (await page.locator('[data-lab-model="flat"] [data-lab-picture="difference"]').boundingBox())!;
  const lastPicture = (await page.locator('[data-lab-model="phong"] [data-lab-picture="difference"]').boundingBox())!;
  const editor = (await page.locator('[data-lab-editor]').boundingBox())!;
  expect(editor.y, 'the editor is below the edited model’s pictures').toBeGreaterThan(edited.y + edited.height);
  expect(lastPicture.y, 'the other models are below the editor').toBeGreaterThan(editor.y + editor.height);
  // Each model's three pictures are a row that scrolls by itself, inside the page's width.
  for (const row of await page.locator('.sv-lab-pictures').all())
    expect((await row.boundingBox())!.x + (await row.boundingBox())!.width).toBeLessThanOrEqual(390);
  expect(editor.x + editor.width).toBeLessThanOrEqual(390);
  const picture = (await page.locator('[data-lab-model="phong"] [data-lab-picture="reference"]').boundingBox())!;
  await page
    .locator('[data-lab-model="phong"] [data-lab-picture="reference"] .sv-lab-pointer')
    .tap({ position: { x: picture.width / 2, y: picture.height / 2 } });
  // The pixel under the finger, give or take the rounding of a touch's coordinates.
  const [, px, py] =
    /Phong, pixel \((\d+), (\d+)\)/.exec((await page.locator('[data-lab-inspector]').textContent()) ?? '') ?? [];
  expect(Math.abs(Number(px) - 150)).toBeLessThanOrEqual(1);
  expect(Math.abs(Number(py) - 150)).toBeLessThanOrEqual(1);
  await expect(page.locator('[data-lab-inspector]')).toContainText('N·L');
  // The tap pins the pixel, and a marker shows it on each of Phong's pictures.
  await expect(page.locator('[data-lab-model="phong"] [data-lab-marker="pinned"]')).toHaveCount(3);
  await context.close();
});

test('the demo app’s lab page: the starters compile and fail the verdict until the lighting is written', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await page.goto(`${DEMO_URL}/lab.html`);
  await waitSettled(page);
  for (const model of MODELS) {
    await expect(page.locator(`[data-lab-model="${model}"] [data-lab-verdict]`)).toHaveAttribute(
      'data-lab-verdict',
      'fail',
    );
    await expect(page.locator(`[data-lab-model="${model}"] [data-lab-verdict]`)).toHaveAttribute(
      'data-lab-status',
      'ok',
    );
  }
  await expect(page.locator('[data-lab-tab]')).toHaveCount(6);
  await expect(page.locator('[data-lab-editor] .cm-content')).toContainText('#version 300 es');
  // Starting again in three's names: asked first, then every tab's text is the shader body of three's names.
  await page.locator('[data-lab-starters]').selectOption('three');
  await page.locator('[data-lab-action="starters"]').click();
  await expect(page.locator('[data-lab-editor] .cm-content')).not.toContainText('#version');
  await expect(page.locator('[data-lab-editor] .cm-content')).toContainText('uniform vec3 uLightPosition;');
  for (const model of MODELS)
    await expect(page.locator(`[data-lab-model="${model}"] [data-lab-verdict]`)).toHaveAttribute(
      'data-lab-status',
      'ok',
    );
});

test('vertex colours in the lab: the colour triangle blended as the slides do, the inspector’s weights and corners, no verdict', async ({
  page,
}) => {
  test.setTimeout(120_000);
  const state = stateOf('own-es300');
  state.scene = { ...state.scene, mesh: 'color-triangle', mode: 'colors', width: 301, height: 301 };
  await openLab(page, state);
  for (const model of MODELS)
    await expect(page.locator(`[data-lab-model="${model}"] .sv-lab-verdict`)).toContainText('no verdict');
  // The GPU's blend equals the reference's (the numbers line compares them), and no verdict is reported.
  await expect(page.locator('[data-lab-model="gouraud"] [data-lab-numbers]')).toContainText('mean error 0.0');
  expect((await eventsOf(page)).filter((e) => e.type === 'verdict')).toEqual([]);
  // The triangle's centroid (the built-in one is equilateral): weights a third each, the blend a third of red, green
  // and blue. Searched for by its weights, in the middle of the picture.
  const found = await page.evaluate(() => {
    const lab = document.querySelector('shading-lab') as LabElement;
    for (let y = 90; y < 230; y++)
      for (let x = 100; x < 200; x++) {
        const got = lab.inspect('gouraud', x, y) as {
          pixel: {
            weights: { areaRatios: number[]; perspective: number[] };
            vertices: Array<{ varyings: number[] }>;
            varyings: number[];
          } | null;
        } | null;
        const w = got?.pixel?.weights.areaRatios;
        if (w && w.every((v) => Math.abs(v - 1 / 3) < 0.01)) return got!.pixel;
      }
    return null;
  });
  expect(found, 'a pixel near the centroid').not.toBeNull();
  const corners = found!.vertices.map((v) => v.varyings.slice(0, 3).map((c) => Math.round(c * 255)));
  expect(corners.sort()).toEqual(
    [
      [0, 0, 255],
      [0, 255, 0],
      [255, 0, 0],
    ].sort(),
  );
  for (const c of found!.varyings.slice(0, 3)) expect(Math.abs(c - 1 / 3)).toBeLessThan(0.02);
  // The blend is the perspective weights on the corners' colours.
  const blend = [0, 1, 2].map((i) =>
    found!.vertices.reduce((sum, v, k) => sum + found!.weights.perspective[k]! * v.varyings[i]!, 0),
  );
  blend.forEach((c, i) => expect(Math.abs(c - found!.varyings[i]!)).toBeLessThan(1e-9));
  await page.locator('[data-lab-model="gouraud"] [data-lab-picture="reference"] .sv-lab-pointer').hover();
  await expect(page.locator('[data-lab-inspector]')).toContainText('α′ β′ γ′');
});

test('<shading-lab> on a plain page that loads only the figure bundle: the lab comes on first use, with the starters of its convention', async ({
  page,
}) => {
  test.setTimeout(120_000);
  await page.goto(`${EMBED_URL}/lab-element.html`);
  await page.waitForFunction(
    () => (window as unknown as { labEvents: Array<{ type: string }> }).labEvents.some((e) => e.type === 'ready'),
    null,
    { timeout: 90_000 },
  );
  // Three's names: the starter is a shader body (no #version), it compiles, and, lighting left to write, fails.
  const state = await page.evaluate(() => (document.querySelector('shading-lab') as LabElement).getState());
  expect(state.convention).toBe('three');
  expect(state.models).toEqual(['phong']);
  expect(state.sources.phong!.fragmentShader).not.toContain('#version');
  const events = await eventsOf(page);
  expect(events.find((e) => e.type === 'compile')).toMatchObject({ model: 'phong', ok: true });
  expect(events.find((e) => e.type === 'verdict')).toMatchObject({ model: 'phong', passed: false });
  // The figure beside it is untouched.
  await expect(page.locator('#figure [data-shading-viewports]')).toHaveAttribute('data-ready', 'true');
  // The lab was fetched as its own file, once.
  const files = await page.evaluate(() =>
    performance
      .getEntriesByType('resource')
      .map((e) => e.name.replace(/^.*\//, ''))
      .filter((n) => n.endsWith('.js')),
  );
  expect(files.filter((f) => f.startsWith('shading-lab.standalone'))).toHaveLength(1);
});

test('without WebGL the lab says so and gives no verdict (the CPU picture is the reference, not the student’s program)', async () => {
  test.setTimeout(120_000);
  // A Chromium with no WebGL at all, as on a school computer with the GPU blocked.
  const browser = await chromium.launch({
    executablePath: existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined,
    args: [...CHROMIUM_ARGS, '--disable-3d-apis'],
  });
  try {
    const page = await browser.newPage();
    const errors: string[] = [];
    page.on('pageerror', (error) => errors.push(error.message));
    await openLab(page, stateOf('own-es300'));
    for (const model of MODELS) {
      await expect(page.locator(`[data-lab-model="${model}"] [data-lab-verdict]`)).toHaveAttribute(
        'data-lab-status',
        'unavailable',
      );
      await expect(page.locator(`[data-lab-model="${model}"] [data-lab-verdict]`)).toHaveAttribute(
        'data-lab-verdict',
        'none',
      );
    }
    await expect(page.locator('[data-lab-no-webgl]')).toContainText('no WebGL 2');
    const events = await eventsOf(page);
    expect(events.filter((e) => e.type === 'verdict')).toEqual([]);
    expect(events.filter((e) => e.type === 'compile' && e.ok === false)).toHaveLength(3);
    expect(errors).toEqual([]);
  } finally {
    await browser.close();
  }
});
