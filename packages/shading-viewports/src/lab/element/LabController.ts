import type { ShadingModel } from '../../models/shadingModels';
import type { LabInspection } from '../inspect/inspectLabPixel';
import type { LabState } from '../state/LabState';
import type { LabVerdictEvent } from '../run/verdictEvent';

/** What `<shading-lab>` passes to the lab it shows: its attributes and properties, read. */
export interface LabElementProps {
  config: string | null;
  state: Partial<LabState> | undefined;
  /** The `allow-model-origins` attribute's origins (written in the page, never taken from its URL). */
  allowModelOrigins: string[];
}

/** The lab drawn inside an element: updated with new props, asked for values, taken down. */
export interface LabController {
  update(props: LabElementProps): void;
  inspect(model: ShadingModel, x: number, y: number): LabInspection | null;
  getState(): LabState | null;
  verdicts(): Partial<Record<ShadingModel, LabVerdictEvent>>;
  unmount(): void;
}

/** Draws the lab into `host` (its light DOM), firing `compile`, `verdict`, `statechange`, `ready` and `error` on it. */
export type AttachLab = (host: HTMLElement, props: LabElementProps) => LabController;
