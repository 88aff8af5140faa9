// Shared steps of the accessibility specs (a11y*.spec.ts): axe's WCAG 2.1 A and AA rules on a page, each violation
// as one line that names the rule, the node and the state, the figure's panel opened as a user opens it, and Tab
// pressed until the focus reaches an element.
// Nothing here asserts by itself.
import AxeBuilder from '@axe-core/playwright';
import type { Locator, Page } from '@playwright/test';
import { expect } from './support';

/** The rule sets of WCAG 2.0 and 2.1, levels A and AA (axe's tags). */
export const WCAG_TAGS = ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'];

/** The widths every page is checked at: a desktop window, and the 320 CSS px of WCAG 1.4.10 (Reflow). */
export const WIDTHS = [1280, 320] as const;

/** axe's violations on the page now, one line each: "<state>: <rule> at <node>: <what axe says>". */
export async function violations(page: Page, state: string): Promise<string[]> {
  const { violations: found } = await new AxeBuilder({ page }).withTags(WCAG_TAGS).analyze();
  return found.flatMap((rule) =>
    rule.nodes.map(
      (node) =>
        `${state}: ${rule.id} at ${node.target.join(' > ')}: ${(node.failureSummary ?? rule.help)
          .replace(/^Fix (any|all) of the following:\s*/, '')
          .split('\n')[0]!
          .trim()}`,
    ),
  );
}

/**
 * Holds every request for `pattern` until the returned function is called: a figure whose mesh is a file stays
 * before `data-ready` for as long as the test needs, whatever the machine's speed.
 */
export async function holdRequests(page: Page, pattern: string): Promise<() => void> {
  let release!: () => void;
  const released = new Promise<void>((resolve) => (release = resolve));
  await page.unroute(pattern);
  await page.route(pattern, async (route) => {
    await released;
    await route.continue();
  });
  return release;
}

/** Opens a figure's folded panel with a click on its title bar's toggle, and waits until its controls are shown. */
export async function openPanel(root: Locator) {
  const panel = root.locator('[data-shading-panel]');
  const toggle = panel.locator('button[aria-expanded]').first();
  if ((await toggle.count()) > 0) {
    if ((await toggle.getAttribute('aria-expanded')) === 'false') await toggle.click();
  } else {
    // leva's own title bar: its chevron is an svg.
    await panel.locator('svg').first().click();
  }
  await expect.poll(async () => (await panel.boundingBox())?.height ?? 0).toBeGreaterThan(200);
}

/** The height of a figure's panel: leva's title bar alone when folded. */
export async function panelHeight(root: Locator): Promise<number> {
  return (await root.locator('[data-shading-panel]').boundingBox())?.height ?? 0;
}

/**
 * Presses Tab until the focused element (inside any shadow root) matches `selector`, at most `max` times; fails
 * naming what took the focus on the way.
 */
export async function tabTo(page: Page, selector: string, max = 60) {
  const seen: string[] = [];
  for (let i = 0; i < max; i++) {
    await page.keyboard.press('Tab');
    const focused = await page.evaluate((wanted) => {
      let element = document.activeElement;
      while (element?.shadowRoot?.activeElement) element = element.shadowRoot.activeElement;
      if (!element || element === document.body) return { found: false, what: 'body' };
      const what = `${element.localName}${element.id ? `#${element.id}` : ''}[${element.getAttribute('aria-label') ?? element.textContent?.slice(0, 30) ?? ''}]`;
      return { found: element.matches(wanted), what };
    }, selector);
    if (focused.found) return;
    seen.push(focused.what);
  }
  throw new Error(`${max} presses of Tab did not reach ${selector}; the focus went to ${seen.join(', ')}`);
}
