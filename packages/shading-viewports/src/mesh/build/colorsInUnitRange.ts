import { MeshError } from '../MeshError';

// Three-free, so the course-JSON worker's byte reader can use it too.

/**
 * Vertex colours that people write (course JSON's `vertexColors`, OBJ's `v x y z r g b`) as float RGB from 0 to 1:
 * `components` numbers per vertex (3: RGB, 4: RGBA, whose alpha is dropped), already known to be finite. Numbers all
 * from 0 to 1 are taken as they are (also a file of only 0s and 1s); when one is above 1 and every number is a whole
 * number from 0 to 255, they are bytes and are divided by 255; anything else is MESH_PARSE with a sentence naming the
 * first number that fits neither reading. `name` says in messages which number `values[i]` is.
 */
export function colorsInUnitRange(
  values: Float32Array,
  components: 3 | 4,
  label: string,
  name: (i: number) => string,
): Float32Array {
  let min = Infinity;
  let max = -Infinity;
  for (let i = 0; i < values.length; i++) {
    const v = values[i] as number;
    if (v < min) min = v;
    if (v > max) max = v;
  }
  if (min < 0) {
    const i = values.findIndex((v) => v < 0);
    throw new MeshError(
      'MESH_PARSE',
      `${label}: ${name(i)} is ${values[i]}; a colour's red, green and blue are from 0 to 1 (or whole numbers from 0 to 255), never negative.`,
    );
  }
  const bytes = max > 1;
  if (bytes) {
    const i = values.findIndex((v) => v > 255 || !Number.isInteger(v));
    if (i !== -1) {
      throw new MeshError(
        'MESH_PARSE',
        `${label}: ${name(i)} is ${values[i]}, but other colour numbers are above 1 (up to ${max}): give every colour as numbers from 0 to 1, or every colour as whole numbers from 0 to 255.`,
      );
    }
  }
  if (components === 3 && !bytes) return values;
  const count = values.length / components;
  const rgb = new Float32Array(count * 3);
  const divisor = bytes ? 255 : 1;
  for (let v = 0; v < count; v++) {
    rgb[3 * v] = (values[components * v] as number) / divisor;
    rgb[3 * v + 1] = (values[components * v + 1] as number) / divisor;
    rgb[3 * v + 2] = (values[components * v + 2] as number) / divisor;
  }
  return rgb;
}
