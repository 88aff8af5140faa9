// A LabState read back from untrusted JSON (a share link), field by field: each part is checked and copied, a missing
// optional part is taken from DEFAULT_LAB_STATE, and unknown keys are dropped. The scene's light, material, zoom and
// rotation go through the component's own validation (resolveProps), the bindings through the CLI's.
import { checkBindings as checkBindingsInput } from '../../../grading/checkBindings';
import { isShadingModel, type ShadingModel } from '../../../models/shadingModels';
import { MODEL_LIST, describe, isRecord, isVector3 } from '../../../props/describe';
import { resolveProps } from '../../../props/resolveProps';
import type { ShaderBindings } from '../../../props/bindingVocabulary';
import { DEFAULT_LAB_STATE, firstTab } from '../../state/defaultLabState';
import type { LabConvention, LabScene, LabSources, LabState } from '../../state/LabState';

/** A part of a LabState that is not what the lab writes: `problem` is a clause such as `zoom must be …, got -1`. */
export class LabStateProblem extends Error {
  override readonly name = 'LabStateProblem';
}

const fail = (where: string, must: string, got: unknown): never => {
  throw new LabStateProblem(`${where} must be ${must}, got ${describe(got)}`);
};

const finite = (value: unknown): value is number => typeof value === 'number' && Number.isFinite(value);
const positive = (value: unknown): value is number => finite(value) && value > 0;

function checkModels(input: unknown): ShadingModel[] {
  if (input === undefined) return [...DEFAULT_LAB_STATE.models];
  if (!Array.isArray(input) || input.length === 0) return fail('models', `a non-empty list of ${MODEL_LIST}`, input);
  input.forEach((model, i) => {
    if (!isShadingModel(model)) fail(`models[${i}]`, `one of ${MODEL_LIST}`, model);
    if (input.indexOf(model) !== i) fail(`models[${i}]`, 'a model not listed before it', model);
  });
  return [...(input as ShadingModel[])];
}

function checkSources(input: unknown): Partial<Record<ShadingModel, LabSources>> {
  if (input === undefined) return {};
  if (!isRecord(input)) return fail('sources', 'an object of model → { vertexShader, fragmentShader }', input);
  const sources: Partial<Record<ShadingModel, LabSources>> = {};
  for (const [model, pair] of Object.entries(input)) {
    if (!isShadingModel(model)) fail('a model of sources', `one of ${MODEL_LIST}`, model);
    if (!isRecord(pair)) return fail(`sources.${model}`, '{ vertexShader, fragmentShader }', pair);
    const { vertexShader, fragmentShader } = pair;
    if (typeof vertexShader !== 'string') fail(`sources.${model}.vertexShader`, 'a string of GLSL', vertexShader);
    if (typeof fragmentShader !== 'string') fail(`sources.${model}.fragmentShader`, 'a string of GLSL', fragmentShader);
    sources[model as ShadingModel] = { vertexShader: vertexShader as string, fragmentShader: fragmentShader as string };
  }
  return sources;
}

function checkBindings(input: unknown): ShaderBindings {
  // The check's own sentence ("bindings.uniforms.x is …; use …"): a share link is no file to name in front of it.
  const { bindings, problems } = checkBindingsInput(null, input);
  if (!bindings) throw new LabStateProblem(problems.map((p) => p.message).join('; '));
  return structuredClone(bindings) as ShaderBindings;
}

function checkScene(input: unknown): LabScene {
  const scene = structuredClone(DEFAULT_LAB_STATE.scene) as LabScene;
  if (input === undefined) return scene;
  if (!isRecord(input))
    return fail('scene', 'an object such as { mesh, light, material, zoom, rotation, width, height }', input);
  const { mesh, light, material, zoom, rotation, width, height } = input;
  if (mesh !== undefined)
    scene.mesh =
      typeof mesh === 'string' && mesh !== '' ? mesh : fail('scene.mesh', 'a built-in mesh name or a URL', mesh);
  if (light !== undefined) {
    if (!isRecord(light) || !isVector3(light.position))
      return fail('scene.light', '{ position: [x, y, z], color }', light);
    if (light.color !== undefined && typeof light.color !== 'string')
      fail('scene.light.color', 'a CSS colour', light.color);
    scene.light = { position: [...light.position], color: (light.color as string | undefined) ?? scene.light.color };
  }
  if (typeof material === 'string') scene.material = material;
  else if (material !== undefined) {
    const ok =
      isRecord(material) &&
      ['ambient', 'diffuse', 'specular'].every((key) => typeof material[key] === 'string') &&
      finite(material.shininess);
    if (!ok)
      fail('scene.material', 'a preset name or { ambient, diffuse, specular, shininess } with CSS colours', material);
    const { ambient, diffuse, specular, shininess } = material as Record<string, unknown>;
    scene.material = {
      ambient: ambient as string,
      diffuse: diffuse as string,
      specular: specular as string,
      shininess: shininess as number,
    };
  }
  if (zoom !== undefined) scene.zoom = positive(zoom) ? zoom : fail('scene.zoom', 'a positive number', zoom);
  if (rotation !== undefined) {
    const ok = Array.isArray(rotation) && rotation.length === 4 && rotation.every(finite);
    scene.rotation = ok
      ? ([...rotation] as LabScene['rotation'])
      : fail('scene.rotation', 'a quaternion [x, y, z, w]', rotation);
  }
  if (width !== undefined)
    scene.width = positive(width) ? width : fail('scene.width', 'a positive number of CSS pixels', width);
  if (height !== undefined)
    scene.height = positive(height) ? height : fail('scene.height', 'a positive number of CSS pixels', height);
  const { mode } = input;
  if (mode === 'colors') scene.mode = 'colors';
  else if (mode !== undefined && mode !== 'triangles') fail('scene.mode', "'triangles' or 'colors'", mode);
  const { errors } = resolveProps({
    light: scene.light,
    material: scene.material,
    zoom: scene.zoom,
    rotation: scene.rotation,
  });
  if (errors.length > 0) throw new LabStateProblem(`scene.${errors[0] as string}`);
  return scene;
}

/**
 * The LabState that `input` (parsed JSON) describes, checked and copied field by field, its missing parts filled from
 * DEFAULT_LAB_STATE; throws a LabStateProblem naming the first part that is wrong. `version` is the caller's to check.
 */
export function checkLabState(input: unknown): LabState {
  if (!isRecord(input)) return fail('content', "an object of the lab's state", input);
  const { tab, configUrl, sceneIndex, convention } = input;
  const models = checkModels(input.models);
  if (convention !== undefined && convention !== 'course' && convention !== 'three')
    fail('convention', "'course' or 'three'", convention);
  if (tab !== undefined && typeof tab !== 'string') fail('tab', 'a string such as "phong.fragment"', tab);
  if (configUrl !== undefined && configUrl !== null && typeof configUrl !== 'string')
    fail('configUrl', 'a URL or null', configUrl);
  if (sceneIndex !== undefined && !(Number.isInteger(sceneIndex) && (sceneIndex as number) >= 0))
    fail('sceneIndex', 'a whole number of 0 or more', sceneIndex);
  return {
    version: 1,
    models,
    sources: checkSources(input.sources),
    bindings: checkBindings(input.bindings),
    convention: (convention as LabConvention | undefined) ?? DEFAULT_LAB_STATE.convention,
    scene: checkScene(input.scene),
    tab: (tab as string | undefined) ?? firstTab(models),
    configUrl: (configUrl as string | null | undefined) ?? null,
    sceneIndex: (sceneIndex as number | undefined) ?? 0,
  };
}
