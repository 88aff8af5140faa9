// Proves a mesh given as several files (File[] as a picker or a drop hands them over) loads like the same glTF with its
// buffer embedded, whatever the order, folders or extra images, and that a missing or extra file is a clear error; does
// NOT test FileList itself (Node has none; it goes through the same path) nor the demo's drop handling (Playwright).
import { describe, expect, it } from 'vitest';
import { loadMesh } from '../../../packages/shading-viewports/src/mesh/loadMesh';
import { expectMeshError, fixtureBytes, realBytes } from './helpers';

const gltfText = new TextDecoder().decode(realBytes('Box/Box.gltf'));
const bin = realBytes('Box/Box0.bin');
const png = realBytes('BoxMetaDraco/Texture0_MeshFeatures.png');

/** The same glTF with its buffer as a data: URI, read by the embedded-buffer path (no files involved). */
function embedded(): ArrayBuffer {
  const json = JSON.parse(gltfText) as { buffers: { uri: string }[] };
  json.buffers[0]!.uri = `data:application/octet-stream;base64,${Buffer.from(bin).toString('base64')}`;
  return new TextEncoder().encode(JSON.stringify(json)).buffer as ArrayBuffer;
}

function sameArrays(a: THREE_Geometry, b: THREE_Geometry): void {
  for (const name of ['position', 'normal'] as const) {
    expect(Array.from(a.getAttribute(name).array as Float32Array), name).toEqual(
      Array.from(b.getAttribute(name).array as Float32Array),
    );
  }
  expect(Array.from(a.getIndex()?.array ?? []), 'index').toEqual(Array.from(b.getIndex()?.array ?? []));
}
type THREE_Geometry = Awaited<ReturnType<typeof loadMesh>>;

describe('several files as one mesh', () => {
  it('Box.gltf with Box0.bin (Draco testdata) equals the same glTF with the buffer embedded', async () => {
    const reference = await loadMesh(embedded(), { format: 'gltf' });
    sameArrays(await loadMesh([new File([gltfText], 'Box.gltf'), new File([bin], 'Box0.bin')]), reference);
  });

  it('in any order, with images beside it and the files in a folder (a folder pick names them by relative path)', async () => {
    const reference = await loadMesh(embedded(), { format: 'gltf' });
    const files = [
      new File([png], 'models/box/textures/a.png'),
      new File([bin], 'models/box/Box0.bin'),
      new File([gltfText], 'models/box/Box.gltf'),
    ];
    sameArrays(await loadMesh(files), reference);
    // A URI into a sub-folder, resolved against the .gltf's own folder.
    const moved = gltfText.replace('"Box0.bin"', '"data/Box0.bin"');
    sameArrays(await loadMesh([new File([moved], 'box/Box.gltf'), new File([bin], 'box/data/Box0.bin')]), reference);
    // A picker gives names only: the URI's file name is enough when it is unique.
    sameArrays(await loadMesh([new File([moved], 'Box.gltf'), new File([bin], 'Box0.bin')]), reference);
    // Percent-encoded URIs name files with spaces.
    const spaced = gltfText.replace('"Box0.bin"', '"Box%200.bin"');
    sameArrays(await loadMesh([new File([spaced], 'Box.gltf'), new File([bin], 'Box 0.bin')]), reference);
  });

  it('a .glb or any other single mesh file in a list loads as that file', async () => {
    const alone = await loadMesh(fixtureBytes('two-meshes.glb'));
    sameArrays(
      await loadMesh([new File([fixtureBytes('two-meshes.glb')], 'two-meshes.glb'), new File([png], 'unused.png')]),
      alone,
    );
    const obj = await loadMesh(new File([fixtureBytes('cube-quads.obj')], 'cube.obj'));
    sameArrays(
      await loadMesh([new File(['newmtl x\n'], 'cube.mtl'), new File([fixtureBytes('cube-quads.obj')], 'cube.obj')]),
      obj,
    );
  });

  it('a missing buffer file is MESH_FETCH naming it and the files given', async () => {
    await expectMeshError(
      loadMesh([new File([gltfText], 'Box.gltf'), new File([png], 'a.png')]),
      'MESH_FETCH',
      /needs "Box0\.bin" for buffer 0, which is not among the files given \("Box\.gltf", "a\.png"\)/,
    );
  });

  it('a .gltf alone, as a file or bytes, says it needs its .bin given with it', async () => {
    await expectMeshError(
      loadMesh(new File([gltfText], 'Box.gltf')),
      'MESH_FETCH',
      /keeps its data in "Box0\.bin", a separate file.*give the \.gltf together with "Box0\.bin"/,
    );
    await expectMeshError(
      loadMesh(new TextEncoder().encode(gltfText).buffer as ArrayBuffer),
      'MESH_FETCH',
      /"Box0\.bin"/,
    );
  });

  it('no mesh file, two mesh files, an empty list, or something that is not a file: clear errors', async () => {
    await expectMeshError(
      loadMesh([new File([bin], 'Box0.bin'), new File([png], 'a.png')]),
      'MESH_FORMAT',
      /None of the files given \("Box0\.bin", "a\.png"\) is a mesh file/,
    );
    await expectMeshError(
      loadMesh([new File(['v 0 0 0'], 'a.obj'), new File([fixtureBytes('cube-ascii.stl')], 'b.stl')]),
      'MESH_FORMAT',
      /2 mesh files were given \("a\.obj", "b\.stl"/,
    );
    await expectMeshError(loadMesh([]), 'MESH_EMPTY', /empty list of files/);
    await expectMeshError(
      loadMesh([new File([gltfText], 'Box.gltf'), 'Box0.bin'] as unknown as File[]),
      'MESH_FORMAT',
      /mesh\[1\] is a string; an array given as the mesh must hold files/,
    );
  });

  it('the .gltf wins over JSON files given with it (a course JSON beside a glTF is not a second mesh)', async () => {
    const reference = await loadMesh(embedded(), { format: 'gltf' });
    sameArrays(
      await loadMesh([
        new File(['{"note": 1}'], 'meta.json'),
        new File([gltfText], 'Box.gltf'),
        new File([bin], 'Box0.bin'),
      ]),
      reference,
    );
  });
});
