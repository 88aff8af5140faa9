import { useFrame, useThree } from '@react-three/fiber';
import { useEffect, useLayoutEffect, useMemo, useRef } from 'react';
import { buildScene, type Drawable } from './buildScene';
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  Object3D,
  PerspectiveCamera,
  type Camera,
  type Scene,
  type WebGLRenderer,
} from 'three';
import { modeGeometry, type ShadingChange, type ShadingStore } from '../store/createShadingStore';
import type { ShadingModel } from '../models/shadingModels';
import { uniformsOf } from '../store/uniformsOf';
import { captureViewport, fitCamera } from './captureViewport';
import { failedProgramOf, shaderFailure } from './shaderFailure';
import { contextLost, requestFrame } from './sharedRenderer';
import { drawView } from './frameHandoff';
import type { ViewTarget } from './ViewTarget';
import { answerCaptures } from './answerCaptures';
import { studentMaterials } from './effects/materialEffect';
import type { ViewParts } from './effects/ViewEffect';
import { applyViewEffects } from './effects/viewEffects';

/** Props of the scene inside one viewport's canvas. */
export interface ViewportSceneProps {
  /** The shading model this canvas draws with. */
  model: ShadingModel;
  /** The viewport's position from the left, which picks its rotation in the store. */
  slot: number;
  /** The instance's store. */
  store: ShadingStore;
  /** Called after each frame with the store version the frame showed. */
  onDrawn: (slot: number, version: number) => void;
  /** The viewport's canvas, size and visibility. */
  target: ViewTarget;
}

/** A geometry with a mesh's attributes (never drawn nor uploaded), to compile a program for before the mesh is here. */
const STAND_IN = new BufferGeometry();
STAND_IN.setAttribute('position', new BufferAttribute(new Float32Array(9), 3));
STAND_IN.setAttribute('normal', new BufferAttribute(new Float32Array(9), 3));

/**
 * The contents of one viewport, a portal in the page's shared renderer: the instance's geometry under this viewport's
 * rotation, drawn with this model's `ShaderMaterial` (ours, or the user's own shaders), plus the debug overlays.
 * What each store field does to the scene is one effect each (effects/); they run when their fields change, and the
 * viewport draws only when the store changed (or its canvas did), so sliders and drags never re-render React and a
 * change redraws only the viewports it affects. Frames never write the store: what a draw finds out (a shader that
 * failed) is written after the frame. Nothing here outlives the viewport: what must survive a remount (debug views,
 * shader errors) is in the store.
 */
export function ViewportScene({ model, slot, store, onDrawn, target }: ViewportSceneProps) {
  const uniforms = useMemo(() => uniformsOf(store), [store]);
  const gl = useThree((three) => three.gl);
  const scene = useThree((three) => three.scene);
  const camera = useThree((three) => three.camera);

  const view = useMemo<ViewParts>(() => {
    const parts: ViewParts = {
      ...buildScene(model, uniforms),
      model,
      slot,
      uniforms,
      camera: camera instanceof PerspectiveCamera ? camera : null,
      clearColor: new Color(),
      student: null,
      waiting: false,
      // Bound uniforms are written before each draw, from the object's and the camera's matrices of that draw; the
      // drawables have this hook only while a student program draws them (anything else sees three's own).
      writeBound(this: Object3D, ...args) {
        Object3D.prototype.onBeforeRender.apply(this, args);
        const current = parts.student;
        if (current && (this as Drawable).material === current.material)
          current.beforeDraw(this, args[2], store.getState().normalMatrix);
      },
    };
    return parts;
  }, [model, slot, uniforms, camera, store]);

  useLayoutEffect(() => target.attach(() => requestFrame(gl)), [target, gl]);

  // The materials are this canvas's own; the shared geometry is disposed by its owner, once, for all canvases.
  useEffect(
    () => () => {
      view.dispose();
      view.student?.dispose();
      view.student = null;
    },
    [view],
  );

  useLayoutEffect(() => {
    let mounted = true;
    const sync = (
      state: ReturnType<ShadingStore['getState']>,
      previous: ReturnType<ShadingStore['getState']> | null,
    ) => {
      applyViewEffects(view, state, previous);
      // Until the code of student materials has loaded, nothing is drawn; then every effect runs again.
      if (view.waiting) {
        void studentMaterials.load().then(() => {
          if (!mounted) return;
          sync(store.getState(), null);
          target.requestDraw();
        });
      }
    };
    sync(store.getState(), null);
    target.requestDraw();
    const unsubscribe = store.subscribe((state, previous) => {
      if (state.version === previous.version) return;
      sync(state, previous);
      target.requestDraw();
    });
    return () => {
      mounted = false;
      unsubscribe();
    };
  }, [store, view, target]);

  /** Writes what a frame found out into the store once the frame is over (frames never write the store). */
  function changeAfterFrame(values: () => ShadingChange | null) {
    queueMicrotask(() => {
      const change = values();
      if (change) store.change(change);
    });
  }

  /**
   * A program that does not compile or link is reported by three to the shared renderer (recordShaderFailure), once
   * per page; after each draw, the view looks whether its material's program is one of them. The driver's logs become
   * a ShaderCompileError in the store, which the viewport shows and onError receives; the mesh is hidden from then
   * on, so the failed program is used for one frame only.
   */
  function checkShaderFailure(renderer: WebGLRenderer, material: object) {
    const logs = failedProgramOf(renderer, material);
    if (!logs) return;
    changeAfterFrame(() => {
      const state = store.getState();
      if (state.shaderErrors[model] !== undefined) return null;
      const prepared = state.studentShaders[model];
      const error = shaderFailure(model, prepared, logs);
      // Our own shaders failing is a bug of this package, and must not pass silently.
      if (!prepared) console.error(`shading-viewports: the built-in ${model} shader failed\n${error.message}`);
      return { shaderErrors: { ...state.shaderErrors, [model]: error } };
    });
  }

  // The export draws this viewport again into a render target of the asked size and reads it back at once (the
  // canvas itself keeps no picture: preserveDrawingBuffer is off). The same picture answers a capture event on the
  // canvas (readViewportPixels of shading-viewports/testing).
  useEffect(() => {
    const capture = (scale: number) => {
      gl.setClearColor(view.clearColor, 1);
      return captureViewport(gl, scene, camera, uniforms, target, scale);
    };
    return answerCaptures(target.canvas, store, slot, capture);
  }, [store, slot, gl, scene, camera, uniforms, target, view]);

  // A view inside [data-shading-draw-offscreen] (the shader lab, which grades every model whether it is seen or not)
  // draws off screen too.
  const drawsOffscreen = useMemo(() => target.canvas.closest('[data-shading-draw-offscreen]') !== null, [target]);
  // Priority 1 takes over rendering: each frame of the shared renderer, the views that are out of date and on screen
  // draw. The frame reports which version of the store it drew (read before the draw: a shader error found while
  // drawing makes a newer version, which this frame does not show).
  // Whether this view's program has been handed to the driver ahead of its first picture.
  const compiled = useRef(false);
  useFrame((three) => {
    const due = target.needsDraw || (drawsOffscreen && target.stale && target.width > 0 && target.height > 0);
    if (!due || contextLost(three.gl)) return;
    if (compileAhead(three.gl, three.scene, three.camera)) return;
    target.drawn();
    const version = store.getState().version;
    fitCamera(three.camera, target.width, target.height);
    checkStudentProgram(three.gl, three.camera);
    three.gl.setClearColor(view.clearColor, 1);
    drawView(three.gl, three.scene, three.camera, target);
    checkShaderFailure(three.gl, view.drawables[store.getState().mode].material);
    if (!view.waiting) onDrawn(slot, version);
  }, 1);

  /**
   * While the first mesh is on its way, nothing is drawn (the cell shows its background) and the triangles' program is
   * compiled and linked instead, once, without waiting for the driver: the GPU compiles while the mesh is read and
   * checked, and the first picture does not wait for both in turn. three keys a program by the attributes the
   * geometry has too, so it is compiled for a stand-in with a mesh's (positions and normals). A student program is left
   * to its own check. Returns whether the frame is to end here (the view stays out of date, and draws when the mesh
   * comes).
   */
  function compileAhead(renderer: WebGLRenderer, drawScene: Scene, drawCamera: Camera): boolean {
    const state = store.getState();
    if (state.mesh || !state.meshPending) return false;
    if (!compiled.current && state.mode === 'triangles' && !view.student && !view.waiting) {
      compiled.current = true;
      const drawable = view.drawables.triangles;
      const shown = drawable.geometry;
      drawable.geometry = STAND_IN;
      renderer.compile(drawable, drawCamera, drawScene);
      drawable.geometry = shown;
      // Sent to the GPU now, not at the end of the task that may go on to read the mesh.
      renderer.getContext().flush();
    }
    return true;
  }

  /**
   * Before a student program's first draw of a geometry: compile it, and check its attributes and uniforms against
   * its bindings; a mismatch becomes a ShaderBindingError in the store (the viewport shows it instead of the mesh).
   */
  function checkStudentProgram(renderer: WebGLRenderer, drawCamera: Camera) {
    const own = view.student;
    const state = store.getState();
    const drawable = view.drawables[state.mode];
    const geometry = state.mesh && modeGeometry(state.mesh, state.mode);
    if (!own || !geometry || !drawable.visible || drawable.material !== own.material || !own.needsCheck(geometry))
      return;
    const result = own.check(renderer, drawable, geometry, drawCamera, scene);
    if (result.state === 'failed') {
      // Not drawn in this frame; the store learns of it after the frame, and the viewport shows the error then.
      drawable.visible = false;
      changeAfterFrame(() => {
        const errors = store.getState().shaderErrors;
        return errors[model] === undefined ? { shaderErrors: { ...errors, [model]: result.error } } : null;
      });
    } else if (result.state === 'ready') {
      // The bindings may read attributes under other names: draw the geometry that has them.
      drawable.geometry = own.geometryFor(geometry);
    }
  }

  return <primitive object={view.root} dispose={null} />;
}
