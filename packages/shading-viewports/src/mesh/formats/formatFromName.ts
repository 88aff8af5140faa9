import type { MeshFormat } from './MeshFormat';
import type { MeshFormatEntry } from './MeshFormatEntry';
import { JSON_STEP } from './jsonStep';
import { MESH_FORMATS } from './meshFormats';

/**
 * The format a URL or file name announces by its extension (query and hash ignored): a MeshFormat, 'json' when
 * the content must tell course JSON from three's JSON, or undefined for no or an unknown extension.
 */
export function formatFromName(name: string): MeshFormat | 'json' | undefined {
  const path = name.split(/[?#]/, 1)[0] ?? '';
  const extension = /\.([A-Za-z0-9]+)$/.exec(path)?.[1]?.toLowerCase();
  if (extension === undefined) return undefined;
  if (JSON_STEP.extensions.some((e) => e === extension)) return 'json';
  const formats: readonly MeshFormatEntry<MeshFormat>[] = MESH_FORMATS;
  return formats.find((format) => format.extensions.includes(extension))?.name;
}
