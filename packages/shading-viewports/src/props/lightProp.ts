import type { Rgb } from '../core/materialPresets';
import { parseColor, toHex } from '../core/parseColor';
import { describe, isVector3 } from './describe';
import { axisInputs, numberText, readNumbers, sameTriple, type Triple } from './propKinds';
import type { PropSpec } from './PropSpec';

/** A point light in world space. */
export interface LightInput {
  /** World-space position, default `[3, 4, 5]`. */
  position: Triple;
  /** CSS colour, default `'#ffffff'`. */
  color?: string;
}

/** A resolved light: world-space position and an RGB colour. */
export interface ResolvedLight {
  readonly position: Triple;
  readonly color: Rgb;
}

const DEFAULT_LIGHT: ResolvedLight = { position: [3, 4, 5], color: [1, 1, 1] };

/** `light`: `{ position: [x, y, z], color? }` in world space; as attributes `light="3,4,5" light-color="#ffffff"`. */
export const lightProp: PropSpec<LightInput, ResolvedLight> = {
  default: DEFAULT_LIGHT,
  resolve(input, problems) {
    if (typeof input !== 'object' || input === null) {
      problems.push(`light must be { position: [x, y, z], color? }, got ${describe(input)}`);
      return DEFAULT_LIGHT;
    }
    const light = input as Partial<Record<'position' | 'color', unknown>>;
    let { position, color } = DEFAULT_LIGHT;
    if (light.position !== undefined) {
      if (isVector3(light.position)) position = [light.position[0], light.position[1], light.position[2]];
      else problems.push(`light.position must be three finite numbers [x, y, z], got ${describe(light.position)}`);
    }
    if (light.color !== undefined) {
      const colour = parseColor(light.color);
      if (colour) color = colour;
      else problems.push(`light.color must be a CSS colour such as '#ffffff', got ${describe(light.color)}`);
    }
    return { position, color };
  },
  equal: (a, b) => sameTriple(a.position, b.position) && toHex(a.color) === toHex(b.color),
  attribute: {
    names: ['light', 'light-color'],
    read(get, problems) {
      const position = readNumbers(get, 'light', 3, '3,4,5', problems) as Triple | undefined;
      const color = get('light-color');
      if (!position && color === undefined) return undefined;
      return { position: position ?? DEFAULT_LIGHT.position, ...(color !== undefined && { color }) };
    },
    write(light) {
      const out: [string, string][] = [];
      if (!sameTriple(light.position, DEFAULT_LIGHT.position))
        out.push(['light', light.position.map(numberText).join(',')]);
      if (toHex(light.color) !== toHex(DEFAULT_LIGHT.color)) out.push(['light-color', toHex(light.color)]);
      return out;
    },
  },
  uniforms: [
    {
      name: 'uLightPosition',
      type: 'vec3',
      value: (light) => light.position,
      meaning: 'point light position, world space',
      inputs: ['lightX', 'lightY', 'lightZ'],
      eyeBinding: 'lightPositionEye',
    },
    {
      name: 'uLightColor',
      type: 'vec3',
      value: (light) => light.color,
      meaning: 'light colour `lc`',
      inputs: ['lightColor'],
    },
  ],
  panel: [
    ...axisInputs<ResolvedLight>(
      { key: 'light', label: 'light', min: -20, max: 20, step: 0.1 },
      (light) => light.position,
      (light, position) => ({ ...light, position }),
    ),
    {
      key: 'lightColor',
      label: 'light color',
      read: (light) => toHex(light.color),
      write: (light, input) => {
        const colour = parseColor(input);
        return colour && toHex(colour) !== toHex(light.color) ? { ...light, color: colour } : undefined;
      },
    },
  ],
};
