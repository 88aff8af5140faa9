import { checkGradingConfig, type GradingConfig } from '../../grading/checkGradingConfig';

/** A grading config as the lab uses it: the CLI's own reading of the file, mesh paths as URLs next to it. */
export type LabConfig = Omit<GradingConfig, 'directory' | 'mistakes'> & { url: string };

/**
 * Fetches and checks the grading config at `url` with the CLI's own checks (the same scenes, tolerances, bindings and
 * file names as `npx shading-viewports grade --config`); a relative mesh is a URL next to the config. Rejects with the
 * CLI's sentence for a config it would refuse, or with what went wrong fetching it.
 */
export async function loadLabConfig(
  url: string,
  base: string = typeof location === 'undefined' ? 'http://localhost/' : location.href,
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
  const { config, problems } = checkGradingConfig(json, absolute, (file) => new URL(file, absolute).href);
  if (!config) throw new Error(problems.map((p) => p.message).join('\n'));
  const { directory: _directory, mistakes: _mistakes, ...rest } = config;
  return { ...rest, url: absolute };
}
