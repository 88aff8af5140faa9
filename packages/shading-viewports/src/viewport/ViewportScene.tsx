import { useFrame, useThree } from '@react-three/fiber';
import { useEffect, useLayoutEffect, useMemo, useRef } from 'react';
import { buildScene, type Drawable } from './buildScene';
import { BufferAttribute, Color, Object3D, PerspectiveCamera, type Camera, type WebGLRenderer } from 'three';
import { modeGeometry, type ShadingState, type ShadingStore } from '../store/createShadingStore';
import type { ShadingModel } from '../core/shadingModels';
import { RENDER_MODES } from '../mesh/modes/modeGeometry';
import type { ShadingUniforms } from '../store/shadingUniforms';
import { captureViewport, fitCamera } from './captureViewport';
import { failedProgramOf, shaderFailure } from './shaderFailure';
import { contextLost, drawView, requestFrame, type ViewTarget } from './sharedRenderer';
import type { StudentMaterial } from '../programs/StudentMaterial';
import { CAPTURE_EVENT, type CaptureRequest } from '../core/captureEvent';
import { onFirstUse } from '../core/onFirstUse';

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
  /** The viewport's canvas, size and visibility. */
  target: ViewTarget;
}

// Student programs' materials are code an app without the `shaders` prop never runs: loaded on first use, once a page.
const studentMaterials = onFirstUse(() => import('../programs/StudentMaterial'));

/**
 * The contents of one viewport, a portal in the page's shared renderer: the instance's geometry under this viewport's
 * rotation, drawn with this model's `ShaderMaterial` (ours, or the user's own shaders), plus the debug overlays.
 * Everything is written imperatively from the store, and the viewport draws only when the store changed (or its
 * canvas did), so sliders and drags never re-render React and a change redraws only the viewports it affects.
 * Nothing here outlives the viewport: what must survive a remount (debug views, shader errors) is in the store.
 */
export function ViewportScene({ model, slot, store, uniforms, onDrawn, target }: ViewportSceneProps) {
  const gl = useThree((three) => three.gl);
  const scene = useThree((three) => three.scene);
  const camera = useThree((three) => three.camera);

  const parts = useMemo(() => buildScene(model, uniforms), [model, uniforms]);
  const { group, scaleGroup, drawables, material: builtIn, wireframe, light, marker, lightLine } = parts;
  // The student program's material in this canvas, made when its prepared program changes; `waiting` while its code loads.
  const student = useRef<StudentMaterial | null>(null);
  const waiting = useRef(false);
  // Whether the picture in the target's canvas is older than the store (or the canvas was resized or cleared).
  const dirty = useRef(true);
  const clearColor = useMemo(() => new Color(), []);

  useLayoutEffect(() => {
    target.requestDraw = () => {
      dirty.current = true;
      requestFrame(gl);
    };
    target.requestDraw();
    return () => {
      target.requestDraw = undefined;
    };
  }, [target, gl]);

  // The materials are this canvas's own; the shared geometry is disposed by its owner, once, for all canvases.
  useEffect(
    () => () => {
      parts.dispose();
      student.current?.dispose();
      student.current = null;
    },
    [parts],
  );

  useLayoutEffect(() => {
    // Bound uniforms are written before each draw, from the object's and the camera's matrices of that draw; the
    // drawables have this hook only while a student program draws them (anything else sees three's own).
    const writeBound: Object3D['onBeforeRender'] = function (this: Object3D, ...args) {
      Object3D.prototype.onBeforeRender.apply(this, args);
      const current = student.current;
      if (current && (this as Drawable).material === current.material) current.beforeDraw(this, args[2], store.getState().normalMatrix);
    };
    const sync = (state: ShadingState) => {
      const debug = state.debug[model];
      // A student shader that failed shows its message instead of the mesh (the viewport shows the background).
      const failed = state.shaderErrors[model] !== undefined;
      const prepared = state.studentShaders[model];
      if (student.current?.prepared !== prepared) {
        student.current?.dispose();
        student.current = prepared && studentMaterials.loaded ? new studentMaterials.loaded.StudentMaterial(model, prepared, uniforms) : null;
      }
      // Until the code of student materials has loaded, nothing is drawn and no frame counts as showing the props.
      waiting.current = !!prepared && !student.current;
      if (waiting.current) {
        void studentMaterials.load().then(() => {
          sync(store.getState());
          target.requestDraw?.();
        });
      }
      const own = student.current;
      const material = own?.material ?? builtIn;
      for (const mode of RENDER_MODES) {
        const drawable = drawables[mode];
        if (own) drawable.onBeforeRender = writeBound;
        else delete (drawable as Partial<Pick<Object3D, 'onBeforeRender'>>).onBeforeRender;
        // Lines and points share the triangles' vertices; their index (or none) is built once, when first drawn.
        const geometry = state.mesh && (mode === 'triangles' ? state.mesh.geometry : mode === state.mode ? modeGeometry(state.mesh, mode) : state.mesh[mode]);
        drawable.visible = mode === state.mode && !!geometry && !failed && !waiting.current;
        drawable.material = material;
        if (!geometry || !state.mesh) continue;
        drawable.geometry = own ? own.geometryFor(geometry) : geometry;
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

      // Our defines reach our shaders and shader bodies; a complete program is compiled as written, without them.
      const wanted: Record<string, string> = {};
      if (!own?.prepared.complete) {
        if (state.mode !== 'triangles') wanted.NO_FACES = '';
        if (state.normalMatrix === 'model-view') wanted.NAIVE_NORMAL_MATRIX = '';
        if (debug.normals) wanted.DEBUG_NORMALS = '';
      }
      if (Object.keys(wanted).join(',') !== Object.keys(material.defines ?? {}).join(',')) {
        material.defines = wanted;
        material.needsUpdate = true;
      }
      scaleGroup.scale.set(...state.scale);
      group.quaternion.copy(state.rotations[slot] ?? group.quaternion.identity());
      if (camera instanceof PerspectiveCamera && camera.zoom !== state.zoom) {
        camera.zoom = state.zoom;
        camera.updateProjectionMatrix();
      }
      // Colour values are taken as written: the canvas is linear, so three converts nothing.
      clearColor.setRGB(...state.background);
    };
    sync(store.getState());
    target.requestDraw?.();
    return store.subscribe((state, previous) => {
      if (state.version === previous.version) return;
      sync(state);
      target.requestDraw?.();
    });
  }, [store, slot, model, uniforms, drawables, scaleGroup, group, builtIn, wireframe, light, marker, lightLine, camera, clearColor, target]);

  /**
   * A program that does not compile or link is reported by three to the shared renderer (recordShaderFailure), once
   * per page; after each draw, the view looks whether its material's program is one of them. The driver's logs become
   * a ShaderCompileError in the store, which the viewport shows and onError receives; the mesh is hidden from then
   * on, so the failed program is used for one frame only.
   */
  function checkShaderFailure(renderer: WebGLRenderer, material: object) {
    const logs = failedProgramOf(renderer, material);
    const state = store.getState();
    if (!logs || state.shaderErrors[model] !== undefined) return;
    const prepared = state.studentShaders[model];
    const error = shaderFailure(model, prepared, logs);
    // Our own shaders failing is a bug of this package, and must not pass silently.
    if (!prepared) console.error(`shading-viewports: the built-in ${model} shader failed\n${error.message}`);
    store.change({ shaderErrors: { ...state.shaderErrors, [model]: error } });
  }

  // The export draws this viewport again into a render target of the asked size and reads it back at once (the
  // canvas itself keeps no picture: preserveDrawingBuffer is off). The same picture answers a capture event on the
  // canvas (readViewportPixels of shading-viewports/testing).
  useEffect(() => {
    const capture = (scale: number) => {
      gl.setClearColor(clearColor, 1);
      return captureViewport(gl, scene, camera, uniforms, target, scale);
    };
    const canvas = target.canvas;
    const answer = (event: Event) => {
      const request = (event as CustomEvent<CaptureRequest>).detail;
      try {
        const { width, height, data } = capture(1);
        request.result = { width, height, data };
      } catch (error) {
        request.result = (error as Error).message;
      }
    };
    canvas.addEventListener(CAPTURE_EVENT, answer);
    const unregister = store.registerCapture(slot, capture);
    return () => {
      canvas.removeEventListener(CAPTURE_EVENT, answer);
      unregister();
    };
  }, [store, slot, gl, scene, camera, uniforms, target, clearColor]);

  // Priority 1 takes over rendering: each frame of the shared renderer, the views that are out of date and on screen
  // draw. The frame reports which version of the store it drew (read before the draw: a shader error found while
  // drawing makes a newer version, which this frame does not show).
  useFrame((three) => {
    if (!dirty.current || !target.visible || target.width <= 0 || target.height <= 0 || contextLost(three.gl)) return;
    dirty.current = false;
    const version = store.getState().version;
    fitCamera(three.camera, target.width, target.height);
    checkStudentProgram(three.gl, three.camera);
    three.gl.setClearColor(clearColor, 1);
    drawView(three.gl, three.scene, three.camera, target);
    checkShaderFailure(three.gl, drawables[store.getState().mode].material);
    if (!waiting.current) onDrawn(slot, version);
  }, 1);

  /**
   * Before a student program's first draw of a geometry: compile it, and check its attributes and uniforms against
   * its bindings; a mismatch becomes a ShaderBindingError in the store (the viewport shows it instead of the mesh).
   */
  function checkStudentProgram(renderer: WebGLRenderer, drawCamera: Camera) {
    const own = student.current;
    const state = store.getState();
    const drawable = drawables[state.mode];
    const geometry = state.mesh && (state.mode === 'triangles' ? state.mesh.geometry : state.mesh[state.mode]);
    if (!own || !geometry || !drawable.visible || drawable.material !== own.material || !own.needsCheck(geometry)) return;
    const result = own.check(renderer, drawable, geometry, drawCamera, scene);
    if (result.state === 'failed' && state.shaderErrors[model] === undefined) {
      store.change({ shaderErrors: { ...state.shaderErrors, [model]: result.error } });
    } else if (result.state === 'ready') {
      // The bindings may read attributes under other names: draw the geometry that has them.
      drawable.geometry = own.geometryFor(geometry);
    }
  }

  return <primitive object={parts.root} dispose={null} />;
}
