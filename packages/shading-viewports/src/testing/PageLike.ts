/**
 * The few methods of a Playwright `Page` the helpers call, typed structurally so that this module needs no
 * `@playwright/test` at run time (nor its types): pass your test's `page`.
 */
export interface PageLike {
  waitForFunction(
    pageFunction: (selector: string) => boolean,
    arg: string,
    options?: { timeout?: number },
  ): Promise<unknown>;
  evaluate<R, Arg>(pageFunction: (arg: Arg) => R | Promise<R>, arg: Arg): Promise<R>;
}

/** Where the helpers look when no selector is given: the (first) `<ShadingViewports>` root of the page. */
export const DEFAULT_SELECTOR = '[data-shading-viewports]';
