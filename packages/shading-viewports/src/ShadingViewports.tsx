import {
  startTransition,
  useCallback,
  useEffect,
  useImperativeHandle,
  useLayoutEffect,
  useMemo,
  useRef,
  useState,
  useSyncExternalStore,
  type CSSProperties,
  type Ref,
} from 'react';
import { Vector3 } from 'three';
import { createShadingStore, type ShadingChange, type ShadingStore } from './store/createShadingStore';
import type { DebugInput } from './core/debugViews';
import { downloadBlob, exportViewportsPng, type ExportPngOptions, type ShadingViewportsHandle } from './export/exportPng';
import type { MaterialPresetName } from './core/materialPresets';
import type { LoadMeshOptions, MeshFormat, MeshSource } from './mesh/loadMesh';
import { buildEdgeGeometry, buildPointGeometry, type RenderMode } from './mesh/modeGeometry';
import { toHex } from './core/parseColor';
import { resolveProps, type LightInput, type MaterialInput, type NormalMatrixMode } from './props/resolveProps';
import { ShaderCompileError } from './programs/ShaderCompileError';
import type { ShaderPair } from './programs/shaderSources';
import { SHADING_MODELS, type ShadingModel } from './core/shadingModels';
import { prepareStudentShader, type PreparedShader } from './programs/studentShaders';
import { createShadingUniforms, writeShadingUniforms } from './store/shadingUniforms';
import { controlValuesFor } from './panel/useShadingControls';
import { ShadingPanel } from './panel/ShadingPanel';
import { useMeshGeometry, type MeshProgress } from './component/useMeshGeometry';
import { Viewport } from './viewport/Viewport';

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
  /**
   * Debug views per model, e.g. `{ phong: { normals: true, wireframe: true, light: true } }`: the eye-space normal as
   * colour instead of the lighting, the edges over the mesh, the light as a marker; default: all off.
   */
  debug?: DebugInput;
  /**
   * The user's own GLSL for some models, e.g. `{ phong: { vertexShader, fragmentShader } }`, compiled with the same
   * prefix, uniforms and includes as ours (see "Student shaders" in the README), default: the built-in shaders.
   */
  shaders?: Partial<Record<ShadingModel, ShaderPair>>;
  /** Receives the handle with `toPNG(options)`, the export of all viewports as one PNG, default: none. */
  ref?: Ref<ShadingViewportsHandle>;
  /** Called each time every viewport shows the current props (when `data-ready` turns `"true"`), default: none. */
  onReady?: () => void;
  /** Called with an `Error` when the mesh cannot be loaded, a prop is invalid or a student shader fails (`error.code`), default: none. */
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
const panelScrollStyle: CSSProperties = { position: 'absolute', inset: 0, overflowY: 'auto', overflowAnchor: 'none' };

/**
 * leva scrolls its content into view when it opens on mount (`scrollIntoView` in its toggle), which in our scroll box
 * hides the panel's title bar, and with it the collapse chevron. Until the user touches the panel, keep it at the top.
 */
function keepPanelAtTopUntilUsed(box: HTMLDivElement | null) {
  if (!box) return;
  let used = false;
  const markUsed = () => (used = true);
  for (const type of ['wheel', 'pointerdown', 'keydown', 'touchstart']) box.addEventListener(type, markUsed, { passive: true, once: true });
  box.addEventListener('scroll', () => {
    if (!used && box.scrollTop !== 0) box.scrollTop = 0;
  });
}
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
const shaderErrorStyle: CSSProperties = {
  position: 'absolute',
  left: 6,
  right: 6,
  top: 26,
  bottom: 6,
  margin: 0,
  padding: '6px 8px',
  overflow: 'auto',
  borderRadius: 4,
  background: 'rgba(60, 12, 12, 0.94)',
  color: '#ffe9e9',
  border: '1px solid #e06666',
  font: '11px/1.35 ui-monospace, SFMono-Regular, Menlo, Consolas, monospace',
  whiteSpace: 'pre-wrap',
  overflowWrap: 'anywhere',
  cursor: 'text',
  zIndex: 1,
};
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
  const { mesh, linked = false, controls = true, antialias = true, onReady, onError, className, style, ref } = props;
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
  // The leva panel is rendered after the first picture (bench/README.md: its render came before any GL work and
  // delayed the first frame); its column is laid out from the start, so nothing moves when it appears.
  const [panelShown, setPanelShown] = useState(false);
  const firstPicture = useRef(false);
  const updateReady = useCallback(() => {
    const state = store.getState();
    let now = !state.meshPending && state.mesh !== null;
    for (let slot = 0; now && slot < slotCount.current; slot++) now = drawn.current[slot] === state.version;
    if (now === ready.current) return;
    ready.current = now;
    rootRef.current?.setAttribute('data-ready', String(now));
    if (now) {
      // Once: later frames (a drag turns ready off and on each frame) have nothing to ask of React.
      if (!firstPicture.current) startTransition(() => setPanelShown(true));
      firstPicture.current = true;
      callbacks.current.onReady?.();
    }
  }, [store]);
  const onDrawn = useCallback(
    (slot: number, version: number) => {
      drawn.current[slot] = version;
      updateReady();
    },
    [updateReady],
  );
  useLayoutEffect(() => {
    // Lines and points share the triangles' vertices; their index (or none) is built once, when first drawn. The
    // wireframe overlay draws the lines' index too.
    const provideModeGeometry = () => {
      const { mesh: current, mode, debug } = store.getState();
      if (!current) return;
      const lines = mode === 'lines' || SHADING_MODELS.some((model) => debug[model].wireframe);
      const points = mode === 'points';
      if ((!lines || current.lines) && (!points || current.points)) return;
      const built = { ...current };
      if (lines && !built.lines) built.lines = buildEdgeGeometry(current.geometry);
      if (points && !built.points) built.points = buildPointGeometry(current.geometry);
      store.change({ mesh: built });
    };
    writeShadingUniforms(uniforms, store.getState());
    provideModeGeometry();
    return store.subscribe((state, previous) => {
      if (state.version === previous.version) return;
      writeShadingUniforms(uniforms, state);
      provideModeGeometry();
      updateReady();
      // A student shader that failed (found by its canvas while drawing, or an unknown include): onError once per
      // failure, outside three's render.
      for (const model of SHADING_MODELS) {
        const error = state.shaderErrors[model];
        if (error && error !== previous.shaderErrors[model]) queueMicrotask(() => reportError(error));
      }
    });
  }, [store, uniforms, updateReady, reportError]);

  const modelsRef = useRef(resolved.models);
  modelsRef.current = resolved.models;
  const toPNG = useCallback((options?: ExportPngOptions) => exportViewportsPng(store, modelsRef.current, options), [store]);
  useImperativeHandle(ref, () => ({ toPNG }), [toPNG]);
  const downloadPng = useCallback(() => {
    toPNG().then((blob) => downloadBlob(blob, 'shading-viewports.png'), reportError);
  }, [toPNG, reportError]);

  // Props flow into the store (and the panel follows) in the commit that changes them, so `data-ready` is
  // "false" before any frame of the old props can be taken for the new ones.
  const { lightPosition, lightColor, material, materialName, zoom, background, mode, normalMatrix, pointSize } = resolved;
  const [lx, ly, lz] = lightPosition;
  const [sx, sy, sz] = resolved.scale;
  const backgroundHex = toHex(background);
  const lightColorHex = toHex(lightColor);
  const materialKey = JSON.stringify(material);
  const debugKey = JSON.stringify(resolved.debug);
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
      debug: JSON.parse(debugKey) as ShadingChange['debug'],
    });
    // `material`, `lightColor` and `background` are new objects each render; their keys say when they changed.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [store, modelsKey, lx, ly, lz, lightColorHex, materialKey, materialName, zoom, backgroundHex, linked, mode, pointSize, normalMatrix, sx, sy, sz, debugKey]);

  // Student shaders: prepared (our includes resolved) when their text changes; a new text clears the old failure, and
  // an unknown include is a failure at once. Compile and link errors are found by the canvases.
  const shadersKey = JSON.stringify(resolved.shaders);
  const prepared = useMemo(() => {
    const result: Partial<Record<ShadingModel, PreparedShader | ShaderCompileError>> = {};
    for (const [model, pair] of Object.entries(JSON.parse(shadersKey) as Record<ShadingModel, ShaderPair>)) {
      result[model as ShadingModel] = prepareStudentShader(model as ShadingModel, pair);
    }
    return result;
  }, [shadersKey]);
  useLayoutEffect(() => {
    const studentShaders: Partial<Record<ShadingModel, PreparedShader>> = {};
    const shaderErrors: Partial<Record<ShadingModel, ShaderCompileError>> = {};
    for (const [model, result] of Object.entries(prepared) as [ShadingModel, PreparedShader | ShaderCompileError][]) {
      if (result instanceof ShaderCompileError) shaderErrors[model] = result;
      else studentShaders[model] = result;
    }
    store.change({ studentShaders, shaderErrors });
  }, [store, prepared]);

  // A failed student shader's message goes inside its own viewport's [data-shading] element.
  const shaderErrorsNow = useCallback(() => store.getState().shaderErrors, [store]);
  const shaderErrors = useSyncExternalStore(store.subscribe, shaderErrorsNow, shaderErrorsNow);

  const propErrorText = propErrors.join('\n');
  useEffect(() => {
    if (propErrorText) reportError(new InvalidPropError(propErrorText));
  }, [propErrorText, reportError]);

  const alert = [propErrorText, meshStatus.state === 'error' ? meshStatus.error.message : ''].filter(Boolean).join('\n');
  // No first picture to wait for (an error), or a download where the page waits anyway: the panel comes now.
  const panelNow = panelShown || alert !== '' || Object.values(shaderErrors).some(Boolean) || meshStatus.state === 'error' || (meshStatus.state === 'loading' && meshStatus.progress?.phase === 'download');
  useEffect(() => {
    if (panelNow && !panelShown) setPanelShown(true);
  }, [panelNow, panelShown]);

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
            overlay={
              shaderErrors[model] && (
                <pre role="alert" style={shaderErrorStyle} data-shading-error={shaderErrors[model].stage}>
                  {shaderErrors[model].message}
                </pre>
              )
            }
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
          <div style={panelScrollStyle} ref={keepPanelAtTopUntilUsed}>
            {panelNow && <ShadingPanel store={store} values={controlValuesFor(resolved, linked)} onExport={downloadPng} models={resolved.models} />}
          </div>
        </div>
      )}
    </div>
  );
}
