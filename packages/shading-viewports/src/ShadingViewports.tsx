import { useCallback, useEffect, useImperativeHandle, useRef, useState, type CSSProperties, type Ref } from 'react';
import { useMeshGeometry } from './component/useMeshGeometry';
import { usePropsInStore } from './component/usePropsInStore';
import { usePointCloudCheck } from './component/usePointCloudCheck';
import { useReadiness } from './component/useReadiness';
import { useShadingUniforms } from './component/useShadingUniforms';
import { useLoadOptions, useStableProps } from './component/useStableProps';
import { useStudentShaders } from './component/useStudentShaders';
import { describeProgress } from './component/describeProgress';
import { alertStyle, keepPanelAtTopUntilUsed, panelScrollStyle, panelStyle, rootStyle, shaderErrorStyle, statusStyle, viewportsStyle } from './component/styles';
import { toHex } from './core/parseColor';
import { downloadBlob, exportViewportsPng, type ExportPngOptions, type ShadingViewportsHandle } from './export/exportPng';
import type { MeshSource } from './mesh/loadMesh';
import { ShadingPanel } from './panel/ShadingPanel';
import { InvalidPropError } from './props/InvalidPropError';
import type { TableProps } from './props/propTable';
import { resolveProps } from './props/resolveProps';
import { createShadingStore, type ShadingStore } from './store/createShadingStore';
import { Viewport } from './viewport/Viewport';

export { InvalidPropError };

/** Props of `<ShadingViewports>`: those of the prop table (props/propTable.ts, where each is documented), and the callbacks. */
export type ShadingViewportsProps = Omit<TableProps, 'mesh'> & {
  /**
   * The one mesh all viewports show, required: a built-in name (`'teapot'`, `'sphere'`, …), a URL (course JSON, OBJ,
   * STL, PLY, glTF/GLB, three JSON), a `File`/`Blob`, several files (`File[]`/`FileList`: a .gltf with its .bin and
   * images), an `ArrayBuffer`, a course-JSON object or a `THREE.BufferGeometry`.
   * Objects are compared by identity: keep the same object to keep the same mesh.
   */
  mesh: MeshSource;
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
  const { models, controls, antialias } = resolved;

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
  const uniforms = useShadingUniforms(store);
  const { onDrawn, firstPictureShown } = useReadiness(store, rootRef, models.length, () => callbacks.current.onReady?.());
  usePropsInStore(store, resolved);
  const shaderErrors = useStudentShaders(store, resolved.shaders, reportError);
  const pointCloud = usePointCloudCheck(store, reportError);

  const modelsRef = useRef(models);
  modelsRef.current = models;
  const toPNG = useCallback((options?: ExportPngOptions) => exportViewportsPng(store, modelsRef.current, options), [store]);
  useImperativeHandle(ref, () => ({ toPNG }), [toPNG]);
  const downloadPng = useCallback(() => {
    toPNG().then((blob) => downloadBlob(blob, 'shading-viewports.png'), reportError);
  }, [toPNG, reportError]);

  const propErrorText = propErrors.join('\n');
  useEffect(() => {
    if (propErrorText) reportError(new InvalidPropError(propErrorText));
  }, [propErrorText, reportError]);

  const alert = [propErrorText, meshStatus.state === 'error' ? meshStatus.error.message : '', pointCloud?.message ?? ''].filter(Boolean).join('\n');
  // The leva panel comes after the first picture (bench/README.md: its render came before any GL work and delayed the
  // first frame), or at once when there is no picture to wait for (an error) or a download makes the page wait anyway.
  const panelNow =
    firstPictureShown || alert !== '' || Object.values(shaderErrors).some(Boolean) || (meshStatus.state === 'loading' && meshStatus.progress?.phase === 'download');
  const [panelShown, setPanelShown] = useState(false);
  useEffect(() => {
    if (panelNow && !panelShown) setPanelShown(true);
  }, [panelNow, panelShown]);

  return (
    <div ref={rootRef} className={className} style={{ ...rootStyle, ...style }} data-shading-viewports="" data-ready="false">
      <div style={viewportsStyle}>
        {models.map((model, slot) => (
          <Viewport
            key={`${slot}:${model}`}
            model={model}
            slot={slot}
            store={store}
            uniforms={uniforms}
            onDrawn={onDrawn}
            antialias={antialias}
            background={toHex(resolved.background)}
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
            {(panelShown || panelNow) && <ShadingPanel store={store} onExport={downloadPng} models={models} />}
          </div>
        </div>
      )}
    </div>
  );
}
