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

function isPlainFloat32(attribute: THREE.BufferAttribute | THREE.InterleavedBufferAttribute): attribute is THREE.BufferAttribute & { array: Float32Array } {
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
