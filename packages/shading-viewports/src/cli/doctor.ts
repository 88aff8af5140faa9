import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { loadMesh } from '../mesh/loadMesh';
import type { ShadingModel } from '../models/shadingModels';
import { sceneVerdict } from '../grading/sceneVerdict';
import { createReferenceCache } from './createReferenceCache';
import { GraderFault } from './GraderFault';
import { checkGradingConfig } from './gradingConfig';
import { captureScene, mountSubmission, openGradingPage } from './gradingPage';
import { startGradingServer } from './gradingServer';
import { importPlaywright, launchChromium } from './launchChromium';

const MODELS: readonly ShadingModel[] = ['flat', 'gouraud', 'phong'];

/** One line of the doctor's report. */
interface Check {
  ok: boolean;
  what: string;
  fix?: string;
}

/** The first Node the package runs on, and the first the recipes install (Node 20 is out of support since April 2026). */
const NODE_FLOOR = [20, 19] as const;
const NODE_ADVISED = 22;

function nodeCheck(): Check {
  const [major = 0, minor = 0] = process.versions.node.split('.').map(Number);
  const ok = major > NODE_FLOOR[0] || (major === NODE_FLOOR[0] && minor >= NODE_FLOOR[1]);
  if (!ok)
    return {
      ok,
      what: `Node ${process.versions.node} is older than ${NODE_FLOOR.join('.')}`,
      fix: `install Node ${NODE_ADVISED} LTS or newer`,
    };
  return {
    ok,
    what: `Node ${process.versions.node}${major < NODE_ADVISED ? ` (out of support: Node ${NODE_ADVISED} LTS or newer is advised)` : ''}`,
  };
}

/** The version in the package.json above a resolved module file. */
function versionNear(file: string): string {
  for (let dir = dirname(file); dir !== dirname(dir); dir = dirname(dir)) {
    try {
      const found = JSON.parse(readFileSync(join(dir, 'package.json'), 'utf8')) as { name?: string; version?: string };
      if (found.name?.startsWith('playwright')) return found.version ?? '?';
    } catch {
      // no package.json here
    }
  }
  return '?';
}

/** A fault as a failed line. */
const failed = (error: unknown): Check =>
  error instanceof GraderFault
    ? { ok: false, what: `${error.code}: ${error.message}`, fix: error.fix }
    : { ok: false, what: (error as Error).message.split('\n')[0] ?? String(error), fix: 'see the message' };

/**
 * `shading-viewports doctor`: checks what grading needs on this machine (Node's version, Playwright, a Chromium that
 * starts with WebGL 2 and what renders it, a one-scene grade of the component's own programs against the reference),
 * prints each line ok or failed with its fix, and resolves to whether all passed. Everything it starts is closed.
 */
export async function doctor(log: (line: string) => void = console.log): Promise<boolean> {
  const checks: Check[] = [];
  const report = (check: Check) => {
    checks.push(check);
    log(`${check.ok ? 'ok    ' : 'FAILED'} ${check.what}${check.fix ? `\n       fix: ${check.fix}` : ''}`);
  };
  report(nodeCheck());
  try {
    const { name, path } = await importPlaywright();
    report({ ok: true, what: `${name} ${versionNear(path)} (${dirname(path)})` });
  } catch (error) {
    report(failed(error));
    return false;
  }
  const closers: (() => Promise<unknown>)[] = [];
  const out = mkdtempSync(join(tmpdir(), 'shading-viewports-doctor-'));
  try {
    const chromium = await launchChromium().catch((error: unknown) => {
      report(failed(error));
      return null;
    });
    if (!chromium) return false;
    closers.push(() => chromium.kill());
    const standalone = fileURLToPath(new URL('./shading-viewports.standalone.js', import.meta.url));
    const server = await startGradingServer(standalone, []);
    closers.push(() => server.close());
    const context = await chromium.browser.newContext({ viewport: { width: 800, height: 600 }, deviceScaleFactor: 1 });
    const page = await context.newPage();
    await openGradingPage(page, server.url);
    const gl = await page.evaluate(() => {
      const context = document.createElement('canvas').getContext('webgl2');
      if (!context) return null;
      const info = context.getExtension('WEBGL_debug_renderer_info');
      return {
        renderer: String(context.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : context.RENDERER)),
        agent: navigator.userAgent,
      };
    }, null);
    if (!gl) {
      report({
        ok: false,
        what: `Chromium (${chromium.executable}) starts but has no WebGL 2`,
        fix: 'give Chromium --use-angle=swiftshader --enable-unsafe-swiftshader (the CLI does), or a Chromium built with SwiftShader',
      });
      return false;
    }
    const version = /(?:Headless)?Chrome\/([\d.]+)/.exec(gl.agent)?.[1] ?? '?';
    const by = /swiftshader/i.test(gl.renderer) ? 'SwiftShader, on the CPU' : 'a GPU';
    report({ ok: true, what: `Chromium ${version} (${chromium.executable}) with WebGL 2 on ${by}: ${gl.renderer}` });
    const config = checkGradingConfig(
      {
        models: Object.fromEntries(MODELS.map((m) => [m, { vertex: `${m}.vert`, fragment: `${m}.frag` }])),
        scenes: [{ name: 'doctor', mesh: 'teapot', width: 256, height: 256 }],
      },
      out,
      (f) => f,
    );
    const scene = config.scenes[0]!;
    const references = createReferenceCache(config, [await loadMesh('teapot')], out);
    const started = performance.now();
    // No programs handed in: each viewport draws the component's own, the control that must match the reference.
    await mountSubmission(page, MODELS, {}, 'teapot');
    const capture = await captureScene(page, MODELS, scene, 'teapot');
    const lines = MODELS.map((model) => {
      const shot = capture[model];
      if (!shot || 'error' in shot) return { model, passed: false, text: shot?.error.message ?? 'nothing drawn' };
      const { frame } = references.correct(0, model, shot.pixels.width, shot.pixels.height);
      const comparison = sceneVerdict(model, scene.name, shot.pixels, frame, config.tolerances);
      return {
        model,
        passed: comparison.passed,
        text: `mean error ${comparison.meanError.toFixed(3)}${comparison.passed ? '' : `: ${comparison.failures.join('; ')}`}`,
      };
    });
    const seconds = (performance.now() - started) / 1000;
    const allPassed = lines.every((l) => l.passed);
    report({
      ok: allPassed,
      what: `a one-scene grade of the built-in programs against the reference (teapot, 256 × 256, ${seconds.toFixed(1)} s): ${lines.map((l) => `${l.model} ${l.passed ? 'pass' : 'FAIL'} (${l.text})`).join(', ')}`,
      ...(allPassed
        ? {}
        : {
            fix: 'this Chromium draws differently from the reference: use the flags of the CLI (CHROMIUM_PATH unset, or a Chromium with SwiftShader)',
          }),
    });
  } catch (error) {
    report(failed(error));
  } finally {
    for (const close of closers.reverse()) await close().catch(() => undefined);
    rmSync(out, { recursive: true, force: true });
  }
  return checks.every((c) => c.ok);
}
