import { createHash } from 'node:crypto';
import { UsageError } from './gradingConfig';

/** The longest cleaned name kept (in characters) before its hash: well within any file system's 255 bytes. */
const MAX_LENGTH = 60;

/** A short hash of a submission's original name: the same on every run and every machine. */
export function nameHash(name: string): string {
  return createHash('sha256').update(name, 'utf8').digest('hex').slice(0, 8);
}

/**
 * `name` as a file name: NFC-normalised, letters, marks and digits of any script kept, with `.`, `-` and `_`; every
 * other run of characters (spaces, slashes, controls, emoji…) one `_`, no leading dot, at most 60 characters.
 */
export function cleanName(name: string): string {
  const clean = name
    .normalize('NFC')
    .replace(/[^\p{L}\p{M}\p{N}._-]+/gu, '_')
    .replace(/^\.+/, '_');
  return [...clean].slice(0, MAX_LENGTH).join('') || '_';
}

/**
 * The name each submission's pictures and per-format files go under, for every name of the class: its cleaned name
 * (`cleanName`), with `-` and a short stable hash of the original name (`nameHash`) when cleaning changed it or when
 * two cleaned names are the same but for case (as a case-insensitive file system sees them). Two that still share a
 * name are a UsageError, before anything is graded.
 */
export function outputNames(names: readonly string[]): Map<string, string> {
  const key = (file: string) => file.toLowerCase();
  const cleaned = new Map(names.map((name) => [name, cleanName(name)]));
  const count = new Map<string, number>();
  for (const clean of cleaned.values()) count.set(key(clean), (count.get(key(clean)) ?? 0) + 1);
  const out = new Map<string, string>();
  const taken = new Map<string, string>();
  for (const [name, clean] of cleaned) {
    const file = clean === name && count.get(key(clean)) === 1 ? clean : `${clean}-${nameHash(name)}`;
    const other = taken.get(key(file));
    if (other !== undefined && other !== name)
      throw new UsageError(
        `the submissions "${other}" and "${name}" would write their pictures and files under one name (${file}); rename one of the folders`,
      );
    taken.set(key(file), name);
    out.set(name, file);
  }
  return out;
}
