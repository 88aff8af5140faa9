import { useCallback, useRef, type Dispatch, type PointerEvent as ReactPointerEvent, type SetStateAction } from 'react';
import { Quaternion, Vector3 } from 'three';
import type { ShadingModel } from '../../models/shadingModels';
import type { LabState } from '../state/LabState';

/** Which of a model's pictures a pointer is on. */
export type PictureKind = 'student' | 'reference' | 'difference';

/** A pixel of a model's pictures, in canvas pixels. */
export type InspectedPixel = { model: ShadingModel; x: number; y: number };

/**
 * The pictures' pointer handler: a drag (mouse, pen or finger) turns the mesh in every picture at once, about the
 * axis perpendicular to the drag; a mouse hovering inspects the pixel under it, a press without a drag pins it there.
 */
export function useLabPointer(
  rotation: () => LabState['scene']['rotation'],
  setState: Dispatch<SetStateAction<LabState>>,
  setMoving: (moving: boolean) => void,
  setInspected: (pixel: InspectedPixel, by: 'hover' | 'tap') => void,
) {
  const drag = useRef<{
    id: number;
    x: number;
    y: number;
    moved: boolean;
    start: LabState['scene']['rotation'];
  } | null>(null);
  return useCallback(
    (
      model: ShadingModel,
      _kind: PictureKind,
      event: ReactPointerEvent<HTMLElement>,
      size: { width: number; height: number },
    ) => {
      const box = event.currentTarget.getBoundingClientRect();
      const pixel = () => ({
        model,
        x: Math.min(size.width - 1, Math.max(0, Math.floor(((event.clientX - box.left) / box.width) * size.width))),
        y: Math.min(size.height - 1, Math.max(0, Math.floor(((event.clientY - box.top) / box.height) * size.height))),
      });
      const current = drag.current;
      if (event.type === 'pointerdown') {
        event.currentTarget.setPointerCapture?.(event.pointerId);
        drag.current = { id: event.pointerId, x: event.clientX, y: event.clientY, moved: false, start: rotation() };
        return;
      }
      if (event.type === 'pointermove') {
        if (!current || current.id !== event.pointerId) {
          if (event.pointerType === 'mouse') setInspected(pixel(), 'hover');
          return;
        }
        const dx = event.clientX - current.x;
        const dy = event.clientY - current.y;
        if (!current.moved && Math.hypot(dx, dy) < 4) return;
        if (!current.moved) setMoving(true);
        current.moved = true;
        // A drag across the picture's width turns the mesh half a turn, about the axis perpendicular to the drag.
        const angle = (Math.PI * Math.hypot(dx, dy)) / Math.max(1, box.width);
        const turn = new Quaternion().setFromAxisAngle(new Vector3(dy, dx, 0).normalize(), angle);
        const [x, y, z, w] = current.start;
        const rotation = turn.multiply(new Quaternion(x, y, z, w)).normalize();
        setState((old) => ({
          ...old,
          scene: { ...old.scene, rotation: [rotation.x, rotation.y, rotation.z, rotation.w] },
        }));
        return;
      }
      if (event.type === 'pointerup' || event.type === 'pointercancel') {
        if (current && !current.moved && event.type === 'pointerup') setInspected(pixel(), 'tap');
        if (current?.moved) setMoving(false);
        drag.current = null;
      }
    },
    [rotation, setState, setMoving, setInspected],
  );
}

const KEY_TURNS: Readonly<Record<string, [number, number]>> = {
  ArrowLeft: [0, -1],
  ArrowRight: [0, 1],
  ArrowUp: [-1, 0],
  ArrowDown: [1, 0],
};

/**
 * The keyboard's turn of a focused picture (Shift and an arrow key; the arrows alone move the inspector's cursor): each turns the mesh 5° about the screen's vertical (left, right)
 * or horizontal axis (up, down), in every picture at once. Returns whether the key was one of them.
 */
export function turnByKey(key: string, setState: Dispatch<SetStateAction<LabState>>): boolean {
  const axis = KEY_TURNS[key];
  if (!axis) return false;
  const turn = new Quaternion().setFromAxisAngle(new Vector3(axis[0], axis[1], 0), (5 * Math.PI) / 180);
  setState((old) => {
    const [x, y, z, w] = old.scene.rotation;
    const rotation = turn
      .clone()
      .multiply(new Quaternion(x, y, z, w))
      .normalize();
    return { ...old, scene: { ...old.scene, rotation: [rotation.x, rotation.y, rotation.z, rotation.w] } };
  });
  return true;
}
