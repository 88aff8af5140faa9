import { createRef } from 'react';
import { flushSync } from 'react-dom';
import { createRoot, type Root } from 'react-dom/client';
import { ERROR_COLORS } from '../core/viewConstants';
import type { EmbedCode, EmbedCodeOptions } from '../export/embedCode';
import type { ExportPngOptions, ShadingViewportsHandle } from '../export/exportPng';
import { ATTRIBUTE_NAMES, attributesToProps } from '../props/attributes';
import { PROP_NAMES, specOf, type PropName } from '../props/propTable';
// From the package's entry, not '../ShadingViewports': the build then keeps the component's code in dist/index.js, one
// file that the element imports, rather than in a chunk of its own that both import (one file gzips smaller).
import { ShadingViewports, type ShadingViewportsProps } from '../index';

/** The tag name the element is defined under by default. */
export const ELEMENT_NAME = 'shading-viewports';

const alertStyle = {
  margin: '0 0 6px',
  padding: '8px 10px',
  borderRadius: 4,
  background: ERROR_COLORS.background,
  color: ERROR_COLORS.text,
  border: `1px solid ${ERROR_COLORS.border}`,
  font: '13px/1.4 system-ui, sans-serif',
  whiteSpace: 'pre-wrap',
} as const;

/** A prop given as text, read as its (first) attribute; text that attribute cannot read is kept, for the component to name. */
function textAsProp(name: PropName, text: string): unknown {
  const codec = specOf(name).attribute;
  const first = codec?.names[0];
  if (!codec || first === undefined) return text;
  const value = codec.read((attribute) => (attribute === first ? text.trim() : undefined), []);
  return value === undefined ? text : value;
}

/** Where the text inside the tag says what to do if the script does not load: not part of the description. */
const FALLBACK_NOTE = '[data-fallback]';

/** The text of what the page wrote inside the tag, its no-script notes (`[data-fallback]`) left out. */
function descriptionOf(nodes: readonly Node[]): string {
  return nodes
    .map((node) => {
      if (!(node instanceof Element)) return node.nodeType === Node.TEXT_NODE ? (node.textContent ?? '') : '';
      if (node.matches(FALLBACK_NOTE)) return '';
      const copy = node.cloneNode(true) as Element;
      for (const note of copy.querySelectorAll(FALLBACK_NOTE)) note.remove();
      return copy.textContent ?? '';
    })
    .join(' ');
}

function createElementClass() {
  /**
   * `<shading-viewports mesh="teapot" light="3,4,5">`: the component as a custom element for plain HTML pages.
   * Every prop of the table is an attribute (kebab-case, as text) where it can be written as text, and a JavaScript
   * property of the same name as the prop (`element.shaders = {...}`), which wins over the attribute. It renders into
   * its own light DOM (leva's styles live in the document), fires `ready` and `error` events, and takes the size the
   * page gives it (`display: block`; squares from its width when no height is set). The text inside the tag is the
   * figure's description (read after its `label`) unless a `description` is given; a child marked `data-fallback` (the
   * note for a page whose script did not load) is shown only until the element starts, and never read as description.
   */
  class ShadingViewportsElement extends HTMLElement {
    static readonly observedAttributes = [...ATTRIBUTE_NAMES];
    #root: Root | null = null;
    #container: HTMLDivElement | null = null;
    // What the page wrote inside the tag, shown by the browser until the element is defined; taken out while the figure
    // is on the page (its text less its `data-fallback` notes is then the figure's description, unless a `description`
    // is given) and put back when it goes.
    #fallback: Node[] = [];
    #warned = '';
    #properties: Partial<Record<PropName, unknown>> = {};
    #handle = createRef<ShadingViewportsHandle>();

    connectedCallback() {
      // A property set before the element was defined is an own property that hides the accessor: pass it on.
      for (const name of PROP_NAMES) {
        if (!Object.prototype.hasOwnProperty.call(this, name)) continue;
        const value = (this as unknown as Record<string, unknown>)[name];
        delete (this as unknown as Record<string, unknown>)[name];
        this.#properties[name] = typeof value === 'string' ? textAsProp(name, value) : value;
      }
      if (!this.style.display) this.style.display = 'block';
      if (!this.#root) {
        this.#fallback = [...this.childNodes];
        for (const node of this.#fallback) this.removeChild(node);
        this.#container = document.createElement('div');
        this.#container.style.height = '100%';
        this.appendChild(this.#container);
        this.#root = createRoot(this.#container);
      }
      this.#render();
    }

    disconnectedCallback() {
      // Moving the element in the page disconnects and reconnects it at once: only a real removal unmounts.
      queueMicrotask(() => {
        if (this.isConnected || !this.#root) return;
        this.#root.unmount();
        this.#root = null;
        this.#container?.remove();
        this.#container = null;
        this.append(...this.#fallback);
        this.#fallback = [];
      });
    }

    attributeChangedCallback() {
      if (this.#root) this.#render();
    }

    /** One PNG of all viewports side by side (see the component's `toPNG`). */
    toPNG(options?: ExportPngOptions): Promise<Blob> {
      const handle = this.#handle.current;
      return handle
        ? handle.toPNG(options)
        : Promise.reject(new Error(`<${this.localName}>: toPNG before the element is on the page`));
    }

    /** The figure as it is now as `{ html, iframe, jsx, attributes }` (see the component's `embedCode`). */
    embedCode(options?: EmbedCodeOptions): EmbedCode {
      const handle = this.#handle.current;
      if (!handle) throw new Error(`<${this.localName}>: embedCode before the element is on the page`);
      return handle.embedCode(options);
    }

    /** The value a property was given, or undefined (then the attribute, or the default, holds). */
    getProp(name: PropName): unknown {
      return this.#properties[name];
    }

    /**
     * Sets a prop as a JavaScript value (undefined: back to the attribute, or the default). Text is read as the
     * attribute would be (`element.light = '3,4,5'`): React 19 sets a custom element's props as properties, so JSX
     * and MDX written with attribute text must mean the same.
     */
    setProp(name: PropName, value: unknown): void {
      if (value === undefined) delete this.#properties[name];
      else this.#properties[name] = typeof value === 'string' ? textAsProp(name, value) : value;
      if (this.#root) this.#render();
    }

    #render() {
      const root = this.#root;
      if (!root) return;
      const { props, problems } = attributesToProps((name) => this.getAttribute(name));
      const warning = problems.join('\n');
      if (warning && warning !== this.#warned) console.warn(`<${this.localName}>: ${warning}`);
      this.#warned = warning;
      const merged = { ...props, ...this.#properties } as ShadingViewportsProps;
      const text = descriptionOf(this.#fallback);
      if (merged.description === undefined && text.trim()) merged.description = text;
      const element = (
        <>
          {warning && (
            <div role="alert" data-shading-attributes="" style={alertStyle}>
              {warning}
            </div>
          )}
          <ShadingViewports
            {...merged}
            ref={this.#handle}
            onReady={() => this.dispatchEvent(new Event('ready'))}
            onError={(error) => this.dispatchEvent(new CustomEvent('error', { detail: error }))}
          />
        </>
      );
      // One synchronous commit, so `data-ready` is "false" as soon as the attribute is set.
      flushSync(() => root.render(element));
    }
  }
  // Each prop is a property of the element, named as the prop.
  for (const name of PROP_NAMES) {
    Object.defineProperty(ShadingViewportsElement.prototype, name, {
      configurable: true,
      enumerable: true,
      get(this: ShadingViewportsElement) {
        return this.getProp(name);
      },
      set(this: ShadingViewportsElement, value: unknown) {
        this.setProp(name, value);
      },
    });
  }
  return ShadingViewportsElement;
}

/**
 * Defines `<shading-viewports>` (or `name`) once; a second call, or a second copy of the package on the page, does
 * nothing. Outside a browser it does nothing and throws nothing.
 */
export function defineShadingViewportsElement(name: string = ELEMENT_NAME): void {
  if (typeof window === 'undefined' || typeof customElements === 'undefined' || customElements.get(name)) return;
  customElements.define(name, createElementClass());
}
