import { MATERIAL_PRESETS, MATERIAL_PRESET_NAMES, isMaterialPresetName, type MaterialPresetName, type PhongMaterial, type Rgb } from '../core/materialPresets';
import { parseColor, type ColorInput } from '../core/parseColor';
import { SHADING_MODELS, isShadingModel, type ShadingModel } from '../core/shadingModels';
import { DEFAULT_BACKGROUND, DEFAULT_LIGHT, DEFAULT_POINT_SIZE } from '../core/viewConstants';
import { RENDER_MODES, type RenderMode } from '../mesh/modeGeometry';
import { DEBUG_VIEW_NAMES, noDebugState, type DebugState, type DebugViews } from '../core/debugViews';
import type { ShaderPair } from '../programs/shaderSources';
import { resolveShaders } from '../programs/resolveShaders';
import { MODEL_LIST, describe, isRecord, isVector3 } from './describe';

/** Which matrix takes normals to eye space: the right one, or the model-view matrix itself (the classic mistake). */
export type NormalMatrixMode = 'inverse-transpose' | 'model-view';

/** The normal-matrix choices. */
export const NORMAL_MATRIX_MODES: readonly NormalMatrixMode[] = ['inverse-transpose', 'model-view'];

/** A material as a user may write it: coefficients as CSS colours or RGB triples in [0, 1], and a positive exponent. */
export interface MaterialInput {
  ambient: ColorInput;
  diffuse: ColorInput;
  specular: ColorInput;
  shininess: number;
}

/** A point light in world space. */
export interface LightInput {
  /** World-space position, default `[3, 4, 5]`. */
  position: readonly [number, number, number];
  /** CSS colour, default `'#ffffff'`. */
  color?: string;
}

/** The visual props as the viewports use them, each one valid (a bad value is replaced by its default). */
export interface ResolvedProps {
  models: ShadingModel[];
  material: PhongMaterial;
  /** The preset the material came from, or `'custom'`. */
  materialName: MaterialPresetName | 'custom';
  lightPosition: readonly [number, number, number];
  lightColor: Rgb;
  zoom: number;
  background: Rgb;
  mode: RenderMode;
  scale: readonly [number, number, number];
  normalMatrix: NormalMatrixMode;
  pointSize: number;
  /** Debug views of every model (all off unless asked for). */
  debug: DebugState;
  /** The user's own shaders, for the models that have them. */
  shaders: Partial<Record<ShadingModel, ShaderPair>>;
}

/** The raw props that `resolveProps` reads. */
export interface RawVisualProps {
  models?: unknown;
  material?: unknown;
  light?: unknown;
  zoom?: unknown;
  background?: unknown;
  mode?: unknown;
  scale?: unknown;
  normalMatrix?: unknown;
  pointSize?: unknown;
  debug?: unknown;
  shaders?: unknown;
}

const DEFAULT_MODELS: ShadingModel[] = [...SHADING_MODELS];

function resolveMaterial(input: unknown, errors: string[]): { material: PhongMaterial; name: MaterialPresetName | 'custom' } {
  const fallback = { material: MATERIAL_PRESETS.gold, name: 'gold' as const };
  if (input === undefined) return fallback;
  if (typeof input === 'string') {
    if (isMaterialPresetName(input)) return { material: MATERIAL_PRESETS[input], name: input };
    errors.push(`material ${describe(input)} is not a preset; use one of ${MATERIAL_PRESET_NAMES.join(', ')}, or { ambient, diffuse, specular, shininess }`);
    return fallback;
  }
  if (typeof input !== 'object' || input === null) {
    errors.push(`material must be a preset name or { ambient, diffuse, specular, shininess }, got ${describe(input)}`);
    return fallback;
  }
  const record = input as Record<string, unknown>;
  const colours: Rgb[] = [];
  for (const key of ['ambient', 'diffuse', 'specular'] as const) {
    const colour = parseColor(record[key]);
    if (!colour) {
      errors.push(`material.${key} must be a CSS colour such as '#805533' or an [r, g, b] triple in [0, 1], got ${describe(record[key])}`);
      return fallback;
    }
    colours.push(colour);
  }
  const shininess = record.shininess;
  if (typeof shininess !== 'number' || !Number.isFinite(shininess) || shininess <= 0) {
    errors.push(`material.shininess must be a positive number, got ${describe(shininess)}`);
    return fallback;
  }
  const [ambient, diffuse, specular] = colours as [Rgb, Rgb, Rgb];
  return { material: { ambient, diffuse, specular, shininess }, name: 'custom' };
}

/** `debug`: per model, booleans `normals`, `wireframe`, `light`; a bad entry is left off (that view stays off). */
function resolveDebug(input: unknown, errors: string[]): DebugState {
  const debug = noDebugState();
  if (input === undefined) return debug;
  if (!isRecord(input)) {
    errors.push(`debug must be an object such as { phong: { normals: true, wireframe: true, light: true } }, got ${describe(input)}`);
    return debug;
  }
  for (const [model, views] of Object.entries(input)) {
    if (views === undefined) continue;
    if (!isShadingModel(model)) {
      errors.push(`debug: unknown shading model ${describe(model)}; use ${MODEL_LIST}`);
      continue;
    }
    if (!isRecord(views)) {
      errors.push(`debug.${model} must be { normals?, wireframe?, light? } with true or false, got ${describe(views)}`);
      continue;
    }
    const resolved: DebugViews = { ...debug[model] };
    for (const [name, on] of Object.entries(views)) {
      if (on === undefined) continue;
      if (!(DEBUG_VIEW_NAMES as readonly string[]).includes(name)) {
        errors.push(`debug.${model}.${name} is not a debug view; use ${DEBUG_VIEW_NAMES.join(', ')}`);
      } else if (typeof on !== 'boolean') {
        errors.push(`debug.${model}.${name} must be true or false, got ${describe(on)}`);
      } else {
        resolved[name as keyof DebugViews] = on;
      }
    }
    debug[model] = resolved;
  }
  return debug;
}

/**
 * Checks the visual props and turns them into the values the shaders use. Every problem is reported as a sentence
 * that says what to write instead; the offending prop falls back to its default so the pictures stay up.
 */
export function resolveProps(props: RawVisualProps): { resolved: ResolvedProps; errors: string[] } {
  const errors: string[] = [];

  let models = DEFAULT_MODELS;
  if (props.models !== undefined) {
    if (!Array.isArray(props.models) || props.models.length === 0) {
      errors.push(`models must be a non-empty array of ${SHADING_MODELS.join(', ')}, got ${describe(props.models)}`);
    } else {
      const unknown = props.models.filter((m) => !isShadingModel(m));
      if (unknown.length > 0) {
        errors.push(`models: unknown shading model ${unknown.map(describe).join(', ')}; use ${SHADING_MODELS.map((m) => `'${m}'`).join(', ')}`);
      }
      const known = props.models.filter(isShadingModel);
      if (known.length > 0) models = known;
    }
  }

  const { material, name: materialName } = resolveMaterial(props.material, errors);

  let lightPosition: readonly [number, number, number] = DEFAULT_LIGHT.position;
  let lightColor = parseColor(DEFAULT_LIGHT.color) as Rgb;
  if (props.light !== undefined) {
    const light = props.light as Partial<Record<'position' | 'color', unknown>> | null;
    if (typeof light !== 'object' || light === null) {
      errors.push(`light must be { position: [x, y, z], color? }, got ${describe(props.light)}`);
    } else {
      if (light.position !== undefined) {
        if (isVector3(light.position)) lightPosition = light.position;
        else errors.push(`light.position must be three finite numbers [x, y, z], got ${describe(light.position)}`);
      }
      if (light.color !== undefined) {
        const colour = parseColor(light.color);
        if (colour) lightColor = colour;
        else errors.push(`light.color must be a CSS colour such as '#ffffff', got ${describe(light.color)}`);
      }
    }
  }

  let zoom = 1;
  if (props.zoom !== undefined) {
    if (typeof props.zoom === 'number' && Number.isFinite(props.zoom) && props.zoom > 0) zoom = props.zoom;
    else errors.push(`zoom must be a positive number (1 = default, 2 = twice as large), got ${describe(props.zoom)}`);
  }

  let background = parseColor(DEFAULT_BACKGROUND) as Rgb;
  if (props.background !== undefined) {
    const colour = parseColor(props.background);
    if (colour) background = colour;
    else errors.push(`background must be a CSS colour such as '#262626', got ${describe(props.background)}`);
  }

  let mode: RenderMode = 'triangles';
  if (props.mode !== undefined) {
    if ((RENDER_MODES as readonly unknown[]).includes(props.mode)) mode = props.mode as RenderMode;
    else errors.push(`mode must be one of ${RENDER_MODES.map((m) => `'${m}'`).join(', ')}, got ${describe(props.mode)}`);
  }

  let scale: readonly [number, number, number] = [1, 1, 1];
  if (props.scale !== undefined) {
    if (isVector3(props.scale) && props.scale.every((s) => s > 0)) scale = props.scale;
    else errors.push(`scale must be three positive numbers [sx, sy, sz], got ${describe(props.scale)}`);
  }

  let normalMatrix: NormalMatrixMode = 'inverse-transpose';
  if (props.normalMatrix !== undefined) {
    if ((NORMAL_MATRIX_MODES as readonly unknown[]).includes(props.normalMatrix)) normalMatrix = props.normalMatrix as NormalMatrixMode;
    else errors.push(`normalMatrix must be 'inverse-transpose' or 'model-view', got ${describe(props.normalMatrix)}`);
  }

  let pointSize = DEFAULT_POINT_SIZE;
  if (props.pointSize !== undefined) {
    if (typeof props.pointSize === 'number' && Number.isFinite(props.pointSize) && props.pointSize > 0) pointSize = props.pointSize;
    else errors.push(`pointSize must be a positive number of pixels, got ${describe(props.pointSize)}`);
  }

  const debug = resolveDebug(props.debug, errors);
  const shaders = resolveShaders(props.shaders, errors);

  return {
    resolved: { models, material, materialName, lightPosition, lightColor, zoom, background, mode, scale, normalMatrix, pointSize, debug, shaders },
    errors,
  };
}
