// Shared steps of the accessibility specs (a11y*.spec.ts): axe's WCAG 2.1 A and AA rules on a page, each violation
// as one line that names the rule, the node and the state, the figure's panel opened as a user opens it, and Tab
// pressed until the focus reaches an element.
// Nothing here asserts by itself.
import AxeBuilder from '@axe-core/playwright';
import { PNG } from 'pngjs';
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

type Box = { x: number; y: number; width: number; height: number };

/** WCAG contrast ratio of two sRGB colours given in 0-255. */
function contrast(a: ArrayLike<number>, b: ArrayLike<number>): number {
  const luminance = ({ 0: r, 1: g, 2: b }: ArrayLike<number>) => {
    const channel = (c: number) => (c / 255 <= 0.04045 ? c / 255 / 12.92 : ((c / 255 + 0.055) / 1.055) ** 2.4);
    return 0.2126 * channel(r!) + 0.7152 * channel(g!) + 0.0722 * channel(b!);
  };
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi! + 0.05) / (lo! + 0.05);
}

async function shot(page: Page, clip: Box) {
  return PNG.sync.read(await page.screenshot({ clip, animations: 'disabled', caret: 'hide' }));
}

/**
 * Tabs through the page from its start (`count` stops at most) and measures, at each stop that `measured` takes (a
 * selector; the figure's own stops are figureAccess.spec.ts's and panelA11y.spec.ts's), the focus ring: the pixels of
 * the control's box 6 px out that change to a colour at least 3:1 against what was there unfocused. A ring of 2 px
 * along the control's sides in the window has about twice their length of them; fewer than their length is a stop
 * without a visible ring. Returns the stops
 * measured and one line per stop that fails.
 */
export async function focusRings(page: Page, measured: string, count: number) {
  await page.mouse.move(0, 0);
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  const stops: string[] = [];
  const failures: string[] = [];
  for (let i = 0; i < count; i++) {
    await page.keyboard.press('Tab');
    // Two frames: a control may style its focus in its own update (the code editor's cm-focused).
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
    const stop = await page.evaluate((selector) => {
      const element = document.activeElement as HTMLElement | null;
      if (!element || element === document.body) return null;
      // Back at a stop seen before: the Tab order went round.
      const seen = ((window as unknown as { ringStops?: WeakSet<Element> }).ringStops ??= new WeakSet());
      if (seen.has(element)) return 'round';
      seen.add(element);
      if (!element.matches(selector)) return null;
      element.scrollIntoView({ block: 'nearest', inline: 'nearest' });
      // The code editor's ring is drawn around the whole editor (gutters too), not its text.
      const c = (element.closest('.cm-editor') ?? element).getBoundingClientRect();
      const left = Math.max(0, Math.floor(c.left) - 6);
      const top = Math.max(0, Math.floor(c.top) - 6);
      const right = Math.min(innerWidth, Math.ceil(c.right) + 6);
      const bottom = Math.min(innerHeight, Math.ceil(c.bottom) + 6);
      const name = element.id || element.getAttribute('aria-label') || element.textContent?.trim().slice(0, 40);
      return {
        box: { x: left, y: top, width: right - left, height: bottom - top },
        // The sides of the control in the window (a tall editor's bottom can be below it).
        sides:
          (c.top >= 0 ? c.width : 0) +
          (c.bottom <= innerHeight ? c.width : 0) +
          (c.left >= 0 ? c.height : 0) +
          (c.right <= innerWidth ? c.height : 0),
        what: `${element.localName}${name ? ` "${name}"` : ''}`,
      };
    }, measured);
    if (stop === 'round') break;
    if (!stop) continue;
    stops.push(stop.what);
    const element = await page.evaluateHandle(() => document.activeElement as HTMLElement);
    const focused = await shot(page, stop.box);
    await element.evaluate((e) => e.blur());
    const unfocused = await shot(page, stop.box);
    await element.evaluate((e) => e.focus());
    let ring = 0;
    for (let p = 0; p < focused.data.length; p += 4)
      if (contrast(focused.data.subarray(p, p + 3), unfocused.data.subarray(p, p + 3)) >= 3) ring++;
    const needed = stop.sides;
    if (ring < needed)
      failures.push(`${stop.what}: ${ring} ring pixels at 3:1 or more, of ${Math.round(needed)} needed`);
  }
  return { stops, failures };
}
