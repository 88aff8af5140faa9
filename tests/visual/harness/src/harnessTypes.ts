import type { TestGeometryName } from './testGeometries';

/** One instance a test asks the harness to render. */
export interface HarnessInstance {
  id: string;
  /** Props of `<ShadingViewports>` that survive JSON (no callbacks, no geometry objects). */
  props: Record<string, unknown>;
  /** Instead of `props.mesh`: a geometry built in the page, or `'teapot'` for the course file as a JSON object. */
  geometry?: TestGeometryName | 'teapot';
  width?: number;
  height?: number;
}

/** A callback the harness saw. */
export interface HarnessEvent {
  id: string;
  type: 'ready' | 'error';
  message?: string;
  code?: string;
}
