import { useMemo, useState } from 'react';
import { ShadingViewports } from 'shading-viewports';
import { BoxGeometry, SphereGeometry, TorusKnotGeometry, type BufferGeometry } from 'three';

/** The meshes the demo offers: the course teapot (a course-JSON file) and a few of three's geometries. */
const MESHES: Record<string, { label: string; make: () => string | BufferGeometry }> = {
  teapot: { label: 'Teapot (course JSON)', make: () => '/teapot.json' },
  sphere: { label: 'Sphere', make: () => new SphereGeometry(1, 48, 24) },
  'sphere-low': { label: 'Sphere, low resolution', make: () => new SphereGeometry(1, 12, 6) },
  cube: { label: 'Cube', make: () => new BoxGeometry(1.4, 1.4, 1.4) },
  'torus-knot': { label: 'Torus knot', make: () => new TorusKnotGeometry(0.8, 0.28, 160, 24) },
};

function initialMesh(): string {
  const asked = new URLSearchParams(window.location.search).get('mesh');
  return asked && asked in MESHES ? asked : 'teapot';
}

/** The demo page: the course teapot in three shaded viewports, a mesh picker and the instance's panel. */
export function App() {
  const [choice, setChoice] = useState(initialMesh);
  const mesh = useMemo(() => MESHES[choice]?.make() ?? '/teapot.json', [choice]);
  return (
    <main>
      <h1>Flat · Gouraud · Phong</h1>
      <p>
        One mesh, one point light, the Phong lighting model evaluated per face, per vertex and per fragment. Drag a
        viewport to turn its model; double-click to reset. The panel moves the light and changes the material.
      </p>
      <div className="toolbar">
        <span>
          <label htmlFor="mesh">Mesh</label>
          <select id="mesh" value={choice} onChange={(event) => setChoice(event.target.value)}>
            {Object.entries(MESHES).map(([key, { label }]) => (
              <option key={key} value={key}>
                {label}
              </option>
            ))}
          </select>
        </span>
      </div>
      <ShadingViewports mesh={mesh} />
    </main>
  );
}
