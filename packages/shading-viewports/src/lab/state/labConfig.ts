import { checkGradingConfig, type GradingConfig } from '../../grading/checkGradingConfig';
import { loadConfigModels } from '../../grading/configModels';
import type { ShadingModel } from '../../models/shadingModels';
import type { LabSources } from './LabState';
import { foreignConfigSentence, labModuleLoader } from './modelOrigins';

/**
 * A grading config as the lab uses it: the CLI's own reading of the file, mesh paths as URLs next to it, and the
 * starting programs its own models name (`starters`), read.
 */
export type LabConfig = Omit<GradingConfig, 'directory' | 'mistakes'> & {
  url: string;
  /** The own models' starters (`starters` of their entries), by model; default: none. */
  starters?: Partial<Record<ShadingModel, LabSources>>;
};

/** The text at `url`, or an Error that says which file of the config could not be read. */
async function fetchText(url: string, what: string): Promise<string> {
  const response = await fetch(url).catch((error: Error) => {
    throw new Error(`The ${what} ${url} could not be fetched (${error.message}).`);
  });
  if (!response.ok) throw new Error(`The ${what} ${url} answered ${response.status} ${response.statusText}.`);
  return response.text();
}

/**
 * Fetches and checks the grading config at `url` with the CLI's own checks (the same scenes, tolerances, bindings and
 * file names as `npx shading-viewports grade --config`); a relative mesh is a URL next to the config. Rejects with the
 * CLI's sentence for a config it would refuse, or with what went wrong fetching it. The models it names by a module
 * are imported and registered first, each only from the page's origin or one of `allowModelOrigins` (modelOrigins.ts).
 */
export async function loadLabConfig(
  url: string,
  base: string = typeof location === 'undefined' ? 'http://localhost/' : location.href,
  allowModelOrigins: readonly string[] = [],
): Promise<LabConfig> {
  const absolute = new URL(url, base).href;
  let response: Response;
  try {
    response = await fetch(absolute);
  } catch (error) {
    throw new Error(
      `The grading config ${absolute} could not be fetched (${(error as Error).message}); check the address, and that its server allows this page to read it (CORS).`,
    );
  }
  if (!response.ok)
    throw new Error(
      `The grading config ${absolute} answered ${response.status} ${response.statusText}; check the address.`,
    );
  let json: unknown;
  try {
    json = JSON.parse(await response.text());
  } catch (error) {
    throw new Error(`The grading config ${absolute} is not JSON: ${(error as Error).message}.`);
  }
  const foreign = foreignConfigSentence(json, absolute, base, allowModelOrigins);
  if (foreign) throw new Error(foreign);
  const loaded = await loadConfigModels(json, labModuleLoader(absolute, base, allowModelOrigins));
  if (loaded.problems.length > 0) throw new Error(loaded.problems.map((p) => p.message).join('\n'));
  const { config, problems } = checkGradingConfig(json, absolute, (file) => new URL(file, absolute).href);
  if (!config) throw new Error(problems.map((p) => p.message).join('\n'));
  const { directory: _directory, mistakes: _mistakes, ...rest } = config;
  const starters: Partial<Record<ShadingModel, LabSources>> = {};
  for (const [model, files] of Object.entries(config.models)) {
    if (!files?.starters) continue;
    const [vertexShader, fragmentShader] = await Promise.all([
      fetchText(files.starters.vertex, `starter of ${model}`),
      fetchText(files.starters.fragment, `starter of ${model}`),
    ]);
    starters[model] = { vertexShader, fragmentShader };
  }
  return { ...rest, url: absolute, starters };
}
