import { LevaPanel, useCreateStore } from 'leva';
import { useCallback, useEffect, useLayoutEffect, useMemo, useRef, useState, type CSSProperties } from 'react';
import { Vector3 } from 'three';
import { createShadingStore, type ShadingStore } from './createShadingStore';
import type { MaterialPresetName } from './materialPresets';
import type { LoadMeshOptions, MeshFormat, MeshSource } from './mesh/loadMesh';
import { buildEdgeGeometry, buildPointGeometry, type RenderMode } from './modeGeometry';
import { toHex } from './parseColor';
import { resolveProps, type LightInput, type MaterialInput, type NormalMatrixMode } from './resolveProps';
import type { ShadingModel } from './shadingModels';
import { createShadingUniforms, writeShadingUniforms } from './shadingUniforms';
import { controlValuesFor, useShadingControls } from './useShadingControls';
import { useMeshGeometry, type MeshProgress } from './useMeshGeometry';
import { Viewport } from './Viewport';

/** Props of `<ShadingViewports>`. */
export interface ShadingViewportsProps {
  /**
   * The one mesh all viewports show, required: a built-in name (`'teapot'`, `'sphere'`, …), a URL (course JSON, OBJ,
   * STL, PLY, glTF/GLB, three JSON), a `File`/`Blob`, an `ArrayBuffer`, a course-JSON object or a `THREE.BufferGeometry`.
   * Objects are compared by identity: keep the same object to keep the same mesh.
   */
  mesh: MeshSource;
  /** File format, when neither the URL's extension nor the content tells it, default: detected. */
  format?: MeshFormat;
  /** How the mesh is drawn: `'triangles'`, `'lines'` (each edge once) or `'points'` (each vertex once), default: `'triangles'`. */
  mode?: RenderMode;
  /** Size of a point in `'points'` mode, in CSS pixels, default: 4. */
  pointSize?: number;
  /** Non-uniform scale `[sx, sy, sz]` of the normalised model (for the normal-matrix lesson), default: `[1, 1, 1]`. */
  scale?: readonly [number, number, number];
  /** Matrix for normals: `'inverse-transpose'` (right) or `'model-view'` (the classic mistake), default: `'inverse-transpose'`. */
  normalMatrix?: NormalMatrixMode;
  /** Faces meeting at more than this angle (degrees) keep a hard edge when normals are computed, default: 60. */
  creaseAngle?: number;
  /** Compute normals even when the file has them, default: false. */
  recomputeNormals?: boolean;
  /** A mesh with more triangles is refused (`MESH_TOO_LARGE`) before it is read into memory, default: 5 000 000. */
  maxTriangles?: number;
  /** One viewport per entry, left to right, default: `['flat', 'gouraud', 'phong']`. */
  models?: readonly ShadingModel[];
  /** Point light in world space, default: `{ position: [3, 4, 5], color: '#ffffff' }`. */
  light?: LightInput;
  /** A preset name or `{ ambient, diffuse, specular, shininess }`, default: `'gold'`. */
  material?: MaterialPresetName | MaterialInput;
  /** Camera zoom shared by all viewports (2 = twice as large), default: 1. */
  zoom?: number;
  /** When true a drag in one viewport rotates all of them; when false only its own, default: false. */
  linked?: boolean;
  /** Shows the instance's own leva panel, default: true. */
  controls?: boolean;
  /** Clear colour of the canvases, any CSS colour, default: `'#262626'` (a dark grey). */
  background?: string;
  /** Multisample antialiasing of the canvases, default: true. */
  antialias?: boolean;
  /** Called each time every viewport shows the current props (when `data-ready` turns `"true"`), default: none. */
  onReady?: () => void;
  /** Called with an `Error` when the mesh cannot be loaded or a prop is invalid, default: none. */
  onError?: (error: Error) => void;
  /** Class name of the root element, default: none. */
  className?: string;
  /** Inline style of the root element, merged over its own, default: none. */
  style?: CSSProperties;
}

/** An invalid prop value; `code` is always `'PROP_INVALID'`. */
export class InvalidPropError extends Error {
  /** Stable error code. */
  readonly code = 'PROP_INVALID' as const;
  override readonly name = 'InvalidPropError';
}

const rootStyle: CSSProperties = {
  display: 'flex',
  alignItems: 'stretch',
  width: '100%',
  height: '100%',
  minWidth: 0,
  boxSizing: 'border-box',
  position: 'relative',
  font: '13px/1.4 system-ui, sans-serif',
};
const viewportsStyle: CSSProperties = {
  flex: '1 1 auto',
  minWidth: 0,
  display: 'grid',
  gridAutoFlow: 'column',
  gridAutoColumns: 'minmax(0, 1fr)',
  gap: 2,
  alignSelf: 'flex-start',
  height: '100%',
  position: 'relative',
};
const panelStyle: CSSProperties = { flex: '0 0 280px', position: 'relative', minHeight: 0 };
// Narrower inputs than leva's default leave room for labels such as "light color".
const panelTheme = { sizes: { controlWidth: '150px' } };
const panelScrollStyle: CSSProperties = { position: 'absolute', inset: 0, overflowY: 'auto' };
const overlayStyle: CSSProperties = {
  position: 'absolute',
  left: 8,
  right: 8,
  bottom: 8,
  padding: '8px 10px',
  borderRadius: 4,
  whiteSpace: 'pre-wrap',
  zIndex: 1,
};
const alertStyle: CSSProperties = { ...overlayStyle, background: '#5c1a1a', color: '#ffe9e9', border: '1px solid #e06666' };
const statusStyle: CSSProperties = { ...overlayStyle, background: 'rgba(0, 0, 0, 0.6)', color: '#eee', pointerEvents: 'none' };

function megabytes(bytes: number): string {
  return `${(bytes / 1e6).toFixed(bytes < 1e7 ? 1 : 0)} MB`;
}

/** The loading line: bytes while downloading, then the parsing step. */
function describeProgress(progress: MeshProgress | undefined): string {
  if (!progress) return 'Loading mesh…';
  if (progress.phase === 'parse') return 'Reading the mesh…';
  if (progress.total) return `Downloading mesh: ${megabytes(progress.loaded)} of ${megabytes(progress.total)} (${Math.round((100 * progress.loaded) / progress.total)} %)`;
  return `Downloading mesh: ${megabytes(progress.loaded)}`;
}

/**
 * One triangle mesh in one canvas per shading model, side by side (flat, Gouraud and Phong by default), lit by one
 * point light with the course's Phong lighting model, with its own leva panel bound to the shader uniforms.
 */
export function ShadingViewports(props: ShadingViewportsProps) {
  const { mesh, linked = false, controls = true, antialias = true, onReady, onError, className, style } = props;
  const { format, creaseAngle, recomputeNormals, maxTriangles } = props;
  const { resolved, errors: propErrors } = resolveProps(props);
  const modelsKey = resolved.models.join(',');

  const [store] = useState<ShadingStore>(createShadingStore);
  const uniforms = useMemo(createShadingUniforms, []);
  const rootRef = useRef<HTMLDivElement>(null);
  const callbacks = useRef({ onReady, onError });
  callbacks.current = { onReady, onError };

  const reportError = useCallback((error: Error) => {
    const handler = callbacks.current.onError;
    if (handler) handler(error);
    else console.warn(`shading-viewports: ${error.message}`);
  }, []);
  const loadOptions = useMemo(() => {
    const options: Omit<LoadMeshOptions, 'signal'> = {};
    if (format !== undefined) options.format = format;
    if (creaseAngle !== undefined) options.creaseAngle = creaseAngle;
    if (recomputeNormals !== undefined) options.recomputeNormals = recomputeNormals;
    if (maxTriangles !== undefined) options.maxTriangles = maxTriangles;
    return options;
  }, [format, creaseAngle, recomputeNormals, maxTriangles]);
  const meshStatus = useMeshGeometry(mesh, store, loadOptions, reportError);

  // Readiness: each canvas reports the store version of its last frame; the root is ready when all of them have
  // drawn the latest version of a mesh that is not pending.
  const drawn = useRef<number[]>([]);
  const slotCount = useRef(resolved.models.length);
  const ready = useRef(false);
  const updateReady = useCallback(() => {
    const state = store.getState();
    let now = !state.meshPending && state.mesh !== null;
    for (let slot = 0; now && slot < slotCount.current; slot++) now = drawn.current[slot] === state.version;
    if (now === ready.current) return;
    ready.current = now;
    rootRef.current?.setAttribute('data-ready', String(now));
    if (now) callbacks.current.onReady?.();
  }, [store]);
  const onDrawn = useCallback(
    (slot: number, version: number) => {
      drawn.current[slot] = version;
      updateReady();
    },
    [updateReady],
  );
  useLayoutEffect(() => {
    // Lines and points share the triangles' vertices; their index (or none) is built once, when first drawn.
    const provideModeGeometry = () => {
      const { mesh: current, mode } = store.getState();
      if (!current || mode === 'triangles' || current[mode]) return;
      const built = mode === 'lines' ? buildEdgeGeometry(current.geometry) : buildPointGeometry(current.geometry);
      store.change({ mesh: { ...current, [mode]: built } });
    };
    writeShadingUniforms(uniforms, store.getState());
    provideModeGeometry();
    return store.subscribe((state, previous) => {
      if (state.version === previous.version) return;
      writeShadingUniforms(uniforms, state);
      provideModeGeometry();
      updateReady();
    });
  }, [store, uniforms, updateReady]);

  const levaStore = useCreateStore();
  const setControls = useShadingControls(store, levaStore, controlValuesFor(resolved, linked));

  // Props flow into the store (and the panel follows) in the commit that changes them, so `data-ready` is
  // "false" before any frame of the old props can be taken for the new ones.
  const { lightPosition, lightColor, material, materialName, zoom, background, mode, normalMatrix, pointSize } = resolved;
  const [lx, ly, lz] = lightPosition;
  const [sx, sy, sz] = resolved.scale;
  const backgroundHex = toHex(background);
  const lightColorHex = toHex(lightColor);
  const materialKey = JSON.stringify(material);
  const firstCommit = useRef(true);
  useLayoutEffect(() => {
    slotCount.current = modelsKey.split(',').length;
    store.change({
      lightPosition: new Vector3(lx, ly, lz),
      lightColor,
      material,
      zoom,
      background,
      linked,
      mode,
      pointSize,
      normalMatrix,
      scale: new Vector3(sx, sy, sz),
    });
    if (!firstCommit.current) setControls(controlValuesFor(resolved, linked));
    firstCommit.current = false;
    // `material`, `lightColor` and `background` are new objects each render; their keys say when they changed.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [store, modelsKey, lx, ly, lz, lightColorHex, materialKey, materialName, zoom, backgroundHex, linked, mode, pointSize, normalMatrix, sx, sy, sz, setControls]);

  const propErrorText = propErrors.join('\n');
  useEffect(() => {
    if (propErrorText) reportError(new InvalidPropError(propErrorText));
  }, [propErrorText, reportError]);

  const alert = [propErrorText, meshStatus.state === 'error' ? meshStatus.error.message : ''].filter(Boolean).join('\n');

  return (
    <div ref={rootRef} className={className} style={{ ...rootStyle, ...style }} data-shading-viewports="" data-ready="false">
      <div style={viewportsStyle}>
        {resolved.models.map((model, slot) => (
          <Viewport
            key={`${slot}:${model}`}
            model={model}
            slot={slot}
            store={store}
            uniforms={uniforms}
            onDrawn={onDrawn}
            antialias={antialias}
            background={backgroundHex}
          />
        ))}
        {alert && (
          <div role="alert" style={alertStyle}>
            {alert}
          </div>
        )}
        {!alert && meshStatus.state === 'loading' && (
          <div role="status" style={statusStyle} data-shading-progress="">
            {describeProgress(meshStatus.progress)}
          </div>
        )}
      </div>
      {controls && (
        <div style={panelStyle} data-shading-panel="">
          <div style={panelScrollStyle}>
            <LevaPanel store={levaStore} fill flat theme={panelTheme} titleBar={{ title: 'Shading', drag: false, filter: false }} />
          </div>
        </div>
      )}
    </div>
  );
}
