// The size of a vertex drawn in points mode, in pixels; ignored when triangles or lines are drawn.
// Uses: uPointSize.

uniform float uPointSize;
