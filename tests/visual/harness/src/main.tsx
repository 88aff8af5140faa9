import { StrictMode } from 'react';
import { flushSync } from 'react-dom';
import { createRoot } from 'react-dom/client';
import { loadMesh, ShadingViewports, type ShadingViewportsHandle, type ShadingViewportsProps } from 'shading-viewports';
import type { BufferGeometry } from 'three';
import { activeNames } from '../../../../packages/shading-viewports/src/lab/bindings/activeNames';
import teapot from '../../../../packages/shading-viewports/src/mesh/primitives/teapot.json';
import type { HarnessEvent, HarnessInstance } from './harnessTypes';
import { TEST_GEOMETRIES } from './testGeometries';

declare global {
  interface Window {
    harness: {
      render(instances: HarnessInstance[]): void;
      events: HarnessEvent[];
      /** The instance's `toPNG(options)` as base64 of the PNG's bytes, or the rejection's message as `error: …`. */
      toPNG(id: string, options?: unknown): Promise<string>;
      /** The package's loadMesh, for a test that builds a mesh in the page (files, a point cloud) to pass as a prop. */
      loadMesh: typeof loadMesh;
      /** The instance's `embedCode(options)`. */
      embedCode(id: string, options?: { embedPage?: string }): ReturnType<ShadingViewportsHandle['embedCode']>;
      /** The lab's activeNames (src/lab/bindings), not yet a package export: a program's active names in a WebGL2 context. */
      activeNames: typeof activeNames;
    };
  }
}

const root = createRoot(document.getElementById('root') as HTMLElement);
const geometries = new Map<string, BufferGeometry>();
const events: HarnessEvent[] = [];
const handles = new Map<string, ShadingViewportsHandle>();

function meshFor(instance: HarnessInstance): ShadingViewportsProps['mesh'] {
  if (instance.geometry === 'teapot') return teapot;
  if (instance.geometry) {
    // One geometry object per instance and name, so re-rendering with new props does not count as a new mesh.
    const key = `${instance.id}:${instance.geometry}`;
    let geometry = geometries.get(key);
    if (!geometry) {
      geometry = TEST_GEOMETRIES[instance.geometry]();
      geometries.set(key, geometry);
    }
    return geometry;
  }
  return instance.props.mesh as ShadingViewportsProps['mesh'];
}

// Renders in one synchronous commit, so a test can read the DOM of that very commit right after.
function render(instances: HarnessInstance[]) {
  flushSync(() =>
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
              ref={(handle: ShadingViewportsHandle | null) => {
                if (handle) handles.set(instance.id, handle);
                else handles.delete(instance.id);
              }}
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
          </div>
        ))}
      </StrictMode>,
    ),
  );
}

async function toPNG(id: string, options?: unknown): Promise<string> {
  const handle = handles.get(id);
  if (!handle) return `error: no instance ${id}`;
  try {
    const bytes = new Uint8Array(
      await (await handle.toPNG(options as Parameters<ShadingViewportsHandle['toPNG']>[0])).arrayBuffer(),
    );
    let binary = '';
    for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return btoa(binary);
  } catch (error) {
    return `error: ${(error as Error).message}`;
  }
}

function embedCode(id: string, options?: { embedPage?: string }) {
  const handle = handles.get(id);
  if (!handle) throw new Error(`no instance ${id}`);
  return handle.embedCode(options);
}

window.harness = { render, events, toPNG, embedCode, loadMesh, activeNames };
