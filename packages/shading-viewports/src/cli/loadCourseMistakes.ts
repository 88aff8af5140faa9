import { pathToFileURL } from 'node:url';
import type { Mistake } from '../diagnosis/Mistake';
import { describe, isRecord } from '../props/describe';
import { UsageError } from './gradingConfig';

/**
 * The course's own catalogued mistakes: the default export (an array of `{ id, description, models?, choices }`) of
 * the config's `mistakes` module, checked; none when the config names no module.
 */
export async function loadCourseMistakes(file: string | null): Promise<Mistake[]> {
  if (file === null) return [];
  let loaded: { default?: unknown };
  try {
    loaded = (await import(pathToFileURL(file).href)) as { default?: unknown };
  } catch (error) {
    throw new UsageError(`the mistakes module ${file} cannot be loaded: ${(error as Error).message.split('\n')[0]}`);
  }
  const list = loaded.default;
  if (!Array.isArray(list))
    throw new UsageError(`the mistakes module ${file} must export default an array of mistakes, got ${describe(list)}`);
  return list.map((entry: unknown, i) => {
    if (
      !isRecord(entry) ||
      typeof entry.id !== 'string' ||
      typeof entry.description !== 'string' ||
      !isRecord(entry.choices)
    ) {
      throw new UsageError(`mistakes[${i}] in ${file} must be { id, description, choices }, got ${describe(entry)}`);
    }
    return entry as unknown as Mistake;
  });
}
