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
  'color-triangle': { label: 'Colour triangle (vertex colours: draw as "colors")', make: () => 'color-triangle' },
  'torus-knot': { label: 'Torus knot (a THREE.BufferGeometry)', make: () => new TorusKnotGeometry(0.8, 0.28, 160, 24) },
};

function initialMesh(): string {
  const asked = new URLSearchParams(window.location.search).get('mesh');
  return asked && asked in MESHES ? asked : 'teapot';
}

/** The extensions of the files a mesh can be given with (a .gltf's buffers and images, an OBJ's materials). */
const ACCEPT = '.json,.obj,.mtl,.stl,.ply,.gltf,.glb,.bin,.png,.jpg,.jpeg,.webp,.ktx2';

/** The files of a drop, folders walked into (a dropped folder's files come as entries, not in `files`). */
async function droppedFiles(transfer: DataTransfer): Promise<File[]> {
  const entries = Array.from(transfer.items, (item) => item.webkitGetAsEntry?.() ?? null);
  if (entries.some((entry) => entry === null) || !entries.some((entry) => entry?.isDirectory))
    return Array.from(transfer.files);
  const files: File[] = [];
  const walk = async (entry: FileSystemEntry): Promise<void> => {
    if (entry.isFile) {
      files.push(await new Promise<File>((resolve, reject) => (entry as FileSystemFileEntry).file(resolve, reject)));
      return;
    }
    const reader = (entry as FileSystemDirectoryEntry).createReader();
    // readEntries answers in batches until it returns none.
    for (;;) {
      const batch = await new Promise<FileSystemEntry[]>((resolve, reject) => reader.readEntries(resolve, reject));
      if (batch.length === 0) break;
      for (const child of batch) await walk(child);
    }
  };
  for (const entry of entries) if (entry) await walk(entry);
  return files;
}

/** What the picker shows for files given by the user: the mesh file's name, and how many came with it. */
function filesLabel(files: File[]): string {
  const main = files.find((f) => /\.(gltf|glb|obj|stl|ply|json)$/i.test(f.name)) ?? files[0];
  return files.length === 1 ? (main?.name ?? '') : `${main?.name ?? 'files'} (+${files.length - 1} files)`;
}

/** The demo page: the course teapot in three shaded viewports, a mesh picker, a file drop and the instance's panel. */
export function App() {
  const [choice, setChoice] = useState(initialMesh);
  const [files, setFiles] = useState<File[] | null>(null);
  const [dragging, setDragging] = useState(false);
  // One file is given as a File, several (a .gltf with its .bin and images) as the list.
  const mesh = useMemo(
    () => (files ? (files.length === 1 ? files[0]! : files) : (MESHES[choice]?.make() ?? '/teapot.json')),
    [choice, files],
  );
  const pick = (list: FileList | File[] | null | undefined) => {
    const picked = list ? Array.from(list) : [];
    if (picked.length > 0) setFiles(picked);
  };
  const figure = useRef<ShadingViewportsHandle>(null);
  const link = useUrlFollowsFigure(figure, files ? null : choice);

  const onDrop = (event: DragEvent<HTMLElement>) => {
    event.preventDefault();
    setDragging(false);
    void droppedFiles(event.dataTransfer).then(pick);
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
        viewport to turn its model (arrow keys too); double-click to reset. The panel moves the light, zooms, changes
        the material and draws the mesh as lines or points.
      </p>
      <div className="toolbar">
        <span>
          <label htmlFor="mesh">Mesh</label>
          <select
            id="mesh"
            value={files ? '' : choice}
            onChange={(event) => {
              setFiles(null);
              setChoice(event.target.value);
            }}
          >
            {files && <option value="">{filesLabel(files)}</option>}
            {Object.entries(MESHES).map(([key, { label }]) => (
              <option key={key} value={key}>
                {label}
              </option>
            ))}
          </select>
        </span>
        <span>
          <label htmlFor="file">Your own mesh</label>
          <input id="file" type="file" multiple accept={ACCEPT} onChange={(event) => pick(event.target.files)} />
        </span>
        <span>
          <label htmlFor="folder">or a folder</label>
          <input id="folder" type="file" {...{ webkitdirectory: '' }} onChange={(event) => pick(event.target.files)} />
        </span>
        <span className="hint">
          or drop files or a folder (course JSON, OBJ, STL, PLY, glTF/GLB; a .gltf with its .bin and images) anywhere on
          the page
        </span>
      </div>
      <ShadingViewports {...link.props} mesh={mesh} ref={figure} onReady={link.onReady} />
    </main>
  );
}
