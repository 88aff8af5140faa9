// The bare three.js set-up of the baseline and hand-off pages, no React: a renderer with the options r3f gives the
// component (antialias, alpha, high-performance, linear output, no tone mapping, the default background), and a scene
// with one of the package's ShaderMaterials (GLSL3, the uniform defaults of UNIFORM_TABLE), the camera of
// viewConstants and the mesh centred and scaled to a unit bounding sphere as the component does.
import {
  Color,
  GLSL3,
  Group,
  LinearSRGBColorSpace,
  Mesh,
  NoToneMapping,
  PerspectiveCamera,
  Scene,
  ShaderMaterial,
  Vector3,
  WebGLRenderer,
  type BufferGeometry,
  type IUniform,
} from 'three';
import { SHADER_SOURCES } from '../../../packages/shading-viewports/src/programs/shaderSources';
import { UNIFORM_TABLE } from '../../../packages/shading-viewports/src/props/uniformTable';
import { CAMERA } from '../../../packages/shading-viewports/src/core/viewConstants';
import { PROP_TABLE } from '../../../packages/shading-viewports/src/props/propTable';
import type { ShadingModel } from '../../../packages/shading-viewports/src/models/shadingModels';

/** One model's scene: `group` is what the arrow keys turn. */
export interface BareScene {
  scene: Scene;
  camera: PerspectiveCamera;
  group: Group;
  material: ShaderMaterial;
}

/** One uniforms object, to be shared by the three materials, from the table's defaults. */
export function tableUniforms(): Record<string, IUniform> {
  const uniforms: Record<string, IUniform> = {};
  for (const row of UNIFORM_TABLE) {
    uniforms[row.name] = { value: typeof row.default === 'number' ? row.default : new Vector3(...row.default) };
  }
  return uniforms;
}

/** A renderer on `canvas` with the component's options, its drawing buffer `width`×`height` CSS pixels. */
export function createBareRenderer(
  canvas: HTMLCanvasElement,
  width: number,
  height: number,
  antialias = true,
): WebGLRenderer {
  const renderer = new WebGLRenderer({ canvas, antialias, alpha: true, powerPreference: 'high-performance' });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setSize(width, height, false);
  renderer.outputColorSpace = LinearSRGBColorSpace;
  renderer.toneMapping = NoToneMapping;
  const background = PROP_TABLE.background.default;
  renderer.setClearColor(new Color().setRGB(...background), 1);
  return renderer;
}

/** The scene of one shading model for `mesh` (whose bounding sphere is computed here if missing). */
export function createBareScene(
  model: ShadingModel,
  mesh: BufferGeometry,
  uniforms: Record<string, IUniform>,
): BareScene {
  if (!mesh.boundingSphere) mesh.computeBoundingSphere();
  const sphere = mesh.boundingSphere;
  if (!sphere) throw new Error('no bounding sphere');
  const scale = 1 / sphere.radius;
  const camera = new PerspectiveCamera(CAMERA.fov, 1, CAMERA.near, CAMERA.far);
  camera.position.set(0, 0, CAMERA.distance);
  camera.lookAt(0, 0, 0);
  const material = new ShaderMaterial({ ...SHADER_SOURCES[model], uniforms, glslVersion: GLSL3 });
  material.toneMapped = false;
  const object = new Mesh(mesh, material);
  object.scale.setScalar(scale);
  object.position.copy(sphere.center).multiplyScalar(-scale);
  const group = new Group();
  group.add(object);
  const scene = new Scene();
  scene.add(group);
  return { scene, camera, group, material };
}
