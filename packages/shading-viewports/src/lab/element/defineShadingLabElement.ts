import { isShadingModel, type ShadingModel } from '../../models/shadingModels';
import type { ShaderBindings } from '../../props/bindingVocabulary';
import type { LabInspection } from '../inspect/inspectLabPixel';
import type { LabConvention, LabSources, LabState } from '../state/LabState';
import type { LabVerdictEvent } from '../run/verdictEvent';
import type { AttachLab, LabController, LabElementProps } from './LabController';

/** The tag name of the lab element. */
export const LAB_ELEMENT_NAME = 'shading-lab';

const ATTRIBUTES = ['config', 'convention', 'models', 'mesh', 'allow-model-origins'] as const;

/**
 * Defines `<shading-lab>` once (a second call, or a second copy of the package, does nothing). The element is light:
 * the lab itself (React, the component, CodeMirror) comes from `load()` when the first one is put on the page.
 *
 * Attributes: `config` (a grading config's URL), `convention` (`course` or `three`: the starters' names), `models`
 * (comma-separated), `mesh`, `allow-model-origins` (origins, space-separated, besides the page's own that a config's model
 * modules may come from; docs/models.md). Properties: `sources` (`{ phong: { vertexShader, fragmentShader }, … }`), `bindings`,
 * `state` (a whole LabState, e.g. from a share link), which win over the attributes; `inspect(model, x, y)` and
 * `getState()`. Events: `compile`, `verdict`, `statechange`, `ready`, `error` (see attachLab).
 */
export function defineShadingLabElement(
  load: () => Promise<{ attachLab: AttachLab }>,
  name: string = LAB_ELEMENT_NAME,
): void {
  if (typeof window === 'undefined' || typeof customElements === 'undefined' || customElements.get(name)) return;

  class ShadingLabElement extends HTMLElement {
    static readonly observedAttributes = [...ATTRIBUTES];
    #controller: LabController | null = null;
    #loading: Promise<void> | null = null;
    #sources: Partial<Record<ShadingModel, LabSources>> | undefined;
    #bindings: ShaderBindings | undefined;
    #state: Partial<LabState> | undefined;

    connectedCallback() {
      for (const key of ['sources', 'bindings', 'state'] as const) {
        // A property set before the element was defined hides the accessor: pass it on.
        if (!Object.prototype.hasOwnProperty.call(this, key)) continue;
        const value = (this as unknown as Record<string, unknown>)[key];
        delete (this as unknown as Record<string, unknown>)[key];
        (this as unknown as Record<string, unknown>)[key] = value;
      }
      if (!this.style.display) this.style.display = 'block';
      if (this.#controller || this.#loading) return;
      this.#loading = load().then(
        ({ attachLab }) => {
          this.#loading = null;
          if (this.isConnected) this.#controller = attachLab(this, this.#props());
        },
        (error: unknown) => {
          this.#loading = null;
          const message = `The shader lab could not load: ${(error as Error).message ?? String(error)}`;
          const box = document.createElement('p');
          box.setAttribute('role', 'alert');
          box.textContent = message;
          this.append(box);
          this.dispatchEvent(new CustomEvent('error', { detail: new Error(message) }));
        },
      );
    }

    disconnectedCallback() {
      queueMicrotask(() => {
        if (this.isConnected || !this.#controller) return;
        this.#controller.unmount();
        this.#controller = null;
      });
    }

    attributeChangedCallback() {
      this.#controller?.update(this.#props());
    }

    get sources() {
      return this.#sources;
    }
    set sources(value) {
      this.#sources = value;
      this.#controller?.update(this.#props());
    }
    get bindings() {
      return this.#bindings;
    }
    set bindings(value) {
      this.#bindings = value;
      this.#controller?.update(this.#props());
    }
    get state() {
      return this.#state;
    }
    set state(value) {
      this.#state = value;
      this.#controller?.update(this.#props());
    }

    /** The values behind pixel (x, y) of `model`'s pictures; null before a picture or over the background. */
    inspect(model: ShadingModel, x: number, y: number): LabInspection | null {
      return this.#controller?.inspect(model, x, y) ?? null;
    }

    /** The lab's whole state now (null until it is shown). */
    getState(): LabState | null {
      return this.#controller?.getState() ?? null;
    }

    /** Each model's last verdict (the grading CLI's numbers). */
    verdicts(): Partial<Record<ShadingModel, LabVerdictEvent>> {
      return this.#controller?.verdicts() ?? {};
    }

    #props(): LabElementProps {
      const convention = this.getAttribute('convention');
      const models = (this.getAttribute('models') ?? '')
        .split(',')
        .map((m) => m.trim())
        .filter(isShadingModel);
      const mesh = this.getAttribute('mesh');
      const state: Partial<LabState> = { ...this.#state };
      if (!this.#state?.convention && (convention === 'course' || convention === 'three'))
        state.convention = convention as LabConvention;
      if (!this.#state?.models && models.length > 0) state.models = models;
      if (mesh && !this.#state?.scene) state.scene = { ...(state.scene as LabState['scene']), mesh };
      if (this.#sources) state.sources = { ...state.sources, ...this.#sources };
      if (this.#bindings) state.bindings = this.#bindings;
      const allowModelOrigins = (this.getAttribute('allow-model-origins') ?? '').split(/[\s,]+/).filter(Boolean);
      return { config: this.getAttribute('config'), state, allowModelOrigins };
    }
  }
  customElements.define(name, ShadingLabElement);
}
