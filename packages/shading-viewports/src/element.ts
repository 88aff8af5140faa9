// `shading-viewports/element`: importing it defines <shading-viewports> (in a browser; in Node it does nothing).
// It uses the app's own three, React, r3f and leva, like the component.
import { defineShadingViewportsElement } from './element/defineShadingViewportsElement';

defineShadingViewportsElement();

export { defineShadingViewportsElement, ELEMENT_NAME } from './element/defineShadingViewportsElement';
export { ELEMENT_ATTRIBUTES } from './element/elementAttributes';
