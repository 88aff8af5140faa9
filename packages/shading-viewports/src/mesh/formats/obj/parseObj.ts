import type * as THREE from 'three';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { MeshError } from '../../MeshError';
import { buildGeometry, type BuildGeometryOptions } from '../../build/buildGeometry';
import { checkTriangleCount } from '../../build/checkTriangleCount';
import { mergeSceneMeshes } from '../mergeSceneMeshes';
import { rawMeshFromGeometry } from '../../build/rawMeshFromGeometry';
import { colorsInUnitRange } from '../../build/colorsInUnitRange';
import { withFileColors } from '../withFileColors';

const LABEL = 'The OBJ file';

/**
 * Reads Wavefront OBJ text with three's OBJLoader (polygons are fan-triangulated, all objects and groups merged).
 * A first pass over the lines counts triangles (MESH_TOO_LARGE before the loader allocates) and checks that every
 * face refers to vertices, uvs and normals defined before it (OBJLoader would read them as NaN). The file's
 * normals are used only when every face corner names one: OBJLoader fills the others with flat face normals.
 * Vertex colours (`v x y z r g b`, an extension many scanners and MeshLab write) become the `color` attribute, as the
 * file's numbers (0 to 1, or whole numbers 0 to 255 throughout); a file that colours some vertices only is refused.
 */
export function parseObj(text: string, options: BuildGeometryOptions = {}): THREE.BufferGeometry {
  const normalized = text.replace(/\r\n?/g, '\n').replace(/\\\n/g, '');
  const scan = scanObj(normalized, options.maxTriangles);
  if (scan.coloredVertices > 0 && scan.coloredVertices < scan.vertices) {
    throw new MeshError(
      'MESH_PARSE',
      `${LABEL} gives a colour ("v x y z r g b") to ${scan.coloredVertices} of its ${scan.vertices} vertices, starting at line ${scan.firstColorLine}, and none to the others (the first at line ${scan.firstUncoloredLine}); give every "v" line a colour, or none.`,
    );
  }
  if (scan.triangles === 0) {
    throw new MeshError(
      'MESH_EMPTY',
      `${LABEL} has no faces ("f" lines with three or more corners)${scan.vertices === 0 ? ' and no vertices ("v" lines)' : ''}.`,
    );
  }
  let group: THREE.Group;
  try {
    group = withFileColors(() => new OBJLoader().parse(normalized));
  } catch (error) {
    throw new MeshError(
      'MESH_PARSE',
      `${LABEL} could not be read: ${error instanceof Error ? error.message : String(error)}.`,
      { cause: error },
    );
  }
  const merged = mergeSceneMeshes(group, LABEL);
  disposeAll(group);
  if (!merged) throw new MeshError('MESH_EMPTY', `${LABEL} has no faces ("f" lines).`);
  try {
    const raw = rawMeshFromGeometry(merged, LABEL, scan.allCornersHaveNormals);
    // OBJLoader repeats each vertex's colour at every face corner: the range test sees the file's numbers.
    if (raw.colors) raw.colors = colorsInUnitRange(raw.colors, 3, LABEL, () => 'a colour number of a "v" line');
    return buildGeometry(raw, options);
  } finally {
    merged.dispose();
  }
}

interface ObjScan {
  vertices: number;
  /** "v" lines with a colour (six or more numbers), the line of the first of them, and of the first without one. */
  coloredVertices: number;
  firstColorLine: number;
  firstUncoloredLine: number;
  triangles: number;
  allCornersHaveNormals: boolean;
}

function scanObj(text: string, maxTriangles: number | undefined): ObjScan {
  let vertices = 0,
    uvs = 0,
    normals = 0,
    triangles = 0,
    coloredVertices = 0,
    firstColorLine = 0,
    firstUncoloredLine = 0;
  let allCornersHaveNormals = true;
  let lineNumber = 0;
  for (let start = 0; start < text.length;) {
    let end = text.indexOf('\n', start);
    if (end === -1) end = text.length;
    lineNumber++;
    const line = text.slice(start, end).trim();
    start = end + 1;
    const keyword = line.slice(0, 2);
    if (keyword === 'v ' || keyword === 'v\t') {
      vertices++;
      // OBJLoader reads a colour from a "v" line of seven or more words.
      if (line.split(/\s+/).length >= 7) {
        coloredVertices++;
        firstColorLine ||= lineNumber;
      } else {
        firstUncoloredLine ||= lineNumber;
      }
    } else if (keyword === 'vt') uvs++;
    else if (keyword === 'vn') normals++;
    else if (keyword === 'f ' || keyword === 'f\t') {
      const cornerTexts = line.slice(1).trim().split(/\s+/);
      for (const cornerText of cornerTexts) {
        const [v, t, n] = cornerText.split('/');
        checkReference(v, vertices, 'vertex', '"v"', lineNumber, cornerText);
        if (t !== undefined && t !== '') checkReference(t, uvs, 'texture coordinate', '"vt"', lineNumber, cornerText);
        if (n !== undefined && n !== '') checkReference(n, normals, 'normal', '"vn"', lineNumber, cornerText);
        else allCornersHaveNormals = false;
      }
      if (cornerTexts.length >= 3) {
        triangles += cornerTexts.length - 2;
        checkTriangleCount(triangles, maxTriangles, `${LABEL} (counted up to line ${lineNumber})`);
      }
    }
  }
  return { vertices, coloredVertices, firstColorLine, firstUncoloredLine, triangles, allCornersHaveNormals };
}

function checkReference(
  text: string | undefined,
  defined: number,
  what: string,
  keyword: string,
  line: number,
  corner: string,
): void {
  const value = text === undefined ? NaN : Number(text);
  if (!Number.isInteger(value)) {
    throw new MeshError('MESH_PARSE', `${LABEL}, line ${line}: face corner "${corner}" is not a ${what} number.`);
  }
  const resolved = value < 0 ? defined + value + 1 : value;
  if (value === 0 || resolved < 1 || resolved > defined) {
    throw new MeshError(
      'MESH_INDEX_RANGE',
      `${LABEL}, line ${line}: face corner "${corner}" refers to ${what} ${value}, but only ${defined} ${keyword} lines come before it (numbers start at 1; negative ones count back).`,
    );
  }
}

function disposeAll(root: THREE.Object3D): void {
  root.traverse((object) => {
    (object as THREE.Mesh).geometry?.dispose();
  });
}
