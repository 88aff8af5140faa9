/** What a scene that is not judged had: the pixels compared and needed, and the picture's size in pixels. */
export interface TooFewPixels {
  compared: number;
  needed: number;
  width: number;
  height: number;
}

/**
 * Why a scene is not judged, in a student's words: too few of its pixels can be compared with the reference (its
 * mask keeps fewer than the tolerances' `minComparedFraction`), which says nothing about the shader. With
 * `sameTriangle` (flat shading) the pixels left out lie on or next to an edge between two triangles, so a fine mesh
 * drawn small keeps almost none; otherwise the mesh covers too little of the picture away from its outline.
 */
export function notJudgedReason({ compared, needed, width, height }: TooFewPixels, sameTriangle: boolean): string {
  const why = sameTriangle
    ? `at ${width} × ${height} pixels this mesh's triangles are so small that almost every pixel touches an edge between two of them, where flat shading cannot be compared`
    : `at ${width} × ${height} pixels the mesh covers too little of the picture away from its outline`;
  return `not judged here: only ${compared} of the ${width * height} pixels could be compared with the reference (${needed} are needed), because ${why}. This says nothing about your shader and costs no points; a larger picture of this scene would be judged.`;
}
