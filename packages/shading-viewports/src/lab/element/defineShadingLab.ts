import { attachLab } from './attachLab';
import { defineShadingLabElement, LAB_ELEMENT_NAME } from './defineShadingLabElement';

/** Defines `<shading-lab>` (or `name`) in an app that bundles `shading-viewports/lab`: the element of dist/lab.html. */
export function defineShadingLab(name: string = LAB_ELEMENT_NAME): void {
  defineShadingLabElement(() => Promise.resolve({ attachLab }), name);
}
