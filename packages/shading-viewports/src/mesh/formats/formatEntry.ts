import { MeshError } from '../MeshError';
import type { MeshFormat } from './MeshFormat';
import type { MeshFormatEntry } from './MeshFormatEntry';
import { MESH_FORMATS } from './meshFormats';

/** The registry's entry named `name` (the `format` option, or a detected format); MESH_FORMAT, listing the names, for anything else. */
export function formatEntry(name: unknown): MeshFormatEntry<MeshFormat> {
  const formats: readonly MeshFormatEntry<MeshFormat>[] = MESH_FORMATS;
  const entry = formats.find((format) => format.name === name);
  if (!entry)
    throw new MeshError(
      'MESH_FORMAT',
      `format "${String(name)}" is not one of ${formats.map((f) => `"${f.name}"`).join(', ')}.`,
    );
  return entry;
}
