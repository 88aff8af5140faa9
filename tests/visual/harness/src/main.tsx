import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { ShadingViewports, type ShadingViewportsProps } from 'shading-viewports';
import { BoxGeometry, SphereGeometry, type BufferGeometry } from 'three';
import { HARNESS_GEOMETRIES, type HarnessInstance, type HarnessEvent } from './harnessTypes';

// Geometries a test names instead of passing a URL; the test builds the same ones in Node to compute expectations.
const makeGeometry: Record<(typeof HARNESS_GEOMETRIES)[number], () => BufferGeometry> = {
  sphere: () => new SphereGeometry(1, 64, 32),
  cube: () => new BoxGeometry(1, 1, 1),
};

declare global {
  interface Window {
    harness: { render(instances: HarnessInstance[]): void; events: HarnessEvent[] };
  }
}

const root = createRoot(document.getElementById('root') as HTMLElement);
const geometries = new Map<string, BufferGeometry>();
const events: HarnessEvent[] = [];

function meshFor(instance: HarnessInstance): ShadingViewportsProps['mesh'] {
  if (instance.geometry) {
    const key = `${instance.id}:${instance.geometry}`;
    let geometry = geometries.get(key);
    if (!geometry) {
      geometry = makeGeometry[instance.geometry]();
      geometries.set(key, geometry);
    }
    return geometry;
  }
  return instance.props.mesh as ShadingViewportsProps['mesh'];
}

function render(instances: HarnessInstance[]) {
  root.render(
    <StrictMode>
      {instances.map((instance) => (
        <div
          key={instance.id}
          id={instance.id}
          className="instance"
          style={{ width: instance.width ?? 1100, height: instance.height }}
        >
          <ShadingViewports
            {...(instance.props as Omit<ShadingViewportsProps, 'mesh'>)}
            mesh={meshFor(instance)}
            onReady={() => events.push({ id: instance.id, type: 'ready' })}
            onError={(error) =>
              events.push({ id: instance.id, type: 'error', message: error.message, code: (error as { code?: string }).code })
            }
          />
        </div>
      ))}
    </StrictMode>,
  );
}

window.harness = { render, events };
