import { resolve } from 'node:path';
import { UsageError } from '../gradingConfig';
import type { FormatRequest } from './FormatRequest';

const NAMES: readonly FormatRequest['name'][] = ['gradescope', 'prairielearn', 'github-classroom'];

/** Reads `--format` values (`gradescope`, `prairielearn=/grade/results/results.json`, or several joined by commas), or throws a UsageError. */
export function parseFormats(values: readonly string[]): FormatRequest[] {
  return values
    .flatMap((value) => value.split(','))
    .filter(Boolean)
    .map((item) => {
      const [name, ...file] = item.split('=');
      if (!(NAMES as readonly string[]).includes(name as string))
        throw new UsageError(`--format must be one of ${NAMES.join(', ')} (optionally =<file>), got "${item}"`);
      return { name: name as FormatRequest['name'], file: file.length > 0 ? resolve(file.join('=')) : null };
    });
}
