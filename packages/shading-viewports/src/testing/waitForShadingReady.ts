import { DEFAULT_SELECTOR, type PageLike } from './PageLike';

/** Options of `waitForShadingReady`. */
export interface WaitOptions {
  /** Milliseconds before giving up, default: the page's own default timeout. */
  timeout?: number;
}

/**
 * Waits until the instance at `selector` (its root, or an element holding instances: then all of them) shows its
 * current props in every viewport: `data-ready="true"`, the component's own signal, never a sleep.
 */
export async function waitForShadingReady(
  page: PageLike,
  selector: string = DEFAULT_SELECTOR,
  options: WaitOptions = {},
): Promise<void> {
  await page.waitForFunction(
    (scope: string) => {
      const found = document.querySelector(scope);
      if (!found) return false;
      const roots = found.matches('[data-shading-viewports]')
        ? [found]
        : Array.from(found.querySelectorAll('[data-shading-viewports]'));
      return roots.length > 0 && roots.every((root) => root.getAttribute('data-ready') === 'true');
    },
    selector,
    options.timeout === undefined ? {} : { timeout: options.timeout },
  );
}
