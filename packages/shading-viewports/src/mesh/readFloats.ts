import type * as THREE from 'three';

/** Float32 copy of any attribute (interleaved, normalized integers, …), read through three's accessors. */
export function readFloats(attribute: THREE.BufferAttribute | THREE.InterleavedBufferAttribute): Float32Array {
  const { count, itemSize } = attribute;
  if (!('isInterleavedBufferAttribute' in attribute) && !attribute.normalized && attribute.array instanceof Float32Array && attribute.array.length === count * itemSize) {
    return attribute.array.slice();
  }
  const out = new Float32Array(count * itemSize);
  for (let i = 0; i < count; i++) {
    for (let k = 0; k < itemSize; k++) out[i * itemSize + k] = attribute.getComponent(i, k);
  }
  return out;
}
