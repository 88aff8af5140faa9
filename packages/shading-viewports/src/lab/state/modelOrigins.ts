// The lab's rule for the modules of a config's own models (docs/models.md): a module is a script that runs in this
// page, and `lab.html?config=…` is a URL parameter anyone can write, so a link must never run a script someone else
// chose. A module is loaded only from the page's own origin, or from an origin the page's author allowed in the page
// itself (`<shading-lab allow-model-origins="…">`, the `allowModelOrigins` prop), never from the URL.
import { configModules, type ModuleLoader } from '../../grading/configModels';

/** The origins a page allows model modules from: its own, and the ones its author listed. */
function allowedOrigins(page: string, allow: readonly string[]): Set<string> {
  const origins = new Set([new URL(page).origin]);
  for (const entry of allow) {
    try {
      origins.add(new URL(entry).origin);
    } catch {
      // An entry that is not a URL allows nothing.
    }
  }
  origins.delete('null');
  return origins;
}

/**
 * The sentence that refuses a config from an origin the page does not allow when it names a model module, or null.
 * `config` is the config's absolute URL and `page` the page's.
 */
export function foreignConfigSentence(
  json: unknown,
  config: string,
  page: string,
  allow: readonly string[] = [],
): string | null {
  const modules = configModules(json);
  const origin = new URL(config).origin;
  if (modules.length === 0 || allowedOrigins(page, allow).has(origin)) return null;
  return `The grading config ${config} is on another origin (${origin}) than this page (${new URL(page).origin}) and names a model module (${modules.map((m) => m.name).join(', ')}): a model's module runs as a script of this page, so the lab loads one only with a config of this page's own origin, or of an origin the page allows (allow-model-origins).`;
}

/** How the lab loads a config's model modules: by URL next to the config, each from an allowed origin only. */
export function labModuleLoader(config: string, page: string, allow: readonly string[] = []): ModuleLoader {
  const origins = allowedOrigins(page, allow);
  return {
    resolve(module) {
      const url = new URL(module, config);
      if (!origins.has(url.origin))
        throw new Error(
          `the module ${url.href} is not on this page's origin (${new URL(page).origin}) nor on one the page allows (allow-model-origins), so it is not loaded`,
        );
      return url.href;
    },
    load: (url) => import(/* @vite-ignore */ url) as Promise<{ default?: unknown }>,
  };
}
