import type { ShadingViewportsProps } from '../ShadingViewports';
import { isMaterialPresetName, MATERIAL_PRESETS, type MaterialPresetName } from '../core/materialPresets';
import { parseColor } from '../core/parseColor';

/** The attributes `<shading-viewports>` reads, kebab-case, mirroring the props. */
export const ELEMENT_ATTRIBUTES = [
  'mesh',
  'models',
  'light',
  'light-color',
  'material',
  'ambient',
  'diffuse',
  'specular',
  'shininess',
  'zoom',
  'linked',
  'controls',
  'background',
  'mode',
  'point-size',
  'scale',
  'normal-matrix',
  'format',
  'crease-angle',
  'recompute-normals',
  'max-triangles',
  'antialias',
] as const;

/** The props an element's attributes give, and a sentence for each attribute that could not be read. */
export interface AttributeProps {
  props: Partial<ShadingViewportsProps>;
  problems: string[];
}

/**
 * Reads the attributes as a page author writes them: `light="3,4,5"`, `models="flat,phong"`, `controls="false"`,
 * `shininess="20"`. A value that cannot be read is reported and left out, so the prop keeps its default; values that
 * read fine but are invalid (an unknown model, say) are left to the component, which says so in the same box.
 */
export function attributesToProps(read: (name: string) => string | null): AttributeProps {
  const props: Partial<ShadingViewportsProps> = {};
  const problems: string[] = [];
  const text = (name: string) => {
    const value = read(name);
    return value === null ? undefined : value.trim();
  };
  const number = (name: string): number | undefined => {
    const value = text(name);
    if (value === undefined) return undefined;
    const parsed = value === '' ? Number.NaN : Number(value);
    if (Number.isFinite(parsed)) return parsed;
    problems.push(`${name}="${value}" is not a number`);
    return undefined;
  };
  const triple = (name: string, example: string): [number, number, number] | undefined => {
    const value = text(name);
    if (value === undefined) return undefined;
    const parts = value.split(/[\s,]+/).filter(Boolean).map(Number);
    if (parts.length === 3 && parts.every(Number.isFinite)) return parts as [number, number, number];
    problems.push(`${name}="${value}" must be three numbers such as "${example}"`);
    return undefined;
  };
  // Boolean attributes: present means true, unless written "false".
  const flag = (name: string): boolean | undefined => {
    const value = text(name);
    if (value === undefined) return undefined;
    return value.toLowerCase() !== 'false';
  };

  const mesh = text('mesh');
  if (mesh !== undefined && mesh !== '') props.mesh = mesh;
  const models = text('models');
  if (models !== undefined) props.models = models.split(/[\s,]+/).filter(Boolean) as ShadingViewportsProps['models'];

  const position = triple('light', '3,4,5');
  const lightColor = text('light-color');
  if (position || lightColor !== undefined) {
    props.light = { position: position ?? [3, 4, 5], ...(lightColor !== undefined ? { color: lightColor } : {}) };
  }

  // A preset, possibly with some coefficients overridden: material="bronze" shininess="10".
  const materialName = text('material');
  const overrides = { ambient: text('ambient'), diffuse: text('diffuse'), specular: text('specular') };
  const shininess = number('shininess');
  const hasOverride = Object.values(overrides).some((v) => v !== undefined) || shininess !== undefined;
  if (!hasOverride) {
    if (materialName !== undefined) props.material = materialName as MaterialPresetName;
  } else {
    const base = materialName !== undefined && isMaterialPresetName(materialName) ? MATERIAL_PRESETS[materialName] : MATERIAL_PRESETS.gold;
    if (materialName !== undefined && !isMaterialPresetName(materialName)) problems.push(`material="${materialName}" is not a preset; using gold under your colours`);
    const colour = (key: 'ambient' | 'diffuse' | 'specular') => {
      const value = overrides[key];
      if (value === undefined) return base[key];
      if (parseColor(value)) return value;
      problems.push(`${key}="${value}" is not a CSS colour such as "#805533"`);
      return base[key];
    };
    props.material = { ambient: colour('ambient'), diffuse: colour('diffuse'), specular: colour('specular'), shininess: shininess ?? base.shininess };
  }

  const zoom = number('zoom');
  if (zoom !== undefined) props.zoom = zoom;
  const linked = flag('linked');
  if (linked !== undefined) props.linked = linked;
  const controls = flag('controls');
  if (controls !== undefined) props.controls = controls;
  const antialias = flag('antialias');
  if (antialias !== undefined) props.antialias = antialias;
  const recompute = flag('recompute-normals');
  if (recompute !== undefined) props.recomputeNormals = recompute;
  const background = text('background');
  if (background !== undefined) props.background = background;
  const mode = text('mode');
  if (mode !== undefined) props.mode = mode as ShadingViewportsProps['mode'];
  const pointSize = number('point-size');
  if (pointSize !== undefined) props.pointSize = pointSize;
  const scale = triple('scale', '1.5,0.5,1');
  if (scale) props.scale = scale;
  const normalMatrix = text('normal-matrix');
  if (normalMatrix !== undefined) props.normalMatrix = normalMatrix as ShadingViewportsProps['normalMatrix'];
  const format = text('format');
  if (format !== undefined) props.format = format as ShadingViewportsProps['format'];
  const crease = number('crease-angle');
  if (crease !== undefined) props.creaseAngle = crease;
  const maxTriangles = number('max-triangles');
  if (maxTriangles !== undefined) props.maxTriangles = maxTriangles;
  return { props, problems };
}
