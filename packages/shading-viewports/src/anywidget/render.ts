import { defineShadingViewportsElement, ELEMENT_NAME } from '../element/defineShadingViewportsElement';
import { PROP_NAMES, type PropName } from '../props/propTable';
import type { AnyModelLike } from './AnyModelLike';

/** The element's own methods that `render` calls (it is defined by this module, so they are there). */
interface FigureElement extends HTMLElement {
  setProp(name: PropName, value: unknown): void;
}

/**
 * anywidget's front-end contract: shows `<shading-viewports>` in `el`, its props read from the model's traits of the
 * same names (text as the element's attributes read it, `mesh` as a URL, a built-in name or a course-JSON object).
 * A trait change updates the figure; the function it returns (called by anywidget when the view goes) removes the
 * figure and its listeners.
 */
export function render({ model, el }: { model: AnyModelLike; el: HTMLElement }): () => void {
  defineShadingViewportsElement();
  const figure = document.createElement(ELEMENT_NAME) as FigureElement;
  // Python's None (null) means "not given": the default holds.
  const read = (name: PropName) => {
    const value = model.get(name);
    return value === null ? undefined : value;
  };
  for (const name of PROP_NAMES) {
    const value = read(name);
    if (value !== undefined) figure.setProp(name, value);
  }
  const listeners = PROP_NAMES.map((name) => {
    const listener = () => figure.setProp(name, read(name));
    model.on(`change:${name}`, listener);
    return [name, listener] as const;
  });
  el.appendChild(figure);
  return () => {
    for (const [name, listener] of listeners) model.off(`change:${name}`, listener);
    figure.remove();
  };
}
