import { lstatSync, readFileSync, realpathSync } from 'node:fs';
import { dirname, isAbsolute, join, relative, resolve } from 'node:path';
import { problem } from '../core/Problem';
import { expandIncludes } from '../programs/expandIncludes';
import type { ModelError } from './ModelError';

/** The largest file a submission may hand in (a shader is a few kB; a larger one is a mistake or an attack). */
const MAX_FILE_BYTES = 256 * 1024;

const refusal = (code: string, message: string): ModelError => ({ code, message, log: '' });
const inside = (root: string, path: string) => {
  const rel = relative(root, path);
  return rel !== '' && !rel.startsWith('..') && !isAbsolute(rel);
};

/**
 * Reads `file` (a name relative to the submission folder `directory`) as the text of a student program, or says with
 * a coded error why it will not: `OUTSIDE_FOLDER` for a name or a link (at any depth) that leads out of the folder,
 * `FILE_TOO_LARGE` over 256 kB, `NOT_UTF8` for bytes that are not UTF-8. An `#include "x.glsl"` of a file in the
 * folder is put in its place; one reaching outside is `OUTSIDE_FOLDER`; others are left for the package's own includes.
 */
export function readSubmissionFile(directory: string, file: string): string | ModelError {
  const root = realpathSync(directory);
  const text = readOneFile(root, file);
  if (typeof text !== 'string') return text;
  // The includes go through the package's one resolution (its name rule and depth limit); a file's own refusal is kept.
  let refused: ModelError | null = null;
  const expanded = expandIncludes(text, {
    unknown: 'keep',
    self: join(file),
    read: (name, from) => {
      const includer = from ?? file;
      const target = join(dirname(includer), name);
      if (!inside(root, resolve(root, target)))
        refused = refusal('OUTSIDE_FOLDER', `${includer} includes "${name}", which is outside the submission folder`);
      else if (!lstatExists(resolve(root, target))) return undefined;
      else {
        const included = readOneFile(root, target);
        if (typeof included === 'string') return { id: target, text: included };
        refused = included;
      }
      return problem('include', refused.message, { name });
    },
  });
  if (!('problem' in expanded)) return expanded.text;
  return refused ?? refusal('SHADER_COMPILE', `${file}: ${expanded.problem.message}`);
}

/** One file of the folder as text, its includes as written, or the coded error that refuses it. */
function readOneFile(root: string, file: string): string | ModelError {
  const path = resolve(root, file);
  if (!inside(root, path))
    return refusal('OUTSIDE_FOLDER', `${file} is outside the submission folder; hand in files of the folder only`);
  let real: string;
  try {
    real = realpathSync(path);
  } catch {
    return refusal('MISSING_FILES', `${file} cannot be read`);
  }
  if (!inside(root, real))
    return refusal(
      'OUTSIDE_FOLDER',
      `${file} is a link to a file outside the submission folder; hand in the file itself`,
    );
  const stat = lstatSync(real);
  if (!stat.isFile()) return refusal('MISSING_FILES', `${file} is not a file`);
  if (stat.size > MAX_FILE_BYTES)
    return refusal(
      'FILE_TOO_LARGE',
      `${file} has ${stat.size} bytes, more than the ${MAX_FILE_BYTES} a program may have`,
    );
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(readFileSync(real));
  } catch {
    return refusal('NOT_UTF8', `${file} holds bytes that are not UTF-8 text; save it as UTF-8`);
  }
  return text;
}

function lstatExists(path: string): boolean {
  try {
    lstatSync(path);
    return true;
  } catch {
    return false;
  }
}
