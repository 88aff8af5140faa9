// `shading-viewports/standalone`: the element with React, three, r3f and leva inside, for a plain
// <script type="module"> on a course page. Loading it defines <shading-viewports> (once, even if loaded twice).
import { defineShadingViewportsElement } from './element/defineShadingViewportsElement';

defineShadingViewportsElement();

export * from './element';
export * from './index';
