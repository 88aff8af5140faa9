import { createStore } from 'zustand/vanilla';
import { Quaternion, Vector3, type BufferGeometry } from 'three';
import { buildEdgeGeometry, buildPointGeometry, type RenderMode } from '../mesh/modes/modeGeometry';
import { PROP_TABLE, STORE_PROP_NAMES, type StoreProps } from '../props/propTable';
import type { RotationState } from '../props/viewportProps';
import type { ShaderCompileError } from '../programs/ShaderCompileError';
import type { ShadingModel } from '../models/shadingModels';
import type { PreparedShader } from '../programs/studentShaders';

/** The geometry every viewport draws, with the transform that centres it and scales it to a unit bounding sphere. */
export interface NormalizedMesh {
  geometry: BufferGeometry;
  center: Vector3;
  scale: number;
  /** The same vertices drawn as lines (each edge once) or points (each vertex once), built when first needed. */
  lines?: BufferGeometry;
  points?: BufferGeometry;
}

/**
 * The geometry a mode draws: the mesh's own for triangles and colours; its lines (each edge once) or points (each
 * vertex once), built on first use and kept on the mesh, which all viewports of the instance share: the first canvas
 * to draw a mode builds it for all.
 */
export function modeGeometry(mesh: NormalizedMesh, mode: RenderMode): BufferGeometry {
  if (mode === 'triangles' || mode === 'colors') return mesh.geometry;
  if (mode === 'lines') return (mesh.lines ??= buildEdgeGeometry(mesh.geometry));
  return (mesh.points ??= buildPointGeometry(mesh.geometry));
}

/** Frees a mesh's geometries, in every canvas at once. */
export function disposeNormalizedMesh(mesh: NormalizedMesh): void {
  mesh.geometry.dispose();
  mesh.lines?.dispose();
  mesh.points?.dispose();
}

/**
 * What all viewports of one instance draw: the props the table puts in the store (resolved), the mesh, each viewport's
 * rotation, the student shaders; `version` counts every change, so a frame can say what it showed.
 */
export interface ShadingState extends StoreProps {
  mesh: NormalizedMesh | null;
  /** True while the current `mesh` prop has not been shown yet (loading, or failed). */
  meshPending: boolean;
  /** One rotation per viewport slot (left to right). */
  rotations: Quaternion[];
  /** The user's own shaders (the `shaders` prop), ready to compile; a model not listed uses ours. */
  studentShaders: Partial<Record<ShadingModel, PreparedShader>>;
  /** Why a model's student shader cannot run; its viewports show this instead of the mesh. */
  shaderErrors: Partial<Record<ShadingModel, ShaderCompileError>>;
  /** True while the code that prepares the `shaders` prop is loading: no frame shows the props until it has run. */
  shadersPending: boolean;
  version: number;
}

/** A viewport's picture read back: RGBA, 8 bits a channel, the top row first. */
export interface CapturedImage {
  width: number;
  height: number;
  data: Uint8ClampedArray;
  /** Image pixels per CSS pixel of the viewport (the canvas's pixel ratio times the capture's scale). */
  pixelRatio: number;
}

/** Draws a viewport again, `scale` times its canvas resolution, and reads it back in the same task. */
export type ViewportCapture = (scale: number) => CapturedImage;

/** The visual fields a caller may change; each change bumps `version`. */
export type ShadingChange = Partial<Omit<ShadingState, 'version' | 'rotations'>>;

/** One instance's store and the operations on it. */
export interface ShadingStore {
  getState(): ShadingState;
  subscribe(listener: (state: ShadingState, previous: ShadingState) => void): () => void;
  /** Applies a change and bumps the version. */
  change(values: ShadingChange): void;
  /** Rotates viewport `slot` by `delta` (applied in view space); every viewport follows when linked. */
  rotate(slot: number, delta: Quaternion): void;
  /** Puts viewport `slot` (all of them when linked) back to the initial view. */
  resetRotation(slot: number): void;
  /** Registers the capture function of the canvas showing `slot`; returns the function that unregisters it. */
  registerCapture(slot: number, capture: ViewportCapture): () => void;
  /** The capture function of `slot`, or undefined while that viewport has no canvas. */
  captureOf(slot: number): ViewportCapture | undefined;
}

const MAX_SLOTS = 16;

/** Each slot's rotation as the `rotation` prop starts it (slots past the models start unrotated). */
function startingRotations(rotation: RotationState, models: readonly ShadingModel[]): Quaternion[] {
  return Array.from({ length: MAX_SLOTS }, (_, slot) => {
    const model = models[slot];
    const q = model ? rotation[model] : undefined;
    return q ? new Quaternion(...q) : new Quaternion();
  });
}

/** Creates the store shared by the canvases of one `<ShadingViewports>` instance. */
export function createShadingStore(): ShadingStore {
  const defaults = Object.fromEntries(
    STORE_PROP_NAMES.map((name) => [name, PROP_TABLE[name].default]),
  ) as unknown as StoreProps;
  const store = createStore<ShadingState>(() => ({
    ...defaults,
    mesh: null,
    meshPending: true,
    rotations: startingRotations(defaults.rotation, defaults.models),
    studentShaders: {},
    shaderErrors: {},
    shadersPending: false,
    version: 0,
  }));

  const setRotations = (slot: number, next: (current: Quaternion) => Quaternion) => {
    const { rotations, linked, version } = store.getState();
    const updated = rotations.slice();
    const rotated = next(rotations[slot] ?? new Quaternion());
    if (linked) updated.fill(rotated);
    else updated[slot] = rotated;
    store.setState({ rotations: updated, version: version + 1 });
  };

  // Not part of the state: a canvas that is mounted again registers again, and nothing is drawn from these.
  const captures = new Map<number, ViewportCapture>();

  return {
    getState: store.getState,
    subscribe: store.subscribe,
    change: (values) => {
      const state = store.getState();
      // A new `rotation` prop puts every viewport at its model's starting rotation.
      const rotations = values.rotation
        ? { rotations: startingRotations(values.rotation ?? state.rotation, values.models ?? state.models) }
        : {};
      store.setState({ ...values, ...rotations, version: state.version + 1 });
    },
    rotate: (slot, delta) => setRotations(slot, (current) => delta.clone().multiply(current).normalize()),
    resetRotation: (slot) => {
      const { rotation, models } = store.getState();
      setRotations(slot, () => startingRotations(rotation, models)[slot] ?? new Quaternion());
    },
    registerCapture: (slot, capture) => {
      captures.set(slot, capture);
      // A canvas unmounting after its replacement mounted must not remove the replacement's function.
      return () => {
        if (captures.get(slot) === capture) captures.delete(slot);
      };
    },
    captureOf: (slot) => captures.get(slot),
  };
}
