import type { ReferenceShader } from './ReferenceShader';

/**
 * One shading model, whole: everything the package knows of it is read from this entry (the `models` prop and its
 * attribute, the viewports' labels, the GLSL programs, the reference renderer, the grading CLI); its docs are its
 * sentence in docs/lessons.md and the README's `models` row.
 */
export interface ShadingModelEntry<Name extends string = string> {
  /** The name users write: `models={['flat', …]}`, `data-shading="flat"`. */
  name: Name;
  /** The human name, for labels and `aria-label`s ("Flat" → "Flat shading"). */
  label: string;
  /** Whether the model is one of the viewports shown when `models` is not given (left to right in registry order). */
  default: boolean;
  /** Its GLSL files in `shaders/`, by file name (a model may share another's vertex stage). */
  vertex: string;
  fragment: string;
  /** The same computation in TypeScript, for the software reference renderer. */
  reference: ReferenceShader;
}

/** Writes an entry with its name kept as a literal type, so the registry can derive the `ShadingModel` union. */
export function defineModel<const Name extends string>(entry: ShadingModelEntry<Name>): ShadingModelEntry<Name> {
  return entry;
}
