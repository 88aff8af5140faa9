import { useCallback, useState } from 'react';
import type { ShadingModel } from '../../models/shadingModels';
import type { LabReferences } from '../run/labReferences';
import type { ModelRuns } from '../run/ModelRun';
import type { InspectedPixel } from '../scene/useLabPointer';
import { inspectLabPixel, type LabInspection } from './inspectLabPixel';

/** How a pixel came to be inspected: a mouse hovering follows it until a pin; a tap or click pins it. */
export type PointedBy = 'hover' | 'tap';

const STEPS: Readonly<Record<string, [number, number]>> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, -1],
  ArrowDown: [0, 1],
};

/**
 * The pixel pointed at and what the inspector shows for it. A hovering mouse moves it unless it is pinned; a tap or a
 * click pins it there. On a focused picture the arrow keys move it a pixel (Ctrl: 10 pixels), Enter pins or unpins it,
 * Escape unpins it.
 */
export function useInspection(runs: ModelRuns, references: LabReferences) {
  const [inspected, setInspected] = useState<InspectedPixel | null>(null);
  const [pinned, setPinned] = useState(false);
  const inspection: LabInspection | null = inspected
    ? inspectLabPixel(inspected.model, inspected.x, inspected.y, runs[inspected.model], references)
    : null;

  const point = useCallback(
    (pixel: InspectedPixel, by: PointedBy) => {
      if (by === 'tap') {
        setPinned(true);
        setInspected(pixel);
      } else if (!pinned) setInspected(pixel);
    },
    [pinned],
  );

  /** A key on a focused picture of `model` (canvas of `size`); true when the cursor used it. */
  const onCursorKey = useCallback(
    (model: ShadingModel, key: { key: string; ctrlKey: boolean }, size: { width: number; height: number }) => {
      if (key.key === 'Enter') {
        if (!inspected || inspected.model !== model)
          setInspected({ model, x: Math.floor(size.width / 2), y: Math.floor(size.height / 2) });
        setPinned((old) => !(old && inspected?.model === model));
        return true;
      }
      if (key.key === 'Escape') {
        if (!pinned) return false;
        setPinned(false);
        return true;
      }
      const step = STEPS[key.key];
      if (!step) return false;
      const by = key.ctrlKey ? 10 : 1;
      setInspected((old) => {
        // The cursor starts in the middle of the picture, or where the pointer left it on this model's pictures.
        if (!old || old.model !== model)
          return { model, x: Math.floor(size.width / 2), y: Math.floor(size.height / 2) };
        const clamp = (v: number, max: number) => Math.min(max - 1, Math.max(0, v));
        return { model, x: clamp(old.x + step[0] * by, size.width), y: clamp(old.y + step[1] * by, size.height) };
      });
      return true;
    },
    [inspected, pinned],
  );

  const unpin = useCallback(() => setPinned(false), []);
  return { inspection, inspected, pinned, point, onCursorKey, unpin };
}
