// The class of one-change programs the mistake catalogue does not list, as reference shaders written here from the
// GLSL of tests/fixtures/unlisted-mistakes (not from src/diagnosis/, so the variants the diagnosis draws are not the
// variants it is tested on), and the seeded random scenes they are diagnosed in. Not a test file.
import { readFileSync } from 'node:fs';
import type { BufferGeometry } from 'three';
import { CAMERA } from '../../packages/shading-viewports/src/core/viewConstants';
import type { Vec3 } from '../../packages/shading-viewports/src/core/lightingEquation';
import {
  MATERIAL_PRESET_NAMES,
  type PhongMaterial,
  type Rgb,
} from '../../packages/shading-viewports/src/core/materialPresets';
import { loadMesh } from '../../packages/shading-viewports/src/mesh/loadMesh';
import type { ReferenceShader, ReferenceUniforms } from '../../packages/shading-viewports/src/models/ReferenceShader';
import type { ShadingModel } from '../../packages/shading-viewports/src/models/shadingModels';
import type { ReferenceOptions } from '../../packages/shading-viewports/src/reference/referenceTypes';

/** One change (or two) to a correct program, each a line of own-es300's GLSL. */
export interface Change {
  /** `vec3 L = lightEye - vPosEye;` (not normalised). */
  lightUnnormalised?: boolean;
  /** `vec3 N = -normalize(vNormalEye);` */
  normalFlipped?: boolean;
  /** `pow(…, uShininess * k)`: 0.5 for the exponent halved. */
  exponentScale?: number;
  /** Diffuse and specular divided by d², d the distance to the light. */
  attenuation?: boolean;
  /** `uKs` in place of `uKd` in the diffuse term. */
  diffuseWithSpecular?: boolean;
  /** `vec3 V = normalize(vPosEye);` */
  viewFlipped?: boolean;
  /** `vec3 V = normalize(-vPosWorld);` the world-space position as if it were the eye-space one. */
  viewFromWorld?: boolean;
  /** The flat program lit by the interpolated vertex normal, not the face's. */
  interpolatedNormalInFlat?: boolean;
  /** `normalize(reflect(L, N))` (a catalogued mistake, for two at once). */
  reflectFlipped?: boolean;
  /** `vec3 color = uLightColor * …` without `uKa +` (a catalogued mistake, for two at once). */
  noAmbient?: boolean;
}

/** What a submission of the class should get, as tests/fixtures/unlisted-mistakes/expected.json says. */
export interface Expected {
  /** The change in words. */
  change: string;
  /** The catalogue entries a diagnosis may name: one that draws exactly this picture, or a mistake the change makes; empty: none. */
  mayName: string[];
}

/** The class's changes, by submission name (the folders of tests/fixtures/unlisted-mistakes). */
export const CHANGES: Record<string, Change> = {
  'flat-interpolated-normal': { interpolatedNormalInFlat: true },
  'light-not-normalised': { lightUnnormalised: true },
  'normal-flipped': { normalFlipped: true },
  'exponent-halved': { exponentScale: 0.5 },
  'exponent-doubled': { exponentScale: 2 },
  'attenuation-inverse-square': { attenuation: true },
  'diffuse-with-specular-colour': { diffuseWithSpecular: true },
  'view-flipped': { viewFlipped: true },
  'view-from-world-position': { viewFromWorld: true },
  'light-not-normalised-and-no-ambient': { lightUnnormalised: true, noAmbient: true },
  'normal-flipped-and-reflect-flipped': { normalFlipped: true, reflectFlipped: true },
  'reflect-flipped-and-no-ambient': { reflectFlipped: true, noAmbient: true },
};

/** expected.json of the fixture class. */
export function expectedOutcomes(): Record<string, Expected> {
  const url = new URL('../fixtures/unlisted-mistakes/expected.json', import.meta.url);
  return JSON.parse(readFileSync(url, 'utf8')) as Record<string, Expected>;
}

const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const scale = (a: Vec3, k: number): Vec3 => [a[0] * k, a[1] * k, a[2] * k];
const unit = (a: Vec3): Vec3 => {
  const length = Math.hypot(...a);
  return length > 0 ? scale(a, 1 / length) : [0, 0, 0];
};
/** GLSL's reflect(I, N) = I − 2 (N·I) N. */
const reflect = (i: Vec3, n: Vec3): Vec3 => {
  const d = 2 * dot(n, i);
  return [i[0] - d * n[0], i[1] - d * n[1], i[2] - d * n[2]];
};

/** own-es300's lighting (Phong, or Blinn-Phong with `half`) with `change` made, clamped as its last line does. */
function lighting(change: Change, half: boolean) {
  return (normal: Vec3, P: Vec3, u: ReferenceUniforms): Rgb => {
    const m: PhongMaterial = u.material;
    const N = change.normalFlipped ? scale(normal, -1) : normal;
    const toLight: Vec3 = [u.lightEye[0] - P[0], u.lightEye[1] - P[1], u.lightEye[2] - P[2]];
    const L = change.lightUnnormalised ? toLight : unit(toLight);
    const V = change.viewFlipped
      ? unit(P)
      : change.viewFromWorld
        ? unit([-P[0], -P[1], -(P[2] + CAMERA.distance)])
        : unit(scale(P, -1));
    const R = unit(change.reflectFlipped ? reflect(L, N) : scale(reflect(L, N), -1));
    const NdotL = dot(N, L);
    const base = half ? dot(N, unit([L[0] + V[0], L[1] + V[1], L[2] + V[2]])) : dot(R, V);
    const attenuation = change.attenuation ? 1 / dot(toLight, toLight) : 1;
    const specular = NdotL > 0 ? Math.pow(Math.max(base, 0), m.shininess * (change.exponentScale ?? 1)) : 0;
    const kd = change.diffuseWithSpecular ? m.specular : m.diffuse;
    const channel = (i: 0 | 1 | 2) =>
      Math.min(
        1,
        Math.max(
          0,
          (change.noAmbient ? 0 : m.ambient[i]) +
            attenuation * u.lightColor[i] * (kd[i] * Math.max(NdotL, 0) + m.specular[i] * specular),
        ),
      );
    return [channel(0), channel(1), channel(2)];
  };
}

const at = (v: Float64Array, o: number): Vec3 => [v[o] as number, v[o + 1] as number, v[o + 2] as number];

/** The reference shader of `model` with `change` made: flat per face, Gouraud per vertex, (Blinn-)Phong per fragment. */
export function changedShader(model: ShadingModel, change: Change): ReferenceShader {
  const light = lighting(change, model === 'blinn-phong');
  const passBoth = (p: Vec3, n: Vec3) => [...p, ...n];
  if (model === 'flat' && !change.interpolatedNormalInFlat)
    return { usesNormals: false, vertex: (p) => [...p], fragment: (v, face, u) => light(face, at(v, 0), u) };
  if (model === 'gouraud')
    return { usesNormals: true, vertex: (p, n, u) => [...light(unit(n), p, u)], fragment: (v) => at(v, 0) };
  return { usesNormals: true, vertex: passBoth, fragment: (v, _face, u) => light(unit(at(v, 3)), at(v, 0), u) };
}

/** A seeded generator of numbers in [0, 1) (mulberry32). */
export function seeded(seed: number): () => number {
  let state = seed | 0;
  return () => {
    state = (state + 0x6d2b79f5) | 0;
    let t = Math.imul(state ^ (state >>> 15), 1 | state);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const BUILT_IN = ['sphere-low', 'sphere', 'cube', 'cylinder', 'torus', 'teapot'];
const FIXTURES = [
  'box.three.json',
  'octahedron.course.json',
  'cube-quads.obj',
  'sphere-binary.ply',
  'pyramid-ascii.ply',
];

/** The built-in meshes and the mesh fixtures, loaded. */
export async function loadMeshes(): Promise<Record<string, BufferGeometry>> {
  const meshes: Record<string, BufferGeometry> = {};
  for (const name of BUILT_IN) meshes[name] = await loadMesh(name);
  for (const name of FIXTURES) {
    const bytes = readFileSync(new URL(`../fixtures/meshes/${name}`, import.meta.url));
    meshes[name] = await loadMesh(new File([bytes], name));
  }
  return meshes;
}

/** A scene drawn at random: mesh, model, size, light (position and colour), material, rotation, sometimes a scale. */
export interface RandomScene {
  mesh: string;
  model: ShadingModel;
  options: Omit<ReferenceOptions, 'model' | 'width' | 'height'>;
  width: number;
  height: number;
}

/** `count` scenes from `seed`, the models taken in turn. */
export function randomScenes(meshes: Record<string, BufferGeometry>, seed: number, count: number): RandomScene[] {
  const random = seeded(seed);
  const pick = <T>(list: readonly T[]): T => list[Math.floor(random() * list.length)] as T;
  const channel = () => Math.round(random() * 255);
  const colour = () => `rgb(${channel()}, ${channel()}, ${channel()})`;
  const names = Object.keys(meshes);
  const models: ShadingModel[] = ['flat', 'gouraud', 'phong', 'blinn-phong'];
  return Array.from({ length: count }, (_, i) => {
    const mesh = pick(names);
    const distance = 2.5 + random() * 8;
    const theta = random() * 2 * Math.PI;
    const phi = Math.acos(2 * random() - 1);
    const q = [random() - 0.5, random() - 0.5, random() - 0.5, random() - 0.5];
    const length = Math.hypot(...q);
    const material =
      random() < 0.5
        ? pick(MATERIAL_PRESET_NAMES)
        : { ambient: colour(), diffuse: colour(), specular: colour(), shininess: 2 + Math.round(random() * 120) };
    const options: RandomScene['options'] = {
      geometry: meshes[mesh] as BufferGeometry,
      light: {
        position: [
          distance * Math.sin(phi) * Math.cos(theta),
          distance * Math.cos(phi),
          distance * Math.sin(phi) * Math.sin(theta),
        ],
        color: random() < 0.7 ? '#ffffff' : colour(),
      },
      material,
      rotation: q.map((x) => x / length) as [number, number, number, number],
      zoom: 0.8 + random() * 0.8,
    };
    if (random() < 0.3) options.scale = [0.5 + random(), 0.5 + random(), 0.5 + random()];
    return {
      mesh,
      model: models[i % models.length] as ShadingModel,
      options,
      width: 48 + Math.floor(random() * 96),
      height: 48 + Math.floor(random() * 96),
    };
  });
}
