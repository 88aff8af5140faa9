// The describe blocks of the cross-browser spec: whether a browser runs, its session, and the checks of a browser with WebGL.
import { afterAll, beforeAll, describe, expect, test } from 'vitest';
import {
  LLVMPIPE_SUBPIXEL_BITS,
  checkDragTurnsOneViewport,
  checkKeyboardJourney,
  checkMissingMesh,
  checkSandboxedIframe,
  checkTeapotPixels,
  describeComparisons,
  startEmbedServer,
  type EmbedServer,
} from './checks';
import { missing, type BrowserSession } from './sessions';

/** Whether a browser's block runs: skipped with a printed reason when it is missing, unless SV_REQUIRE_BROWSERS=1 (CI). */
export function availability(
  name: string,
  browser: Parameters<typeof missing>[0],
): { skip: boolean; why: string | null } {
  const why = missing(browser);
  const required = process.env.SV_REQUIRE_BROWSERS === '1';
  if (why && !required) console.log(`cross-browser spec: ${name} skipped: ${why}`);
  if (why && required) console.log(`cross-browser spec: ${name} is required here (SV_REQUIRE_BROWSERS=1) but ${why}`);
  return { skip: why !== null && !required, why };
}

/** The server and one browser session for a describe block, opened before its tests and closed after. */
export function useBrowser(
  browser: Parameters<typeof missing>[0],
  open: () => Promise<BrowserSession>,
): { session: () => BrowserSession; server: () => EmbedServer } {
  let session: BrowserSession | null = null;
  let server: EmbedServer | null = null;
  beforeAll(async () => {
    const why = missing(browser);
    if (why) throw new Error(why);
    server = await startEmbedServer();
    session = await open();
  }, 60_000);
  afterAll(async () => {
    await session?.close();
    server?.close();
  });
  return { session: () => session!, server: () => server! };
}

/** The five checks of a browser with WebGL (the teapot's pixels, a drag, the keyboard journey, a 404 mesh, the sandboxed iframe) in one describe block. */
export function describeBrowserWithWebGL(
  name: string,
  browser: 'firefox' | 'webkit',
  open: () => Promise<BrowserSession>,
): void {
  describe.skipIf(availability(name, browser).skip)(name, () => {
    const { session, server } = useBrowser(browser, open);

    test('the teapot is ready and each canvas is the reference renderer’s picture (antialias off)', async () => {
      const results = await checkTeapotPixels(session(), server(), LLVMPIPE_SUBPIXEL_BITS);
      console.log(describeComparisons(name, results));
    });

    test('a drag over one canvas turns that viewport only', async () => {
      const changed = await checkDragTurnsOneViewport(session());
      console.log(`${name}: the drag changed ${changed} pixels of the Gouraud canvas and none of the others`);
      expect(changed).toBeGreaterThan(1000);
    });

    test('keyboard only: Tab to a viewport, turn it, reset it, fold and open the panel, type a light', async () => {
      const { turned, lit } = await checkKeyboardJourney(session(), server());
      console.log(`${name}: the arrow keys changed ${turned} pixels of the Phong canvas, the typed light ${lit}`);
    });

    test('a mesh URL that answers 404 shows its message inside the instance', async () => {
      console.log(`${name}: the alert says "${await checkMissingMesh(session(), server())}"`);
    });

    test('embed.html in a sandboxed iframe on another origin posts ready', async () => {
      await checkSandboxedIframe(session(), server());
    });
  });
}
