// `shading-viewports/element`: importing it defines <shading-viewports> (in a browser; in Node it does nothing).
// It uses the app's own three, React, r3f and leva, like the component.
import { defineShadingViewportsElement } from './element/defineShadingViewportsElement';

defineShadingViewportsElement();

export { defineShadingViewportsElement, ELEMENT_NAME } from './element/defineShadingViewportsElement';
/** The attributes `<shading-viewports>` reads (URL parameters of the embed page have the same names). */
export { ATTRIBUTE_NAMES as ELEMENT_ATTRIBUTES } from './props/attributes';
