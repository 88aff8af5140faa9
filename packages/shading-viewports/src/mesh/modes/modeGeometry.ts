import { BufferGeometry, type BufferAttribute } from 'three';

/**
 * How the mesh is drawn: its triangles, each edge once as a line, each vertex once as a point, or its triangles with
 * the vertex colours blended across them, unlit (the same picture in every viewport).
 */
export type RenderMode = 'triangles' | 'lines' | 'points' | 'colors';

/** The render modes, in the order the panel lists them. */
export const RENDER_MODES: readonly RenderMode[] = ['triangles', 'lines', 'points', 'colors'];

/** A geometry that reads the same vertex attributes as `source` (no copies), with its own index or none. */
function sharingAttributes(source: BufferGeometry): BufferGeometry {
  const shared = new BufferGeometry();
  for (const [name, attribute] of Object.entries(source.attributes)) shared.setAttribute(name, attribute);
  return shared;
}

/**
 * Each edge of the triangles once, as an index of line segments over the source's vertices. Vertices at the same
 * position (copies made for texture seams or hard edges) count as one, so a seam is not drawn twice.
 */
export function buildEdgeGeometry(source: BufferGeometry): BufferGeometry {
  const position = source.getAttribute('position') as BufferAttribute;
  const vertexCount = position.count;
  // One id per distinct position.
  const idOf = new Uint32Array(vertexCount);
  const ids = new Map<string, number>();
  const p = position.array;
  for (let v = 0; v < vertexCount; v++) {
    const key = `${p[3 * v]},${p[3 * v + 1]},${p[3 * v + 2]}`;
    let id = ids.get(key);
    if (id === undefined) {
      id = v;
      ids.set(key, id);
    }
    idOf[v] = id;
  }
  const index = source.getIndex();
  const corners = index ? index.array : null;
  const triangleCount = (corners ? corners.length : vertexCount) / 3;
  const seen = new Set<number>();
  const lines: number[] = [];
  const corner = (i: number) => (corners ? (corners[i] as number) : i);
  for (let t = 0; t < triangleCount; t++) {
    for (let e = 0; e < 3; e++) {
      const a = corner(3 * t + e);
      const b = corner(3 * t + ((e + 1) % 3));
      const ia = idOf[a] as number;
      const ib = idOf[b] as number;
      if (ia === ib) continue;
      const key = ia < ib ? ia * vertexCount + ib : ib * vertexCount + ia;
      if (seen.has(key)) continue;
      seen.add(key);
      lines.push(a, b);
    }
  }
  const edges = sharingAttributes(source);
  edges.setIndex(lines);
  return edges;
}

/** Each vertex once: the source's attributes drawn without an index. */
export function buildPointGeometry(source: BufferGeometry): BufferGeometry {
  return sharingAttributes(source);
}
