/**
 * An element's size in CSS pixels as the layout gives it, before any CSS transform of its ancestors: a reveal.js slide
 * scaled to fit the screen must not make its canvases smaller again inside it. Without a transform this is the
 * bounding box, fractions included; with one, the layout's whole-pixel offset size.
 */
export function layoutSize(element: HTMLElement): { width: number; height: number } {
  const rect = element.getBoundingClientRect();
  const transformed =
    Math.abs(rect.width - element.offsetWidth) >= 1 || Math.abs(rect.height - element.offsetHeight) >= 1;
  return transformed
    ? { width: element.offsetWidth, height: element.offsetHeight }
    : { width: rect.width, height: rect.height };
}
