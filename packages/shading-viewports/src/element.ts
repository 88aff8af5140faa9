// `shading-viewports/element`: importing it defines <shading-viewports> (in a browser; in Node it does nothing).
// It uses the app's own three, React, r3f and leva, like the component.
import { defineShadingViewportsElement } from './defineShadingViewportsElement';

defineShadingViewportsElement();

export { defineShadingViewportsElement, ELEMENT_NAME } from './defineShadingViewportsElement';
export { ELEMENT_ATTRIBUTES } from './elementAttributes';
