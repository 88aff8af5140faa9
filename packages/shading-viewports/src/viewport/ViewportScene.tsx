import { useFrame, useThree } from '@react-three/fiber';
import { useEffect, useLayoutEffect, useMemo } from 'react';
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
  PerspectiveCamera,
  Points,
  ShaderMaterial,
  Sprite,
  SpriteMaterial,
  WebGLRenderTarget,
} from 'three';
import { modeGeometry, type ShadingState, type ShadingStore } from '../store/createShadingStore';
import { DEBUG_COLORS, LIGHT_MARKER_SIZE } from '../core/debugViews';
import { ShaderCompileError } from '../programs/ShaderCompileError';
import { SHADER_SOURCES, type ShaderPair } from '../programs/shaderSources';
import type { ShadingModel } from '../core/shadingModels';
import { RENDER_MODES, type RenderMode } from '../mesh/modeGeometry';
import type { ShadingUniforms } from '../store/shadingUniforms';
import { describeShaderFailure } from '../programs/studentShaders';
import { CAMERA } from '../core/viewConstants';

/** Props of the scene inside one viewport's canvas. */
export interface ViewportSceneProps {
  /** The shading model this canvas draws with. */
  model: ShadingModel;
  /** The viewport's position from the left, which picks its rotation in the store. */
  slot: number;
  /** The instance's store. */
  store: ShadingStore;
  /** The instance's shared uniforms. */
  uniforms: ShadingUniforms;
  /** Called after each frame with the store version the frame showed. */
  onDrawn: (slot: number, version: number) => void;
}

type Drawable = Mesh<BufferGeometry> | LineSegments<BufferGeometry> | Points<BufferGeometry>;

/** The three objects and materials of one canvas, made once per model. */
function buildScene(model: ShadingModel, uniforms: ShadingUniforms) {
  const shaderMaterial = new ShaderMaterial({ ...SHADER_SOURCES[model], uniforms, glslVersion: GLSL3 });
  shaderMaterial.name = `shading-viewports/${model}`;
  // The shaders write final colours: no tone mapping and no output colour conversion.
  shaderMaterial.toneMapped = false;
  // Used only while the wireframe overlay is on: the triangles move back a little in depth, so their own edges,
  // drawn at the same depth, win the depth test.
  shaderMaterial.polygonOffsetFactor = 1;
  shaderMaterial.polygonOffsetUnits = 1;
  // One object per render mode, all drawing the shared geometries with this canvas's material.
  const byMode: Record<RenderMode, Drawable> = {
    triangles: new Mesh(new BufferGeometry(), shaderMaterial),
    lines: new LineSegments(new BufferGeometry(), shaderMaterial),
    points: new Points(new BufferGeometry(), shaderMaterial),
  };
  // The debug overlays draw plain colours, taken as written (the canvas is linear, colour values are linear).
  const wireframeMaterial = new LineBasicMaterial({ color: new Color().setRGB(...DEBUG_COLORS.wireframe), toneMapped: false });
  const wireframe = new LineSegments(new BufferGeometry(), wireframeMaterial);
  const lightMaterial = new SpriteMaterial({ color: new Color().setRGB(...DEBUG_COLORS.light), sizeAttenuation: false, toneMapped: false });
  const lightLineMaterial = new LineBasicMaterial({ color: new Color().setRGB(...DEBUG_COLORS.light), toneMapped: false });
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
    for (const material of [shaderMaterial, wireframeMaterial, lightMaterial, lightLineMaterial]) material.dispose();
    lightLineGeometry.dispose();
  };
  return { root, group: rotationGroup, scaleGroup: userScale, drawables: byMode, material: shaderMaterial, wireframe, light, marker, lightLine, dispose };
}

/**
 * The contents of one canvas: the shared geometry under this viewport's rotation, drawn with this model's
 * `ShaderMaterial` (ours, or the user's own shaders), plus the debug overlays. Everything is written imperatively
 * from the store, and a frame is requested only when the store changes, so sliders and drags never re-render React.
 * Nothing here outlives the canvas: what must survive a remount (debug views, shader errors) is in the store.
 */
export function ViewportScene({ model, slot, store, uniforms, onDrawn }: ViewportSceneProps) {
  const gl = useThree((three) => three.gl);
  const scene = useThree((three) => three.scene);
  const camera = useThree((three) => three.camera);
  const invalidate = useThree((three) => three.invalidate);

  const parts = useMemo(() => buildScene(model, uniforms), [model, uniforms]);
  const { group, scaleGroup, drawables, material, wireframe, light, marker, lightLine } = parts;

  // The materials are this canvas's own; the shared geometry is disposed by its owner, once, for all canvases.
  useEffect(() => () => parts.dispose(), [parts]);

  useLayoutEffect(() => {
    const clearColor = new Color();
    let defines = '';
    const sync = (state: ShadingState) => {
      const debug = state.debug[model];
      // A student shader that failed shows its message instead of the mesh (the viewport shows the background).
      const failed = state.shaderErrors[model] !== undefined;
      for (const mode of RENDER_MODES) {
        const drawable = drawables[mode];
        // Lines and points share the triangles' vertices; their index (or none) is built once, when first drawn.
        const geometry = state.mesh && (mode === 'triangles' ? state.mesh.geometry : mode === state.mode ? modeGeometry(state.mesh, mode) : state.mesh[mode]);
        drawable.visible = mode === state.mode && !!geometry && !failed;
        if (!geometry || !state.mesh) continue;
        drawable.geometry = geometry;
        drawable.scale.setScalar(state.mesh.scale);
        drawable.position.copy(state.mesh.center).multiplyScalar(-state.mesh.scale);
      }
      // The wireframe overlay draws the lines' index.
      const edges = state.mesh && debug.wireframe ? modeGeometry(state.mesh, 'lines') : state.mesh?.lines;
      wireframe.visible = debug.wireframe && !!edges && !failed;
      if (edges && state.mesh) {
        wireframe.geometry = edges;
        wireframe.scale.setScalar(state.mesh.scale);
        wireframe.position.copy(state.mesh.center).multiplyScalar(-state.mesh.scale);
      }
      material.polygonOffset = debug.wireframe;

      light.visible = debug.light && !failed;
      marker.position.set(...state.light.position);
      const line = lightLine.geometry.getAttribute('position') as BufferAttribute;
      line.setXYZ(1, ...state.light.position);
      line.needsUpdate = true;

      const wanted: Record<string, string> = {};
      if (state.mode !== 'triangles') wanted.NO_FACES = '';
      if (state.normalMatrix === 'model-view') wanted.NAIVE_NORMAL_MATRIX = '';
      if (debug.normals) wanted.DEBUG_NORMALS = '';
      const key = Object.keys(wanted).join(',');
      const source: ShaderPair = state.studentShaders[model] ?? SHADER_SOURCES[model];
      if (key !== defines || material.vertexShader !== source.vertexShader || material.fragmentShader !== source.fragmentShader) {
        defines = key;
        material.defines = wanted;
        material.vertexShader = source.vertexShader;
        material.fragmentShader = source.fragmentShader;
        material.needsUpdate = true;
      }
      scaleGroup.scale.set(...state.scale);
      group.quaternion.copy(state.rotations[slot] ?? group.quaternion.identity());
      if (camera instanceof PerspectiveCamera && camera.zoom !== state.zoom) {
        camera.zoom = state.zoom;
        camera.updateProjectionMatrix();
      }
      // Colour values are taken as written: the canvas is linear, so three converts nothing.
      gl.setClearColor(clearColor.setRGB(...state.background), 1);
    };
    sync(store.getState());
    invalidate();
    return store.subscribe((state, previous) => {
      if (state.version === previous.version) return;
      sync(state);
      invalidate();
    });
  }, [store, slot, model, drawables, scaleGroup, group, material, wireframe, light, marker, lightLine, camera, gl, invalidate]);

  // A program that does not compile or link comes here instead of three's console.error: the driver's logs become a
  // ShaderCompileError in the store, which the viewport shows and onError receives; the mesh is hidden from then on,
  // so the failed program is used for one frame only.
  useEffect(() => {
    const debug = gl.debug;
    const previous = debug.onShaderError;
    debug.onShaderError = (context, program, vertexShader, fragmentShader) => {
      const state = store.getState();
      const student = state.studentShaders[model];
      const original = student?.original ?? SHADER_SOURCES[model];
      const failures: { stage: 'vertex' | 'fragment' | 'link'; log: string }[] = [];
      if (!context.getShaderParameter(vertexShader, context.COMPILE_STATUS)) failures.push({ stage: 'vertex', log: context.getShaderInfoLog(vertexShader) ?? '' });
      if (!context.getShaderParameter(fragmentShader, context.COMPILE_STATUS)) failures.push({ stage: 'fragment', log: context.getShaderInfoLog(fragmentShader) ?? '' });
      if (failures.length === 0) failures.push({ stage: 'link', log: context.getProgramInfoLog(program) ?? '' });
      const message = failures.map((f) => describeShaderFailure(model, f.stage, f.log, original)).join('\n\n');
      const first = failures[0] as (typeof failures)[number];
      const error = new ShaderCompileError(model, first.stage, failures.map((f) => f.log.trim()).join('\n'), message);
      // Our own shaders failing is a bug of this package, and must not pass silently.
      if (!student) console.error(`shading-viewports: the built-in ${model} shader failed\n${message}`);
      if (state.shaderErrors[model] === undefined) store.change({ shaderErrors: { ...state.shaderErrors, [model]: error } });
    };
    return () => {
      debug.onShaderError = previous;
    };
  }, [gl, store, model]);

  // The export draws this viewport again into a render target of the asked size and reads it back at once (the
  // canvas itself keeps no picture: preserveDrawingBuffer is off).
  useEffect(
    () =>
      store.registerCapture(slot, (scale) => {
        const width = Math.max(1, Math.round(gl.domElement.width * scale));
        const height = Math.max(1, Math.round(gl.domElement.height * scale));
        const limit = gl.capabilities.maxTextureSize;
        if (width > limit || height > limit) {
          throw new RangeError(`toPNG: a ${width} x ${height} picture is larger than this GPU draws (${limit} pixels a side); use a smaller scale`);
        }
        const samples = gl.getContext().getContextAttributes()?.antialias ? 4 : 0;
        const target = new WebGLRenderTarget(width, height, { samples });
        const previousTarget = gl.getRenderTarget();
        const pointSize = uniforms.uPointSize.value;
        const data = new Uint8Array(width * height * 4);
        try {
          // Points are sized in pixels: scale them with the picture.
          uniforms.uPointSize.value = pointSize * scale;
          gl.setRenderTarget(target);
          gl.render(scene, camera);
          gl.readRenderTargetPixels(target, 0, 0, width, height, data);
        } finally {
          uniforms.uPointSize.value = pointSize;
          gl.setRenderTarget(previousTarget);
          target.dispose();
        }
        // WebGL reads the bottom row first.
        const image = new Uint8ClampedArray(width * height * 4);
        const row = width * 4;
        for (let y = 0; y < height; y++) image.set(data.subarray((height - 1 - y) * row, (height - y) * row), y * row);
        return { width, height, data: image, pixelRatio: gl.getPixelRatio() * scale };
      }),
    [store, slot, gl, scene, camera, uniforms],
  );

  // Priority 1 takes over rendering, so the frame can report which version of the store it drew (read before the
  // render: a shader error found while drawing makes a newer version, which this frame does not show).
  useFrame((three) => {
    const version = store.getState().version;
    three.gl.render(three.scene, three.camera);
    onDrawn(slot, version);
  }, 1);

  return <primitive object={parts.root} dispose={null} />;
}
