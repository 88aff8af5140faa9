import type * as THREE from 'three';

/** Float32 copy of any attribute (interleaved, normalized integers, …), read through three's accessors. */
export function readFloats(attribute: THREE.BufferAttribute | THREE.InterleavedBufferAttribute): Float32Array {
  if (isPlainFloat32(attribute)) return attribute.array.slice();
  return convertFloats(attribute);
}

/**
 * The attribute's own array when it is a plain Float32 one, else a Float32 copy: never to be written, and kept only
 * when the geometry is ours to drop (a loader's); a user's geometry must not change.
 */
export function viewFloats(attribute: THREE.BufferAttribute | THREE.InterleavedBufferAttribute): Float32Array {
  return isPlainFloat32(attribute) ? attribute.array : convertFloats(attribute);
}

function isPlainFloat32(
  attribute: THREE.BufferAttribute | THREE.InterleavedBufferAttribute,
): attribute is THREE.BufferAttribute & { array: Float32Array } {
  return (
    !('isInterleavedBufferAttribute' in attribute) &&
    !attribute.normalized &&
    attribute.array instanceof Float32Array &&
    attribute.array.length === attribute.count * attribute.itemSize
  );
}

function convertFloats(attribute: THREE.BufferAttribute | THREE.InterleavedBufferAttribute): Float32Array {
  const { count, itemSize } = attribute;
  const out = new Float32Array(count * itemSize);
  for (let i = 0; i < count; i++) {
    for (let k = 0; k < itemSize; k++) out[i * itemSize + k] = attribute.getComponent(i, k);
  }
  return out;
}

/**
 * Red, green and blue of a colour attribute of 3 or 4 components (alpha dropped), as floats: normalized integers
 * (a glTF's bytes or shorts, a PLY's uchar) become 0–1. The attribute's own array when it is plain Float32 RGB (never
 * to be written, as viewFloats), else a copy.
 */
export function rgbFloats(attribute: THREE.BufferAttribute | THREE.InterleavedBufferAttribute): Float32Array {
  if (attribute.itemSize === 3) return viewFloats(attribute);
  const out = new Float32Array(attribute.count * 3);
  for (let i = 0; i < attribute.count; i++) {
    out[3 * i] = attribute.getComponent(i, 0);
    out[3 * i + 1] = attribute.getComponent(i, 1);
    out[3 * i + 2] = attribute.getComponent(i, 2);
  }
  return out;
}

/** Whether an attribute can be read as vertex colours: 3 (RGB) or 4 (RGBA) components, one item per vertex. */
export function isColorAttribute(
  attribute: { itemSize: number; count: number } | undefined,
  vertexCount: number,
): boolean {
  return (
    attribute !== undefined && (attribute.itemSize === 3 || attribute.itemSize === 4) && attribute.count === vertexCount
  );
}
