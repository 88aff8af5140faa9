// Models made by defineShadingModel in a page: the component given a model object in `models`, and the element
// given a registered model's name in its `models` attribute. A test renders instances by name (window.modelsPage).
import { flushSync } from 'react-dom';
import { createRoot } from 'react-dom/client';
import {
  defineShadingModel,
  registerShadingModel,
  ShadingViewports,
  type ShadingViewportsProps,
} from 'shading-viewports';
import 'shading-viewports/element';
import { TOON_DEFINITION } from '../../../fixtures/models/toonModel';
import { TEST_GEOMETRIES } from './testGeometries';

const toon = defineShadingModel(TOON_DEFINITION);
// Declares a uniform its GLSL does not declare, and one of another type than the GLSL's.
const missing = defineShadingModel({
  ...TOON_DEFINITION,
  name: 'toon-missing',
  label: 'Toon missing',
  uniforms: [...(TOON_DEFINITION.uniforms ?? []), { name: 'uOutline', type: 'float', value: 1 }],
});
const mistyped = defineShadingModel({
  ...TOON_DEFINITION,
  name: 'toon-mistyped',
  label: 'Toon mistyped',
  uniforms: [{ name: 'uBands', type: 'int', value: 4 }, ...(TOON_DEFINITION.uniforms ?? []).slice(1)],
});
const MODELS: Record<string, typeof toon> = { toon, 'toon-missing': missing, 'toon-mistyped': mistyped };
// The element reads names: the page registers the model it uses (the component registers what it is given).
registerShadingModel(toon);

interface ModelsInstance {
  id: string;
  /** Model names; a model of this page is given to the component as its object. */
  models: string[];
  props?: Record<string, unknown>;
  /** An element with these attributes (its mesh the built-in sphere) instead of the component. */
  element?: Record<string, string>;
  /** The instance's width in CSS pixels, default: 642 (two 320 px canvases and their gap). */
  width?: number;
}

const events: { id: string; type: 'ready' | 'error'; message?: string; code?: string }[] = [];
const root = createRoot(document.getElementById('root') as HTMLElement);
const sphere = TEST_GEOMETRIES.sphere();

/** A `<shading-viewports>` element with the instance's attributes and its models by name. */
function element(instance: ModelsInstance): HTMLElement {
  const made = document.createElement('shading-viewports');
  for (const [name, value] of Object.entries({
    mesh: 'sphere',
    ...instance.element,
    models: instance.models.join(' '),
  }))
    made.setAttribute(name, value);
  return made;
}

function render(instances: ModelsInstance[]) {
  flushSync(() =>
    root.render(
      <>
        {instances.map((instance) => (
          <div key={instance.id} id={instance.id} style={{ width: instance.width ?? 642 }}>
            {instance.element ? (
              <div ref={(host) => void (host && !host.firstChild && host.append(element(instance)))} />
            ) : (
              <ShadingViewports
                {...(instance.props as Omit<ShadingViewportsProps, 'mesh'>)}
                mesh={sphere}
                models={instance.models.map((name) => MODELS[name] ?? name)}
                onReady={() => events.push({ id: instance.id, type: 'ready' })}
                onError={(error) =>
                  events.push({
                    id: instance.id,
                    type: 'error',
                    message: error.message,
                    code: (error as { code?: string }).code,
                  })
                }
              />
            )}
          </div>
        ))}
      </>,
    ),
  );
}

declare global {
  interface Window {
    modelsPage: { render(instances: ModelsInstance[]): void; events: typeof events };
  }
}

window.modelsPage = { render, events };
