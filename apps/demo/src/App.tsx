import { useMemo, useRef, useState, type DragEvent } from 'react';
import { ShadingViewports, type ShadingViewportsHandle, type ShadingViewportsProps } from 'shading-viewports';
import { TorusKnotGeometry } from 'three';
import { useUrlFollowsFigure } from './useUrlFollowsFigure';

type MeshChoice = { label: string; make: () => ShadingViewportsProps['mesh'] };

/** The meshes the demo offers: the course teapot as a file, the package's built-in meshes, and a three geometry. */
const MESHES: Record<string, MeshChoice> = {
  teapot: { label: 'Teapot (course JSON file)', make: () => '/teapot.json' },
  sphere: { label: 'Sphere', make: () => 'sphere' },
  'sphere-low': { label: 'Sphere, low resolution', make: () => 'sphere-low' },
  cube: { label: 'Cube', make: () => 'cube' },
  cylinder: { label: 'Cylinder', make: () => 'cylinder' },
  'hollow-cylinder': { label: 'Hollow cylinder', make: () => 'hollow-cylinder' },
  torus: { label: 'Torus', make: () => 'torus' },
  'torus-knot': { label: 'Torus knot (a THREE.BufferGeometry)', make: () => new TorusKnotGeometry(0.8, 0.28, 160, 24) },
};

function initialMesh(): string {
  const asked = new URLSearchParams(window.location.search).get('mesh');
  return asked && asked in MESHES ? asked : 'teapot';
}

/** The demo page: the course teapot in three shaded viewports, a mesh picker, a file drop and the instance's panel. */
export function App() {
  const [choice, setChoice] = useState(initialMesh);
  const [file, setFile] = useState<File | null>(null);
  const [dragging, setDragging] = useState(false);
  const mesh = useMemo(() => file ?? MESHES[choice]?.make() ?? '/teapot.json', [choice, file]);
  const figure = useRef<ShadingViewportsHandle>(null);
  const link = useUrlFollowsFigure(figure, file ? null : choice);

  const onDrop = (event: DragEvent<HTMLElement>) => {
    event.preventDefault();
    setDragging(false);
    const dropped = event.dataTransfer.files[0];
    if (dropped) setFile(dropped);
  };

  return (
    <main
      onDragOver={(event) => {
        event.preventDefault();
        setDragging(true);
      }}
      onDragLeave={() => setDragging(false)}
      onDrop={onDrop}
      className={dragging ? 'dragging' : undefined}
    >
      <h1>Flat · Gouraud · Phong</h1>
      <p>
        One mesh, one point light, the Phong lighting model evaluated per face, per vertex and per fragment. Drag a
        viewport to turn its model (arrow keys too); double-click to reset. The panel moves the light, zooms, changes the
        material and draws the mesh as lines or points.
      </p>
      <div className="toolbar">
        <span>
          <label htmlFor="mesh">Mesh</label>
          <select
            id="mesh"
            value={file ? '' : choice}
            onChange={(event) => {
              setFile(null);
              setChoice(event.target.value);
            }}
          >
            {file && <option value="">{file.name}</option>}
            {Object.entries(MESHES).map(([key, { label }]) => (
              <option key={key} value={key}>
                {label}
              </option>
            ))}
          </select>
        </span>
        <span>
          <label htmlFor="file">Your own mesh</label>
          <input
            id="file"
            type="file"
            accept=".json,.obj,.stl,.ply,.gltf,.glb"
            onChange={(event) => setFile(event.target.files?.[0] ?? null)}
          />
        </span>
        <span className="hint">or drop a file (course JSON, OBJ, STL, PLY, glTF/GLB) anywhere on the page</span>
      </div>
      <ShadingViewports {...link.props} mesh={mesh} ref={figure} onReady={link.onReady} />
    </main>
  );
}
