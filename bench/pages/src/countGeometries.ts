// Counts CPU geometries through three's prototypes, which the package shares with the page (three is a peer and
// the bundle holds one copy): geometries that received a position attribute, and distinct geometries drawn.
import { BufferGeometry, Object3D } from 'three';

/** Geometry counts since the last `resetGeometryCounts`. */
export interface GeometryCounters {
  /** Geometries given a `position` attribute (each new geometry, including temporary copies). */
  created: number;
  /** The same, counting only those with at least 1000 vertices (the benchmark meshes, not helpers). */
  createdLarge: number;
  /** Distinct geometries drawn by any canvas. */
  rendered: number;
}

let created = 0;
let createdLarge = 0;
let rendered = new Set<BufferGeometry>();

const setAttribute = BufferGeometry.prototype.setAttribute;
BufferGeometry.prototype.setAttribute = function (this: BufferGeometry, name, attribute) {
  if (name === 'position' && !this.hasAttribute('position')) {
    created++;
    if (attribute.count >= 1000) createdLarge++;
  }
  return setAttribute.call(this, name, attribute);
} as typeof setAttribute;

const onBeforeRender = Object3D.prototype.onBeforeRender;
Object3D.prototype.onBeforeRender = function (this: Object3D, ...args: Parameters<Object3D['onBeforeRender']>) {
  const geometry = args[3] as unknown as BufferGeometry | undefined;
  if (geometry && geometry.isBufferGeometry) rendered.add(geometry);
  return onBeforeRender.apply(this, args);
};

/** The counts so far. */
export function geometryCounters(): GeometryCounters {
  return { created, createdLarge, rendered: rendered.size };
}

/** Starts counting from zero. */
export function resetGeometryCounts(): void {
  created = 0;
  createdLarge = 0;
  rendered = new Set();
}
