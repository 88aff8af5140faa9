// Proves the lab's share links, zip and hand-in modules run in Chromium, Firefox ESR and WebKitGTK as they do in Node:
// each browser's link and zip are read by Node (the zip by Python's zipfile too) and Node's by the browser, a cut link
// is refused with the same sentence. The modules are bundled for the browser by rolldown, as a lab page's build
// would. It does not test the lab's page, nor Safari on macOS.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { chromium } from 'playwright';
import { rolldown } from 'rolldown';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { DEFAULT_LAB_STATE } from '../../packages/shading-viewports/src/lab/state/defaultLabState';
import type { LabState } from '../../packages/shading-viewports/src/lab/state/LabState';
import { decodeLabState, encodeLabState } from '../../packages/shading-viewports/src/lab/handIn/share/labLink';
import { readSubmissionFiles } from '../../packages/shading-viewports/src/lab/handIn/submission/readSubmissionFiles';
import { submissionZip } from '../../packages/shading-viewports/src/lab/handIn/submission/submissionFiles';
import { readZip } from '../../packages/shading-viewports/src/lab/handIn/submission/zip';
import { availability } from './browserSuite';
import { openFirefox, openWebKit, type BrowserSession, type Json } from './sessions';

const LAB = resolve(import.meta.dirname, '../../packages/shading-viewports/src/lab');
const DIR = mkdtempSync(join(tmpdir(), 'lab-browsers-'));
afterAll(() => rmSync(DIR, { recursive: true, force: true }));

const STATE: LabState = {
  ...structuredClone(DEFAULT_LAB_STATE),
  sources: {
    flat: {
      vertexShader: '#version 300 es\r\n// Schattierung — 陰影 🎨\r\nin vec3 aPosition;\r\nvoid main() {}\r\n',
      fragmentShader: '',
    },
    phong: {
      vertexShader: 'void main() {}\n'.repeat(40),
      fragmentShader: 'out vec4 fragColor;\nvoid main() { fragColor = vec4(1.0); }\n',
    },
  },
  bindings: { attributes: { aPosition: 'position' }, uniforms: { uMMatrix: 'modelMatrix', uWeight: 0.5 } },
  tab: 'phong.fragment',
};

/** The page's side: loads the bundle, then encodes, decodes and zips as the lab would, and reports in JSON. */
const PAGE = `async (code, state, nodeLink, nodeZip) => {
  (0, eval)(code);
  const toB64 = (bytes) => btoa(Array.from(bytes, (b) => String.fromCharCode(b)).join(''));
  const fromB64 = (text) => Uint8Array.from(atob(text), (c) => c.charCodeAt(0));
  const link = await lab.encodeLabState(state);
  const refusal = await lab.decodeLabState(link.slice(0, -6)).then(() => null, (e) => e.name + ': ' + e.message);
  const zipRefusal = await lab.readZip(new TextEncoder().encode('not a zip')).then(() => null, (e) => e.name + ': ' + e.message);
  return {
    link,
    back: await lab.decodeLabState(link),
    fromNode: await lab.decodeLabState(nodeLink),
    refusal,
    zip: toB64(await lab.submissionZip(state, {}, new Date(2026, 0, 1))),
    fromNodeZip: lab.readSubmissionFiles(await lab.readZip(fromB64(nodeZip))),
    zipRefusal,
  };
}`;

interface PageResult {
  link: string;
  back: LabState;
  fromNode: LabState;
  refusal: string | null;
  zip: string;
  fromNodeZip: ReturnType<typeof readSubmissionFiles>;
  zipRefusal: string | null;
}

let bundle = '';
beforeAll(async () => {
  const entry = join(DIR, 'entry.ts');
  writeFileSync(
    entry,
    [
      'handIn/share/labLink',
      'handIn/submission/zip',
      'handIn/submission/submissionFiles',
      'handIn/submission/readSubmissionFiles',
    ]
      .map((m) => `export * from ${JSON.stringify(join(LAB, m))};`)
      .join('\n'),
  );
  const build = await rolldown({ input: entry, platform: 'browser', logLevel: 'warn' });
  bundle = (await build.generate({ format: 'iife', name: 'lab' })).output[0].code;
});

const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

async function openChromium(): Promise<BrowserSession> {
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-first-run', '--disable-background-networking'],
  });
  const page = await browser.newPage();
  return {
    goto: async (url) => void (await page.goto(url)),
    run: async <T>(source: string, ...args: Json[]) =>
      (await page.evaluate(`(${source})(...${JSON.stringify(args)})`)) as T,
    drag: async () => undefined,
    press: async (key) => page.keyboard.press(key),
    type: async (text) => page.keyboard.type(text),
    close: () => browser.close(),
  };
}

const BROWSERS: [string, Parameters<typeof availability>[1] | null, () => Promise<BrowserSession>][] = [
  ['Chromium', null, openChromium],
  ['headless Firefox ESR', 'firefox-headless', () => openFirefox('headless-without-webgl')],
  ['WebKitGTK MiniBrowser', 'webkit', openWebKit],
];

for (const [name, kind, open] of BROWSERS) {
  const skip =
    kind === null ? !existsSync(CHROMIUM) && process.env.SV_REQUIRE_BROWSERS !== '1' : availability(name, kind).skip;
  if (kind === null && skip) console.log(`cross-browser spec: ${name} skipped: ${CHROMIUM} not installed`);
  describe.skipIf(skip)(name, () => {
    it('makes and reads links and zips that Node reads and makes', async () => {
      const session = await open();
      try {
        await session.goto('about:blank');
        const nodeLink = await encodeLabState(STATE);
        const nodeZip = Buffer.from(await submissionZip(STATE)).toString('base64');
        const result = await session.run<PageResult>(PAGE, bundle, STATE as unknown as Json, nodeLink, nodeZip);
        console.log(
          `${name}: link of ${result.link.length} characters (Node's: ${nodeLink.length}); zip of ${Buffer.from(result.zip, 'base64').length} bytes`,
        );
        expect(result.back).toStrictEqual(STATE);
        expect(result.fromNode).toStrictEqual(STATE);
        expect(await decodeLabState(result.link)).toStrictEqual(STATE);
        expect(result.refusal).toBe(
          'LabLinkError: This share link is broken or cut short; copy the whole link again, up to its last character.',
        );
        expect(result.fromNodeZip).toStrictEqual({
          sources: STATE.sources,
          bindings: STATE.bindings,
          folder: '',
          problems: [],
        });
        expect(result.zipRefusal).toBe(
          'ZipError: this file is not a zip; hand in a .zip file, or pick the folder itself',
        );
        const zip = Buffer.from(result.zip, 'base64');
        expect(readSubmissionFiles(await readZip(new Uint8Array(zip)))).toStrictEqual({
          sources: STATE.sources,
          bindings: STATE.bindings,
          folder: '',
          problems: [],
        });
        writeFileSync(join(DIR, 'browser.zip'), zip);
        expect(
          execFileSync(
            'python3',
            ['-c', 'import sys, zipfile; print(zipfile.ZipFile(sys.argv[1]).testzip())', join(DIR, 'browser.zip')],
            { encoding: 'utf8' },
          ).trim(),
        ).toBe('None');
      } finally {
        await session.close();
      }
    });
  });
}
