import { createRoot, type ReconcilerRoot, type RenderProps, type RootState } from '@react-three/fiber';
import { useInsertionEffect, useLayoutEffect, useRef, type CSSProperties, type ReactNode } from 'react';
import { CAMERA } from '../core/viewConstants';
import { layoutSize } from './layoutSize';

/** Props of the canvas one viewport draws in. */
export interface SceneCanvasProps {
  /** Multisample antialiasing; read when the renderer is made. */
  antialias: boolean;
  /** The most device pixels per CSS pixel: the canvas follows `devicePixelRatio` up to this. */
  pixelRatio: number;
  /** Called once the renderer, scene and camera exist. */
  onCreated: (state: RootState) => void;
  /** The r3f scene. */
  children: ReactNode;
}

const CAMERA_PROPS = { fov: CAMERA.fov, near: CAMERA.near, far: CAMERA.far, position: [0, 0, CAMERA.distance] } as const;

const boxStyle: CSSProperties = { position: 'absolute', inset: 0 };
const canvasStyle: CSSProperties = { display: 'block' };

/**
 * A canvas drawn by an r3f root of its own (`createRoot`), on demand, with linear output and no tone mapping.
 *
 * Not r3f's `<Canvas>`, for two measured reasons (bench/README.md): `<Canvas>` registers every class of three as a
 * JSX element (`extend(THREE)`), which keeps all of three in a bundle (the standalone element) although the scene
 * only uses `<primitive>`; and it learns its size from a ResizeObserver callback, a frame after mounting, where this
 * one measures its box in the mounting commit and draws the first frame sooner. No pointer events are connected:
 * the viewport handles the pointer itself.
 */
export function SceneCanvas({ antialias, pixelRatio, onCreated, children }: SceneCanvasProps) {
  const boxRef = useRef<HTMLDivElement>(null);
  const canvasRef = useRef<HTMLCanvasElement>(null);
  const rootRef = useRef<ReconcilerRoot<HTMLCanvasElement> | null>(null);
  const latest = useRef({ antialias, pixelRatio, onCreated, children });
  latest.current = { antialias, pixelRatio, onCreated, children };
  const size = useRef({ width: 0, height: 0 });

  // Configures the root for the box's size and renders the latest children; nothing while the box has no size.
  const sync = useRef(() => {
    const box = boxRef.current;
    const canvas = canvasRef.current;
    const { width, height } = size.current;
    if (!box || !canvas || width <= 0 || height <= 0) return;
    rootRef.current ??= createRoot(canvas);
    const props: RenderProps<HTMLCanvasElement> = {
      gl: { antialias: latest.current.antialias },
      // r3f clamps devicePixelRatio into [min, max]: below 1 only when asked for less than 1.
      dpr: [Math.min(1, latest.current.pixelRatio), latest.current.pixelRatio],
      frameloop: 'demand',
      flat: true,
      linear: true,
      camera: CAMERA_PROPS as RenderProps<HTMLCanvasElement>['camera'],
      size: { width, height, top: 0, left: 0 },
      onCreated: (state) => latest.current.onCreated(state),
    };
    void rootRef.current.configure(props);
    rootRef.current.render(latest.current.children);
  });

  // The root goes only when the canvas finally leaves: insertion effects are not replayed by StrictMode, so a
  // development double mount keeps one renderer (as r3f's own <Canvas> does).
  useInsertionEffect(
    () => () => {
      const root = rootRef.current;
      rootRef.current = null;
      root?.unmount();
    },
    [],
  );

  useLayoutEffect(() => {
    const box = boxRef.current;
    if (!box) return;
    const measure = () => {
      const next = layoutSize(box);
      const changed = next.width !== size.current.width || next.height !== size.current.height;
      size.current = next;
      return changed;
    };
    measure();
    if (typeof ResizeObserver === 'undefined') return;
    const observer = new ResizeObserver(() => {
      if (measure()) sync.current();
    });
    observer.observe(box);
    return () => observer.disconnect();
  }, []);

  // Every commit: the children may be new. Runs after the measuring effect above on mount.
  useLayoutEffect(() => sync.current());

  return (
    <div ref={boxRef} style={boxStyle}>
      <canvas ref={canvasRef} style={canvasStyle} />
    </div>
  );
}
