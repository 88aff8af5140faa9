import { useState } from 'react';
import type { LabReferences } from '../run/labReferences';
import type { ModelRuns } from '../run/ModelRun';
import type { InspectedPixel } from '../scene/useLabPointer';
import { inspectLabPixel, type LabInspection } from './inspectLabPixel';

/** The pixel pointed at (set by the pointer) and what the inspector shows for it. */
export function useInspection(runs: ModelRuns, references: LabReferences) {
  const [inspected, setInspected] = useState<InspectedPixel | null>(null);
  const inspection: LabInspection | null = inspected
    ? inspectLabPixel(inspected.model, inspected.x, inspected.y, runs[inspected.model], references)
    : null;
  return { inspection, setInspected };
}
