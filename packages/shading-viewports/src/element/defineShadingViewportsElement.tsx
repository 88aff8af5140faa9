import { flushSync } from 'react-dom';
import { createRoot, type Root } from 'react-dom/client';
import { attributesToProps, ELEMENT_ATTRIBUTES } from './elementAttributes';
import { ShadingViewports } from '../ShadingViewports';

/** The tag name the element is defined under by default. */
export const ELEMENT_NAME = 'shading-viewports';

const alertStyle = {
  margin: '0 0 6px',
  padding: '8px 10px',
  borderRadius: 4,
  background: '#5c1a1a',
  color: '#ffe9e9',
  border: '1px solid #e06666',
  font: '13px/1.4 system-ui, sans-serif',
  whiteSpace: 'pre-wrap',
} as const;

function createElementClass() {
  /**
   * `<shading-viewports mesh="teapot" light="3,4,5">`: the component as a custom element for plain HTML pages.
   * It renders into its own light DOM (leva's styles live in the document), fires `ready` and `error` events, and
   * takes the size the page gives it (`display: block`; squares from its width when no height is set).
   */
  return class ShadingViewportsElement extends HTMLElement {
    static readonly observedAttributes = [...ELEMENT_ATTRIBUTES];
    #root: Root | null = null;
    #container: HTMLDivElement | null = null;
    #warned = '';

    connectedCallback() {
      if (!this.style.display) this.style.display = 'block';
      if (!this.#root) {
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
      });
    }

    attributeChangedCallback() {
      if (this.#root) this.#render();
    }

    #render() {
      const root = this.#root;
      if (!root) return;
      const { props, problems } = attributesToProps((name) => this.getAttribute(name));
      const warning = problems.join('\n');
      if (warning && warning !== this.#warned) console.warn(`<${this.localName}>: ${warning}`);
      this.#warned = warning;
      const element = (
        <>
          {warning && (
            <div role="alert" data-shading-attributes="" style={alertStyle}>
              {warning}
            </div>
          )}
          <ShadingViewports
            {...props}
            mesh={props.mesh as string}
            onReady={() => this.dispatchEvent(new Event('ready'))}
            onError={(error) => this.dispatchEvent(new CustomEvent('error', { detail: error }))}
          />
        </>
      );
      // One synchronous commit, so `data-ready` is "false" as soon as the attribute is set.
      flushSync(() => root.render(element));
    }
  };
}

/**
 * Defines `<shading-viewports>` (or `name`) once; a second call, or a second copy of the package on the page, does
 * nothing. Outside a browser it does nothing and throws nothing.
 */
export function defineShadingViewportsElement(name: string = ELEMENT_NAME): void {
  if (typeof window === 'undefined' || typeof customElements === 'undefined' || customElements.get(name)) return;
  customElements.define(name, createElementClass());
}
