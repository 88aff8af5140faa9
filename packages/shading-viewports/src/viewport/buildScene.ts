import {
  BufferAttribute,
  BufferGeometry,
  Color,
  GLSL3,
  Group,
  Line,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  Points,
  ShaderMaterial,
  Sprite,
  SpriteMaterial,
} from 'three';
import { DEBUG_COLORS, LIGHT_MARKER_SIZE } from '../props/debugViews';
import type { ShadingModel } from '../models/shadingModels';
import { CAMERA } from '../core/viewConstants';
import type { RenderMode } from '../mesh/modes/modeGeometry';
import { COLORS_SHADERS } from '../programs/colorsShaders';
import { SHADER_SOURCES } from '../programs/shaderSources';
import type { ShadingUniforms } from '../props/uniformTable';

/** What a viewport draws its mesh as: triangles, lines or points, all with its material. */
export type Drawable = Mesh<BufferGeometry> | LineSegments<BufferGeometry> | Points<BufferGeometry>;

// A model made by defineShadingModel draws with its own program (a student material); its base material draws nothing.
const NOTHING = {
  vertexShader: 'void main() { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); }',
  fragmentShader: 'out vec4 fragColor;\nvoid main() { fragColor = vec4(0.0); }',
};

/** The objects and materials of one canvas, made once per model. */
export function buildScene(model: ShadingModel, uniforms: ShadingUniforms) {
  const sources = SHADER_SOURCES[model] ?? NOTHING;
  const shaderMaterial = new ShaderMaterial({ ...sources, uniforms, glslVersion: GLSL3 });
  shaderMaterial.name = `shading-viewports/${model}`;
  // The shaders write final colours: no tone mapping and no output colour conversion.
  shaderMaterial.toneMapped = false;
  // Used only while the wireframe overlay is on: the triangles move back a little in depth, so their own edges,
  // drawn at the same depth, win the depth test.
  shaderMaterial.polygonOffsetFactor = 1;
  shaderMaterial.polygonOffsetUnits = 1;
  // Colours mode draws the vertex colours, unlit, whatever the model: its own program, the `color` attribute declared
  // by three (vertexColors), the same polygon offset for the wireframe overlay.
  const colorsMaterial = new ShaderMaterial({ ...COLORS_SHADERS, vertexColors: true, glslVersion: GLSL3 });
  colorsMaterial.name = 'shading-viewports/colors';
  colorsMaterial.toneMapped = false;
  colorsMaterial.polygonOffsetFactor = 1;
  colorsMaterial.polygonOffsetUnits = 1;
  // One object per render mode, all drawing the shared geometries with this canvas's material (colours: its own).
  const byMode: Record<RenderMode, Drawable> = {
    triangles: new Mesh(new BufferGeometry(), shaderMaterial),
    lines: new LineSegments(new BufferGeometry(), shaderMaterial),
    points: new Points(new BufferGeometry(), shaderMaterial),
    colors: new Mesh(new BufferGeometry(), colorsMaterial),
  };
  // The debug overlays draw plain colours, taken as written (the canvas is linear, colour values are linear).
  const wireframeMaterial = new LineBasicMaterial({
    color: new Color().setRGB(...DEBUG_COLORS.wireframe),
    toneMapped: false,
  });
  const wireframe = new LineSegments(new BufferGeometry(), wireframeMaterial);
  const lightMaterial = new SpriteMaterial({
    color: new Color().setRGB(...DEBUG_COLORS.light),
    sizeAttenuation: false,
    toneMapped: false,
  });
  const lightLineMaterial = new LineBasicMaterial({
    color: new Color().setRGB(...DEBUG_COLORS.light),
    toneMapped: false,
  });
  // Without size attenuation a sprite's scale is its size at eye distance 1, so its height on screen is
  // scale * (1 / tan(fov / 2)) / 2 of the viewport's: the same fraction of the picture whatever its resolution.
  const marker = new Sprite(lightMaterial);
  marker.scale.setScalar(2 * LIGHT_MARKER_SIZE * Math.tan(((CAMERA.fov / 2) * Math.PI) / 180));
  const lightLineGeometry = new BufferGeometry();
  lightLineGeometry.setAttribute('position', new BufferAttribute(new Float32Array(6), 3));
  const lightLine = new Line(lightLineGeometry, lightLineMaterial);
  lightLine.frustumCulled = false;
  const light = new Group();
  light.add(marker, lightLine);
  light.visible = false;

  // root ⊃ light (world space) and rotation (per viewport) ∘ scale (the `scale` prop) ∘ normalisation (on each drawable)
  const root = new Group();
  const rotationGroup = new Group();
  const userScale = new Group();
  root.add(rotationGroup, light);
  rotationGroup.add(userScale);
  for (const drawable of [...Object.values(byMode), wireframe]) {
    drawable.visible = false;
    userScale.add(drawable);
  }
  const dispose = () => {
    for (const material of [shaderMaterial, colorsMaterial, wireframeMaterial, lightMaterial, lightLineMaterial])
      material.dispose();
    lightLineGeometry.dispose();
  };
  return {
    root,
    group: rotationGroup,
    scaleGroup: userScale,
    drawables: byMode,
    material: shaderMaterial,
    colorsMaterial,
    wireframe,
    light,
    marker,
    lightLine,
    dispose,
  };
}
