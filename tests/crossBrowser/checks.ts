// The checks of the cross-browser spec, each written once against a BrowserSession and run in every browser: the
// static embed server, the page scripts (strings, run in the page) and the comparisons with the reference renderer.
import { spawn, type ChildProcess } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import type { BufferGeometry } from 'three';
import { expect } from 'vitest';
import { parseCourseMesh } from '../../packages/shading-viewports/src/mesh/formats/courseJson/parseCourseMesh';
import { renderReferenceFrame } from '../../packages/shading-viewports/src/reference';
import type { ReferenceFrame } from '../../packages/shading-viewports/src/reference';
import { compareWithReference, type ReferenceComparison } from '../../packages/shading-viewports/src/testing';
import { freePort, waitForUrl } from './freePort';
import type { BrowserSession } from './sessions';

const MODELS = ['flat', 'gouraud', 'phong'] as const;
type Model = (typeof MODELS)[number];

/** The figure of the pixel checks, on both sides: the page's attributes and the reference's options. */
const SCENE = { light: [3, 4, 5] as [number, number, number], material: 'bronze' } as const;
export const TEAPOT_QUERY = `mesh=teapot&light=${SCENE.light.join(',')}&material=${SCENE.material}&antialias=false&controls=false`;

/**
 * Window positions of Mesa's llvmpipe (the WebGL of Firefox and WebKitGTK here) are fixed point with 8 bits below the
 * pixel, SwiftShader's (Chromium's) with 4: the reference rounds as the rasteriser it is compared with does (measured on
 * the teapot in Firefox: mean 0.002 / 0.003 / 0.004 levels for flat / Gouraud / Phong with 8 bits, 0.003 / 0.048 / 0.053
 * with 4).
 */
export const LLVMPIPE_SUBPIXEL_BITS = 8;

const DIST_BUNDLE = 'packages/shading-viewports/dist/shading-viewports.standalone.js';

/** The embed pages' static server (tests/embed/server.mjs) on two free ports: the pages' origin and a parent's. */
export interface EmbedServer {
  url: string;
  parentUrl: string;
  close(): void;
}

/** Starts tests/embed/server.mjs on two free ports and resolves once it serves the pages (needs the built dist). */
export async function startEmbedServer(): Promise<EmbedServer> {
  if (!existsSync(DIST_BUNDLE)) throw new Error(`${DIST_BUNDLE} is missing: run npm run build first`);
  const [port, parentPort] = [await freePort(), await freePort()];
  const child: ChildProcess = spawn(
    process.execPath,
    ['tests/embed/server.mjs', '--port', String(port), '--parent-port', String(parentPort)],
    { stdio: 'ignore' },
  );
  const url = `http://127.0.0.1:${port}`;
  try {
    await waitForUrl(`${url}/browsers.html`, 10_000, (response) => response.ok);
  } catch (error) {
    child.kill();
    throw error;
  }
  return { url, parentUrl: `http://127.0.0.1:${parentPort}`, close: () => child.kill() };
}

/** Polls a page script until `accept` takes its result; fails after `timeout` ms with the last result. */
async function waitFor<T>(
  session: BrowserSession,
  what: string,
  source: string,
  accept: (value: T) => boolean,
  timeout = 60_000,
): Promise<T> {
  const end = Date.now() + timeout;
  for (;;) {
    const value = await session.run<T>(source);
    if (accept(value)) return value;
    if (Date.now() > end)
      throw new Error(`${what}: not within ${timeout / 1000} s; last seen ${JSON.stringify(value)}`);
    await new Promise((resolve) => setTimeout(resolve, 200));
  }
}

interface FigureState {
  ready: string | null;
  renderer: string | null;
  alert: string | null;
  notices: string[];
  events: Array<{ type: string; code?: string; message?: string }>;
  problems: string[];
}

/** The figure of browsers.html as the page sees it. */
const FIGURE_STATE = `() => {
  const root = document.querySelector('#figure [data-shading-viewports]');
  return {
    ready: root ? root.getAttribute('data-ready') : null,
    renderer: root ? root.getAttribute('data-renderer') : null,
    alert: root && root.querySelector('[role="alert"]') ? root.querySelector('[role="alert"]').textContent : null,
    notices: [...document.querySelectorAll('#figure [data-shading] [data-shading-notice="webgl-unavailable"]')].map((n) => n.textContent),
    events: window.figureEvents,
    problems: window.pageProblems,
  };
}`;

interface CanvasPicture {
  model: string;
  width: number;
  height: number;
  /** The canvas's box on the page, CSS pixels. */
  box: { x: number; y: number; width: number; height: number };
  data: Uint8Array;
}

/**
 * Every viewport's canvas as base64: drawn into a 2D canvas of its own and read with getImageData (the viewport's
 * canvas shows bitmaps transferred from the shared renderer, or is a 2D canvas it copies into).
 */
const READ_CANVASES = `() => [...document.querySelectorAll('#figure [data-shading]')].map((cell) => {
  const model = cell.getAttribute('data-shading');
  const canvas = cell.querySelector('canvas');
  if (!canvas) return { model, error: 'no canvas' };
  const copy = document.createElement('canvas');
  copy.width = canvas.width;
  copy.height = canvas.height;
  const context = copy.getContext('2d');
  if (!context) return { model, error: 'no 2D context to read the canvas with' };
  context.drawImage(canvas, 0, 0);
  const data = context.getImageData(0, 0, canvas.width, canvas.height).data;
  let binary = '';
  for (let i = 0; i < data.length; i += 0x8000) binary += String.fromCharCode(...data.subarray(i, i + 0x8000));
  const box = canvas.getBoundingClientRect();
  // The canvas has drawn, so this creates no context: its own 2D one (frames copied), or null (frames transferred).
  const context2d = canvas.getContext('2d') ? '2d' : 'bitmaprenderer';
  return { model, width: canvas.width, height: canvas.height, box: { x: box.x, y: box.y, width: box.width, height: box.height }, base64: btoa(binary), context: context2d };
})`;

/** The browser's user agent and its WebGL 2 renderer, for the log. */
const BROWSER_NAME = `() => {
  const gl = document.createElement('canvas').getContext('webgl2');
  const renderer = gl ? gl.getParameter(gl.RENDERER) : 'no WebGL 2';
  if (gl) gl.getExtension('WEBGL_lose_context')?.loseContext();
  return navigator.userAgent + '; WebGL 2: ' + renderer;
}`;

type Transferred = Omit<CanvasPicture, 'data'> & { base64?: string; error?: string; context?: string };

/** The context each viewport canvas showed its frames with, at the last read (for the log). */
let lastContexts: string[] = [];

async function readCanvases(session: BrowserSession): Promise<Map<string, CanvasPicture>> {
  const pictures = new Map<string, CanvasPicture>();
  const read = await session.run<Transferred[]>(READ_CANVASES);
  lastContexts = read.map((each) => each.context ?? '?');
  for (const each of read) {
    if (each.error || each.base64 === undefined)
      throw new Error(`the ${each.model} viewport: ${each.error ?? 'no pixels'}`);
    const { base64, context: _context, ...rest } = each;
    pictures.set(each.model, { ...rest, data: new Uint8Array(Buffer.from(base64, 'base64')) });
  }
  return pictures;
}

let teapot: BufferGeometry | null = null;
const references = new Map<string, ReferenceFrame>();
/** The reference frame of the scene for one model at one canvas size, made once. */
function referenceOf(model: Model, width: number, height: number, subpixelBits: number): ReferenceFrame {
  const key = `${model} ${width}x${height} ${subpixelBits}`;
  if (!references.has(key)) {
    teapot ??= parseCourseMesh(
      JSON.parse(readFileSync('packages/shading-viewports/src/mesh/primitives/teapot.json', 'utf8')),
    );
    references.set(
      key,
      renderReferenceFrame({
        geometry: teapot,
        model,
        width,
        height,
        light: { position: SCENE.light },
        material: SCENE.material,
        subpixelBits,
      }),
    );
  }
  return references.get(key)!;
}

/** How many pixels differ by more than `tolerance` levels in some channel (pictures of one size). */
function countDifferent(a: CanvasPicture, b: CanvasPicture, tolerance = 2): number {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  let count = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    if ([0, 1, 2].some((c) => Math.abs(a.data[i + c]! - b.data[i + c]!) > tolerance)) count++;
  }
  return count;
}

export type Comparisons = Record<Model, ReferenceComparison>;

/**
 * Opens the teapot (antialias off), waits for `data-ready`, and compares each viewport's canvas with the reference
 * renderer's frame of the same props at the canvas's own pixel size. Returns the comparisons (for the log).
 */
export async function checkTeapotPixels(
  session: BrowserSession,
  server: EmbedServer,
  subpixelBits: number,
): Promise<Comparisons> {
  await session.goto(`${server.url}/browsers.html?${TEAPOT_QUERY}`);
  const state = await waitFor<FigureState>(
    session,
    'the teapot is ready',
    FIGURE_STATE,
    (s) => s.ready === 'true' || s.alert !== null,
  );
  expect(state.alert, 'an error shown in the figure').toBeNull();
  const pictures = await readCanvases(session);
  expect([...pictures.keys()]).toEqual([...MODELS]);
  console.log(
    `${await session.run<string>(BROWSER_NAME)}; canvases ${MODELS.map((m) => `${pictures.get(m)!.width} x ${pictures.get(m)!.height}`).join(', ')}; canvases' contexts ${lastContexts.join(', ')}`,
  );
  const results = {} as Comparisons;
  for (const model of MODELS) {
    const picture = pictures.get(model)!;
    const reference = referenceOf(model, picture.width, picture.height, subpixelBits);
    const result = compareWithReference(picture, reference, { sameTriangle: model === 'flat' });
    results[model] = result;
    expect
      .soft(result.passed, `${model} (${picture.width} x ${picture.height}): ${result.failures.join('; ')}`)
      .toBe(true);
  }
  // The comparison can fail: the Phong canvas is not the Gouraud model's reference (its highlight is another).
  const phong = pictures.get('phong')!;
  const wrong = compareWithReference(phong, referenceOf('gouraud', phong.width, phong.height, subpixelBits));
  expect(wrong.passed, `the Phong canvas against the Gouraud reference: mean ${wrong.meanError.toFixed(3)}`).toBe(
    false,
  );
  console.log(
    `the Phong canvas against the Gouraud model's reference (must fail): mean ${wrong.meanError.toFixed(3)} levels, ${(100 * wrong.offFraction).toFixed(2)} % > 2 levels`,
  );
  const after = await session.run<FigureState>(FIGURE_STATE);
  expect(
    after.events.filter((e) => e.type === 'error'),
    'error events',
  ).toEqual([]);
  expect(after.events.filter((e) => e.type === 'ready').length, 'ready events').toBeGreaterThanOrEqual(1);
  expect(after.problems, 'errors in the page').toEqual([]);
  return results;
}

/**
 * On the teapot page already open and ready: drags across the Gouraud viewport and checks that its canvas turns
 * while the Flat and Phong canvases keep every pixel. Returns how many pixels of the dragged canvas changed.
 */
export async function checkDragTurnsOneViewport(session: BrowserSession): Promise<number> {
  const before = await readCanvases(session);
  const target = before.get('gouraud')!;
  const { x, y, width, height } = target.box;
  await session.drag(x + width / 2, y + height / 2, width / 4, height / 8);
  // The dragged canvas redraws at a later frame: wait until it has changed, then one more frame for the others.
  const end = Date.now() + 20_000;
  let changed = 0;
  let after = before;
  while (changed < 1000) {
    if (Date.now() > end) throw new Error(`the dragged Gouraud canvas changed in only ${changed} pixels`);
    await new Promise((resolve) => setTimeout(resolve, 200));
    after = await readCanvases(session);
    changed = countDifferent(target, after.get('gouraud')!);
  }
  await session.run<null>(
    '() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve(null))))',
  );
  after = await readCanvases(session);
  for (const model of ['flat', 'phong'])
    expect(
      countDifferent(before.get(model)!, after.get(model)!, 0),
      `${model}: pixels changed by a drag over Gouraud`,
    ).toBe(0);
  expect((await session.run<FigureState>(FIGURE_STATE)).problems, 'errors in the page').toEqual([]);
  return changed;
}

/** A mesh URL that answers 404: the figure shows the message in its own alert and fires `error` with MESH_FETCH. */
export async function checkMissingMesh(session: BrowserSession, server: EmbedServer): Promise<string> {
  await session.goto(`${server.url}/browsers.html?mesh=/no/such/mesh.json&controls=false`);
  const state = await waitFor<FigureState>(session, 'the 404 mesh message', FIGURE_STATE, (s) => s.alert !== null);
  expect(state.alert).toContain('/no/such/mesh.json');
  const errors = (
    await waitFor<FigureState>(session, 'the error event', FIGURE_STATE, (s) =>
      s.events.some((e) => e.type === 'error'),
    )
  ).events.filter((e) => e.type === 'error');
  expect(errors.map((e) => e.code)).toEqual(['MESH_FETCH']);
  // A console line about the failed fetch is fair; an uncaught error is not.
  expect(state.problems.filter((p) => !p.startsWith('console.error'))).toEqual([]);
  return state.alert!;
}

interface ParentState {
  origin: string;
  sandbox: string | null;
  messages: Array<{ origin: string; data: { source?: string; type?: string; code?: string } }>;
}

/** dist/embed.html in a sandboxed iframe of a page on the server's second port (another origin) posts `ready`. */
export async function checkSandboxedIframe(
  session: BrowserSession,
  server: EmbedServer,
): Promise<ParentState['messages']> {
  const src = `${server.url}/dist/embed.html?${TEAPOT_QUERY}`;
  await session.goto(`${server.parentUrl}/lms.html?src=${encodeURIComponent(src)}`);
  const state = await waitFor<ParentState>(
    session,
    'the ready message from the frame',
    `() => ({ origin: location.origin, sandbox: document.querySelector('iframe').getAttribute('sandbox'), messages: window.messages })`,
    (s) => s.messages.some((m) => m.data.type === 'ready' || m.data.type === 'error'),
  );
  expect(state.origin).not.toBe(server.url);
  expect(state.sandbox).toBe('allow-scripts allow-same-origin');
  expect(state.messages).toEqual([{ origin: server.url, data: { source: 'shading-viewports', type: 'ready' } }]);
  return state.messages;
}

/**
 * A browser without WebGL (headless Firefox here), against the no-WebGL fallback's contract: the root gets
 * `data-renderer="cpu"` and `data-ready="true"`, each canvas shows the reference picture drawn on the CPU, each
 * viewport a `[data-shading-notice="webgl-unavailable"]` notice with a sentence, and the element fires `error` with
 * code WEBGL_UNAVAILABLE.
 */
export async function checkCpuFallback(session: BrowserSession, server: EmbedServer): Promise<Comparisons> {
  await session.goto(`${server.url}/browsers.html?${TEAPOT_QUERY}`);
  const noWebGL = await session.run<boolean>(
    `() => !document.createElement('canvas').getContext('webgl2') && !document.createElement('canvas').getContext('webgl')`,
  );
  expect(noWebGL, 'this browser should have no WebGL, or the check proves nothing').toBe(true);
  const state = await waitFor<FigureState>(
    session,
    'the CPU picture is ready',
    FIGURE_STATE,
    (s) => s.renderer === 'cpu' && s.ready === 'true',
    30_000,
  );
  expect(state.notices).toHaveLength(3);
  for (const notice of state.notices) expect(notice, 'a notice that is a sentence').toMatch(/^\s*\S.{15,}[.!]\s*$/s);
  const events = (
    await waitFor<FigureState>(session, 'the error event', FIGURE_STATE, (s) =>
      s.events.some((e) => e.type === 'error'),
    )
  ).events;
  expect(events.filter((e) => e.type === 'error').map((e) => e.code)).toEqual(['WEBGL_UNAVAILABLE']);
  const pictures = await readCanvases(session);
  const results = {} as Comparisons;
  for (const model of MODELS) {
    const picture = pictures.get(model);
    expect(picture, `the ${model} canvas`).toBeDefined();
    const result = compareWithReference(picture!, referenceOf(model, picture!.width, picture!.height, 4), {
      sameTriangle: model === 'flat',
    });
    results[model] = result;
    expect.soft(result.passed, `${model} CPU picture: ${result.failures.join('; ')}`).toBe(true);
  }
  return results;
}

/** One line per model for the log: mean error, share of pixels more than 2 levels off, pixels compared. */
export function describeComparisons(browser: string, results: Comparisons): string {
  return MODELS.map(
    (m) =>
      `${browser} ${m}: mean ${results[m].meanError.toFixed(3)} levels, ${(100 * results[m].offFraction).toFixed(2)} % > 2 levels, worst ${results[m].worstError}, ${results[m].compared} px compared`,
  ).join('\n');
}

/** What has the keyboard focus: its tag, its viewport's model, its aria-expanded, its id. */
const FOCUSED = `() => {
  const element = document.activeElement;
  if (!element) return null;
  const cell = element.closest('[data-shading]');
  return {
    tag: element.localName,
    model: cell ? cell.getAttribute('data-shading') : null,
    expanded: element.getAttribute('aria-expanded'),
    title: element.getAttribute('data-shading-disclosure'),
    id: element.id,
    value: 'value' in element ? element.value : null,
  };
}`;
interface Focused {
  tag: string;
  model: string | null;
  expanded: string | null;
  title: string | null;
  id: string;
  value: string | null;
}

/** Presses Tab until `accept` takes what has the focus, at most 60 times. */
async function tabUntil(session: BrowserSession, what: string, accept: (f: Focused) => boolean): Promise<Focused> {
  const seen: string[] = [];
  for (let i = 0; i < 60; i++) {
    await session.press('Tab');
    const focused = await session.run<Focused | null>(FOCUSED);
    if (focused && accept(focused)) return focused;
    seen.push(focused ? `${focused.tag}${focused.id ? `#${focused.id}` : ''}` : 'nothing');
  }
  throw new Error(`Tab did not reach ${what}; the focus went to ${seen.join(', ')}`);
}

/** Reads the canvases until the Phong one differs from `before` in a way `accept` takes (within 20 s). */
async function phongUntil(
  session: BrowserSession,
  before: CanvasPicture,
  what: string,
  accept: (changed: number) => boolean,
): Promise<number> {
  const end = Date.now() + 20_000;
  for (;;) {
    const changed = countDifferent(before, (await readCanvases(session)).get('phong')!);
    if (accept(changed)) return changed;
    if (Date.now() > end) throw new Error(`${what}: ${changed} pixels of the Phong canvas differ`);
    await new Promise((resolve) => setTimeout(resolve, 200));
  }
}

/**
 * The keyboard journey of tests/visual/a11yKeyboard.spec.ts in this browser, on the figure with its panel (open beside
 * the pictures at 964 px): Tab to the Phong viewport, the arrow keys turn it, Home puts it back pixel for pixel, the
 * panel's title bar folds and opens from the keyboard, and a light x typed in the panel changes the picture. Returns
 * the pixels the turn and the light changed.
 */
export async function checkKeyboardJourney(
  session: BrowserSession,
  server: EmbedServer,
): Promise<{ turned: number; lit: number }> {
  await session.goto(`${server.url}/browsers.html?mesh=teapot&light=3,4,5&material=bronze&antialias=false`);
  await waitFor<FigureState>(session, 'the teapot is ready', FIGURE_STATE, (s) => s.ready === 'true');
  const before = (await readCanvases(session)).get('phong')!;
  await tabUntil(session, 'the Phong viewport', (f) => f.tag === 'canvas' && f.model === 'phong');
  for (let i = 0; i < 4; i++) await session.press('ArrowRight');
  const turned = await phongUntil(session, before, 'the arrow keys turned it', (n) => n > 1000);
  await session.press('Home');
  await phongUntil(session, before, 'Home put it back', (n) => n === 0);
  await tabUntil(session, "the panel's title bar", (f) => f.title === 'title');
  await session.press('Enter');
  expect((await session.run<Focused>(FOCUSED)).expanded, 'Enter folds the panel').toBe('false');
  await session.press('Enter');
  expect((await session.run<Focused>(FOCUSED)).expanded, 'Enter opens it again').toBe('true');
  await tabUntil(session, 'the light x input', (f) => f.id.startsWith('lightX'));
  await session.press('End');
  for (let i = 0; i < 6; i++) await session.press('Backspace');
  await session.type('-4');
  await session.press('Enter');
  const lit = await phongUntil(session, before, 'the light moved', (n) => n > 1000);
  expect((await session.run<Focused>(FOCUSED)).value).toBe('-4.0');
  expect((await session.run<FigureState>(FIGURE_STATE)).problems, 'errors in the page').toEqual([]);
  return { turned, lit };
}
