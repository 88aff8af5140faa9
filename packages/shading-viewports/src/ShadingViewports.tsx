import {
  lazy,
  Suspense,
  useCallback,
  useEffect,
  useImperativeHandle,
  useMemo,
  useRef,
  useState,
  type CSSProperties,
  type Ref,
} from 'react';
import { useMeshGeometry } from './component/useMeshGeometry';
import { usePropsInStore } from './component/usePropsInStore';
import { useModeCheck } from './component/useModeCheck';
import { useReadiness } from './component/useReadiness';
import { useLoadOptions, useStableProps } from './component/useStableProps';
import { useStudentShaders } from './component/useStudentShaders';
import { describeProgress } from './layout/describeProgress';
import { alertStyle, arrangementStyles, keepPanelAtTopUntilUsed, shaderErrorStyle, statusStyle } from './layout/styles';
import { useArrangement } from './component/useArrangement';
import { useEmbedCode } from './component/useEmbedCode';
import { useWebGLFailure } from './component/useWebGLFailure';
import { toHex } from './core/parseColor';
import { exportViewportsPng, type ExportPngOptions, type ShadingViewportsHandle } from './export/exportPng';
import type { MeshSource } from './mesh/MeshSource';
import { InvalidPropError } from './props/InvalidPropError';
import type { TableProps } from './props/propTable';
import { resolveProps } from './props/resolveProps';
import { createShadingStore, type ShadingStore } from './store/createShadingStore';
import { describeFigure } from './viewport/figureName';
import { meshName } from './viewport/meshName';
import { Viewport } from './viewport/Viewport';

export { InvalidPropError };

// The panel comes after the first picture (below), so its code can come then too.
const ShadingPanel = lazy(() => import('./panel/ShadingPanel').then((module) => ({ default: module.ShadingPanel })));

/** Props of `<ShadingViewports>`: those of the prop table (props/propTable.ts, where each is documented), and the callbacks. */
export type ShadingViewportsProps = Omit<TableProps, 'mesh'> & {
  /**
   * The one mesh all viewports show, required: a built-in name (`'teapot'`, `'sphere'`, …), a URL (course JSON, OBJ,
   * STL, PLY, glTF/GLB, three JSON), a `File`/`Blob`, several files (`File[]`/`FileList`: a .gltf with its .bin and
   * images), an `ArrayBuffer`, a course-JSON object or a `THREE.BufferGeometry`.
   * Objects are compared by identity: keep the same object to keep the same mesh.
   */
  mesh: MeshSource;
  /**
   * Receives the handle: `toPNG(options)`, the export of all viewports as one PNG, and `embedCode(options)`, the figure
   * as it is now as an HTML tag, an iframe and JSX; default: none.
   */
  ref?: Ref<ShadingViewportsHandle>;
  /** Called each time every viewport shows the current props (when `data-ready` turns `"true"`), default: none. */
  onReady?: () => void;
  /** Called with an `Error` when the mesh cannot be loaded, a prop is invalid or a student shader fails (`error.code`), default: none. */
  onError?: (error: Error) => void;
  /** Class name of the root element, default: none. */
  className?: string;
  /** Inline style of the root element, merged over its own, default: none. */
  style?: CSSProperties;
};

/**
 * One triangle mesh in one canvas per shading model, side by side (flat, Gouraud and Phong by default), lit by one
 * point light with the course's Phong lighting model, with its own leva panel bound to the shader uniforms.
 */
export function ShadingViewports(props: ShadingViewportsProps) {
  const { onReady, onError, className, style, ref } = props;
  const { resolved: fresh, errors: propErrors } = resolveProps(props);
  // Each value keeps its identity while it draws the same, so hooks can depend on it.
  const resolved = useStableProps(fresh);
  const { models, controls, antialias, pixelRatio } = resolved;

  const [store] = useState<ShadingStore>(createShadingStore);
  const rootRef = useRef<HTMLDivElement>(null);
  const callbacks = useRef({ onReady, onError });
  callbacks.current = { onReady, onError };
  const reportError = useCallback((error: Error) => {
    const handler = callbacks.current.onError;
    if (handler) handler(error);
    else console.warn(`shading-viewports: ${error.message}`);
  }, []);

  const loadOptions = useLoadOptions(resolved);
  const meshStatus = useMeshGeometry(props.mesh, store, loadOptions, reportError);
  const webgl = useWebGLFailure(reportError);
  const { onDrawn, firstPictureShown } = useReadiness(store, rootRef, models.length, () =>
    callbacks.current.onReady?.(),
  );
  usePropsInStore(store, resolved);
  const shaderErrors = useStudentShaders(store, resolved.shaders, models, reportError);
  const modeProblem = useModeCheck(store, reportError);
  const arrangement = useArrangement(rootRef, models.length, controls);
  const layout = arrangementStyles(arrangement);
  const embedCode = useEmbedCode(store, resolved, rootRef);
  const mesh = useMemo(() => meshName(props.mesh), [props.mesh]);
  const figureName = resolved.label ?? describeFigure(models, mesh);

  const modelsRef = useRef(models);
  modelsRef.current = models;
  const toPNG = useCallback(
    (options?: ExportPngOptions) => exportViewportsPng(store, modelsRef.current, options),
    [store],
  );
  useImperativeHandle(ref, () => ({ toPNG, embedCode }), [toPNG, embedCode]);

  const propErrorText = propErrors.join('\n');
  useEffect(() => {
    if (propErrorText) reportError(new InvalidPropError(propErrorText));
  }, [propErrorText, reportError]);

  const alert = [
    propErrorText,
    meshStatus.state === 'error' ? meshStatus.error.message : '',
    modeProblem?.message ?? '',
  ]
    .filter(Boolean)
    .join('\n');
  // The leva panel comes after the first picture (bench/README.md: its render came before any GL work and delayed the
  // first frame), or at once when there is no picture to wait for (an error) or a download makes the page wait anyway.
  const panelNow =
    firstPictureShown ||
    alert !== '' ||
    Object.values(shaderErrors).some(Boolean) ||
    (meshStatus.state === 'loading' && meshStatus.progress?.phase === 'download');
  const [panelShown, setPanelShown] = useState(false);
  useEffect(() => {
    if (panelNow && !panelShown) setPanelShown(true);
  }, [panelNow, panelShown]);

  return (
    <div
      ref={rootRef}
      className={className}
      style={{ ...layout.root, ...style }}
      data-shading-viewports=""
      data-ready="false"
      data-arrangement={arrangement.kind}
      data-renderer={webgl ? 'cpu' : 'gpu'}
      role="figure"
      aria-label={figureName}
      aria-description={resolved.description}
    >
      <div style={layout.viewports}>
        {models.map((model, slot) => (
          <Viewport
            key={`${slot}:${model}`}
            model={model}
            slot={slot}
            store={store}
            onDrawn={onDrawn}
            antialias={antialias}
            pixelRatio={pixelRatio}
            cpu={webgl !== null}
            layoutStyle={layout.cell}
            background={toHex(resolved.background)}
            meshName={mesh}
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
        <div style={layout.panel} data-shading-panel="">
          <div style={layout.panelScroll} ref={keepPanelAtTopUntilUsed}>
            {(panelShown || panelNow) && (
              <Suspense fallback={null}>
                <ShadingPanel
                  store={store}
                  toPNG={toPNG}
                  onError={reportError}
                  embedCode={embedCode}
                  collapsed={arrangement.kind === 'rows'}
                  models={models}
                  label={resolved.label}
                />
              </Suspense>
            )}
          </div>
        </div>
      )}
    </div>
  );
}
