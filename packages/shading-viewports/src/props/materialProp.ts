import {
  MATERIAL_PRESETS,
  MATERIAL_PRESET_NAMES,
  isMaterialPresetName,
  type MaterialPresetName,
  type PhongMaterial,
  type Rgb,
} from '../core/materialPresets';
import { parseColor, toHex, type ColorInput } from '../core/parseColor';
import { describe } from './describe';
import { numberText, readNumber } from './propKinds';
import type { PanelInput, PropSpec } from './PropSpec';

/** A material as a user may write it: coefficients as CSS colours or RGB triples in [0, 1], and a positive exponent. */
export interface MaterialInput {
  ambient: ColorInput;
  diffuse: ColorInput;
  specular: ColorInput;
  shininess: number;
}

/** A resolved material: the coefficients the shaders use, and the preset they came from (or `'custom'`). */
export type NamedMaterial = PhongMaterial & { readonly name: MaterialPresetName | 'custom' };

const COLOURS = ['ambient', 'diffuse', 'specular'] as const;
type ColourKey = (typeof COLOURS)[number];

function named(name: MaterialPresetName): NamedMaterial {
  return { ...MATERIAL_PRESETS[name], name };
}

const GOLD = named('gold');

function resolveMaterial(input: unknown, problems: string[]): NamedMaterial {
  if (typeof input === 'string') {
    if (isMaterialPresetName(input)) return named(input);
    problems.push(
      `material ${describe(input)} is not a preset; use one of ${MATERIAL_PRESET_NAMES.join(', ')}, or { ambient, diffuse, specular, shininess }`,
    );
    return GOLD;
  }
  if (typeof input !== 'object' || input === null) {
    problems.push(
      `material must be a preset name or { ambient, diffuse, specular, shininess }, got ${describe(input)}`,
    );
    return GOLD;
  }
  const record = input as Record<string, unknown>;
  const colours: Rgb[] = [];
  for (const key of COLOURS) {
    const colour = parseColor(record[key]);
    if (!colour) {
      problems.push(
        `material.${key} must be a CSS colour such as '#805533' or an [r, g, b] triple in [0, 1], got ${describe(record[key])}`,
      );
      return GOLD;
    }
    colours.push(colour);
  }
  const shininess = record.shininess;
  if (typeof shininess !== 'number' || !Number.isFinite(shininess) || shininess <= 0) {
    problems.push(`material.shininess must be a positive number, got ${describe(shininess)}`);
    return GOLD;
  }
  const [ambient, diffuse, specular] = colours as [Rgb, Rgb, Rgb];
  return { ambient, diffuse, specular, shininess, name: 'custom' };
}

function sameMaterial(a: NamedMaterial, b: NamedMaterial): boolean {
  return (
    a.name === b.name && a.shininess === b.shininess && COLOURS.every((key) => a[key].every((c, i) => c === b[key][i]))
  );
}

/** A colour input: a colour picked in the panel is exact to 1/255, so one that rounds to the same keeps the exact value. */
function colourInput(key: ColourKey): PanelInput<NamedMaterial> {
  return {
    key,
    label: key,
    read: (material) => toHex(material[key]),
    write: (material, input) => {
      const colour = parseColor(input);
      if (!colour || toHex(material[key]) === toHex(colour)) return undefined;
      return { ...material, [key]: colour, name: 'custom' };
    },
  };
}

/**
 * `material`: a preset name or `{ ambient, diffuse, specular, shininess }`. As attributes, a preset with any of its
 * coefficients overridden: `material="bronze" shininess="10"`.
 */
export const materialProp: PropSpec<MaterialPresetName | MaterialInput, NamedMaterial> = {
  default: GOLD,
  resolve: resolveMaterial,
  equal: sameMaterial,
  attribute: {
    names: ['material', ...COLOURS, 'shininess'],
    read(get, problems) {
      const name = get('material');
      const shininess = readNumber(get, 'shininess', problems);
      const overrides = COLOURS.filter((key) => get(key) !== undefined);
      if (overrides.length === 0 && shininess === undefined) return name as MaterialPresetName | undefined;
      if (name !== undefined && !isMaterialPresetName(name))
        problems.push(`material="${name}" is not a preset; using gold under your colours`);
      const base = name !== undefined && isMaterialPresetName(name) ? MATERIAL_PRESETS[name] : MATERIAL_PRESETS.gold;
      const colour = (key: ColourKey): ColorInput => {
        const text = get(key);
        if (text === undefined) return base[key];
        if (parseColor(text)) return text;
        problems.push(`${key}="${text}" is not a CSS colour such as "#805533"`);
        return base[key];
      };
      return {
        ambient: colour('ambient'),
        diffuse: colour('diffuse'),
        specular: colour('specular'),
        shininess: shininess ?? base.shininess,
      };
    },
    write(material) {
      if (material.name !== 'custom') return material.name === 'gold' ? [] : [['material', material.name]];
      // A preset changed in the panel (its shininess, say) keeps the preset's exact colours: write the preset and only
      // the colours that differ. Hex colours are exact to 1/255, so one picked in the panel (or a hex prop) reads back
      // the same. The shininess is always written: it makes the material custom when read.
      const shared = (name: MaterialPresetName) =>
        COLOURS.filter((key) => MATERIAL_PRESETS[name][key].every((c, i) => c === material[key][i])).length;
      const base = MATERIAL_PRESET_NAMES.reduce<MaterialPresetName | null>(
        (best, name) => (shared(name) > (best ? shared(best) : 0) ? name : best),
        null,
      );
      const baseColours = base ? MATERIAL_PRESETS[base] : null;
      const out: [string, string][] = base && base !== 'gold' ? [['material', base]] : [];
      for (const key of COLOURS) {
        const same = baseColours !== null && baseColours[key].every((c, i) => c === material[key][i]);
        if (!same) out.push([key, toHex(material[key])]);
      }
      out.push(['shininess', numberText(material.shininess)]);
      return out;
    },
  },
  uniforms: [
    {
      name: 'uAmbient',
      type: 'vec3',
      value: (material) => material.ambient,
      meaning: '`ka`',
      inputs: ['ambient', 'material'],
    },
    {
      name: 'uDiffuse',
      type: 'vec3',
      value: (material) => material.diffuse,
      meaning: '`kd`',
      inputs: ['diffuse', 'material'],
    },
    {
      name: 'uSpecular',
      type: 'vec3',
      value: (material) => material.specular,
      meaning: '`ks`',
      inputs: ['specular', 'material'],
    },
    {
      name: 'uShininess',
      type: 'float',
      value: (material) => material.shininess,
      meaning: 'specular exponent',
      inputs: ['shininess', 'material'],
    },
  ],
  panel: [
    {
      key: 'material',
      label: 'material',
      settings: { options: [...MATERIAL_PRESET_NAMES, 'custom'] },
      read: (material) => material.name,
      write: (_material, input) => (isMaterialPresetName(input) ? named(input) : undefined),
    },
    ...COLOURS.map(colourInput),
    {
      key: 'shininess',
      label: 'shininess',
      settings: { min: 1, max: 256, step: 0.1 },
      read: (material) => material.shininess,
      write: (material, input) =>
        input === material.shininess ? undefined : { ...material, shininess: input as number, name: 'custom' },
    },
  ],
};
