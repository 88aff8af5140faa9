import type { ShadingModel } from '../models/shadingModels';
import type { StudentProgram } from '../programs/studentShaders';
import { readViewportPixels } from '../testing/readViewportPixels';
import type { GradingScene } from '../grading/configFields';
import { SCENE_PROP_NAMES } from '../props/sceneProps';
import type { RgbaImage } from '../grading/RgbaImage';
import type { PageOfCli } from './launchChromium';
import type { ModelError } from './submissions';
import type { PageModel } from './courseModels';

const SELECTOR = '#graded';

/** What one scene gave for each model: the viewport's pixels, or the error it shows instead. */
export type SceneCapture = Partial<Record<ShadingModel, { pixels: RgbaImage } | { error: ModelError }>>;

/**
 * Waits for the element to be defined on the grading page (the standalone bundle loaded), then defines and registers
 * the config's own models there (their GLSL and uniforms; their references run in Node).
 */
export async function openGradingPage(page: PageOfCli, url: string, models: readonly PageModel[] = []): Promise<void> {
  await page.goto(url);
  await page.waitForFunction(() => customElements.get('shading-viewports') !== undefined, '');
  if (models.length === 0) return;
  await page.evaluate(async (definitions) => {
    // The very module the page's script tag loaded (one URL, one instance): its registry is the element's.
    const bundle = (await import(
      /* @vite-ignore */ new URL('/shading-viewports.standalone.js', location.href).href
    )) as {
      defineShadingModel(definition: unknown): unknown;
      registerShadingModel(model: unknown): void;
    };
    for (const definition of definitions) bundle.registerShadingModel(bundle.defineShadingModel(definition));
  }, models);
}

/**
 * Puts one submission on the page: a `<shading-viewports>` element with its programs as the `shaders` property and
 * one viewport per graded model, antialiasing and the panel off. Its programs are compiled once and drawn for every
 * scene; the element's `error` events are kept for reading.
 */
export async function mountSubmission(
  page: PageOfCli,
  models: readonly ShadingModel[],
  programs: Partial<Record<ShadingModel, StudentProgram>>,
  firstMesh: string,
): Promise<void> {
  await page.evaluate(
    ({ models, programs, firstMesh }) => {
      document.body.replaceChildren();
      const element = document.createElement('shading-viewports') as HTMLElement & Record<string, unknown>;
      element.id = 'graded';
      const errors: unknown[] = [];
      (window as unknown as { gradingErrors: unknown[] }).gradingErrors = errors;
      element.addEventListener('error', (event) => {
        const error = (
          event as unknown as CustomEvent<{
            code?: string;
            model?: string;
            stage?: string;
            message: string;
            log?: string;
          }>
        ).detail;
        errors.push({
          code: error.code ?? 'ERROR',
          model: error.model ?? null,
          message: error.message,
          log: error.log ?? '',
        });
      });
      element.controls = false;
      element.antialias = false;
      element.models = models;
      element.shaders = programs;
      element.mesh = firstMesh;
      document.body.append(element);
    },
    { models, programs, firstMesh },
  );
}

/**
 * Shows `scene` with the mounted submission and reads each model's viewport: sets the element's size (each viewport
 * `scene.width` × `scene.height` CSS pixels, 2 px apart), its mesh and the scene's props, waits until every canvas has
 * the size of its box and shows the current props, then reads the canvases' own pixels (or the error a viewport shows).
 */
export async function captureScene(
  page: PageOfCli,
  models: readonly ShadingModel[],
  scene: GradingScene,
  meshUrl: string,
): Promise<SceneCapture> {
  // Every prop that changes the picture is set, the scene's or undefined: one it leaves out goes back to its default.
  const props: Record<string, unknown> = {};
  for (const key of SCENE_PROP_NAMES) props[key] = scene[key];
  // Errors of the whole instance (a mesh that does not load, a bad prop) count from here on; a model's own failure
  // (compile, link, bindings) is reported once, whenever it came.
  const since = await page.evaluate(
    ({ width, height, count, mesh, props }) => {
      const element = document.getElementById('graded') as HTMLElement & Record<string, unknown>;
      element.style.width = `${count * width + (count - 1) * 2}px`;
      element.style.height = `${height}px`;
      element.mesh = mesh;
      for (const [key, value] of Object.entries(props)) element[key] = value;
      return (window as unknown as { gradingErrors: unknown[] }).gradingErrors.length;
    },
    { width: scene.width, height: scene.height, count: models.length, mesh: meshUrl, props },
  );
  // Ready, and no canvas waiting for a resize: each one as large as its box times the pixel ratio (as three sizes it).
  await page.waitForFunction(
    (selector) => {
      const root = document.querySelector(`${selector} [data-shading-viewports]`);
      if (!root || root.getAttribute('data-ready') !== 'true') return false;
      return Array.from(root.querySelectorAll('[data-shading] canvas')).every((node) => {
        const canvas = node as HTMLCanvasElement;
        const box = (canvas.parentElement as HTMLElement).getBoundingClientRect();
        return (
          canvas.width === Math.floor(box.width * devicePixelRatio) &&
          canvas.height === Math.floor(box.height * devicePixelRatio)
        );
      });
    },
    SELECTOR,
    { timeout: 120_000 },
  );
  const shown = await page.evaluate(
    ({ selector, models }) =>
      Object.fromEntries(
        models.map((model) => {
          const box = document.querySelector(`${selector} [data-shading="${model}"] [data-shading-error]`);
          return [
            model,
            box ? { stage: box.getAttribute('data-shading-error'), message: box.textContent ?? '' } : null,
          ];
        }),
      ),
    { selector: SELECTOR, models },
  );
  const reported = await page.evaluate(
    () =>
      (window as unknown as { gradingErrors: { code: string; model: string | null; message: string; log: string }[] })
        .gradingErrors,
    null,
  );
  const capture: SceneCapture = {};
  for (const model of models) {
    const failure = shown[model];
    if (failure) {
      const event = reported.find((e) => e.model === model);
      capture[model] = {
        error: {
          code: event?.code ?? (failure.stage === 'binding' ? 'SHADER_BINDING' : 'SHADER_COMPILE'),
          message: event?.message ?? failure.message,
          log: event?.log ?? '',
        },
      };
      continue;
    }
    const invalid = reported.slice(since).find((e) => e.model === null);
    if (invalid) {
      capture[model] = { error: { code: invalid.code, message: invalid.message, log: invalid.log } };
      continue;
    }
    capture[model] = { pixels: await readViewportPixels(page, model, SELECTOR) };
  }
  return capture;
}
