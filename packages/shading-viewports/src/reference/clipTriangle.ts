/** A vertex after the vertex stage: its clip-space position (x, y, z, w) and the values it hands to the fragments. */
export interface ClipVertex {
  position: readonly [number, number, number, number];
  varyings: readonly number[];
}

// A point is inside a clip plane when this is ≥ 0. In clip space the view volume is −w ≤ x, y, z ≤ w; only the near
// and far planes are clipped here: the rasteriser walks the pixels of the viewport only, so a triangle that sticks
// out sideways is cut at the image border for free (what GPUs call a guard band).
const PLANES: ReadonlyArray<(p: ClipVertex['position']) => number> = [
  (p) => p[3] + p[2], // near: z ≥ −w
  (p) => p[3] - p[2], // far: z ≤ w
];

/** The point a fraction `t` of the way from `a` to `b`; clip space is still linear, so everything blends linearly. */
function lerpVertex(a: ClipVertex, b: ClipVertex, t: number): ClipVertex {
  const mix = (x: number, y: number) => x + (y - x) * t;
  return {
    position: [
      mix(a.position[0], b.position[0]),
      mix(a.position[1], b.position[1]),
      mix(a.position[2], b.position[2]),
      mix(a.position[3], b.position[3]),
    ],
    varyings: a.varyings.map((v, i) => mix(v, b.varyings[i] as number)),
  };
}

/**
 * Cuts a triangle to the part between the near and far planes (Sutherland–Hodgman: one plane at a time, keep the
 * corners inside and add a corner where an edge crosses). Returns a convex polygon of 0, 3, 4 or 5 corners, in
 * order. Without it a corner behind the eye (w ≤ 0) would project to the wrong side of the screen.
 */
export function clipTriangle(a: ClipVertex, b: ClipVertex, c: ClipVertex): ClipVertex[] {
  let polygon = [a, b, c];
  for (const distance of PLANES) {
    // The common case first: the whole triangle is inside, nothing to cut.
    if (polygon.every((v) => distance(v.position) >= 0)) continue;
    const kept: ClipVertex[] = [];
    for (let i = 0; i < polygon.length; i++) {
      const current = polygon[i] as ClipVertex;
      const next = polygon[(i + 1) % polygon.length] as ClipVertex;
      const dc = distance(current.position);
      const dn = distance(next.position);
      if (dc >= 0) kept.push(current);
      if (dc >= 0 !== dn >= 0) kept.push(lerpVertex(current, next, dc / (dc - dn)));
    }
    polygon = kept;
    if (polygon.length < 3) return [];
  }
  return polygon;
}
