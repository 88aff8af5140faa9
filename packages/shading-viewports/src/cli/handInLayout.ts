import { readdirSync, type Dirent } from 'node:fs';
import { basename, join, posix } from 'node:path';

/** What a zip, an archiver or an operating system adds beside what a student hands in: never a file of theirs. */
const LITTER = new Set(['__MACOSX', 'Thumbs.db', 'desktop.ini']);
const ARCHIVE = /\.(zip|tar|tgz|tar\.gz|gz|rar|7z)$/i;
/** How deep the search for misplaced files goes, and how many entries it reads at most. */
const MAX_DEPTH = 4;
const MAX_ENTRIES = 2000;

/** Whether an entry of a hand-in is litter: a dot file (`.DS_Store`), `__MACOSX/`, `Thumbs.db`, `desktop.ini`. */
export function isLitter(name: string): boolean {
  return name.startsWith('.') || LITTER.has(name);
}

/** The entries of `folder` that the student handed in (litter left out), or none when it cannot be read. */
export function handedIn(folder: string): Dirent[] {
  try {
    return readdirSync(folder, { withFileTypes: true }).filter((entry) => !isLitter(entry.name));
  } catch {
    return [];
  }
}

/**
 * The folder a submission's files are read from: `directory` itself, or, when it holds none of `files` and nothing
 * handed in but one folder (a zip unpacked with its top folder, beside `__MACOSX/` or `.DS_Store`), that folder, and so
 * on down. `prefix` is the path from `directory` to it (`hw3/`), '' for `directory` itself. A link is never followed.
 */
export function submissionRoot(directory: string, files: readonly string[]): { root: string; prefix: string } {
  let root = directory;
  let prefix = '';
  for (let depth = 0; depth < MAX_DEPTH; depth++) {
    const entries = handedIn(root);
    if (entries.some((entry) => files.includes(entry.name))) break;
    const only = entries.length === 1 ? entries[0] : undefined;
    if (!only?.isDirectory()) break;
    root = join(root, only.name);
    prefix = `${prefix}${only.name}/`;
  }
  return { root, prefix };
}

/** The files of a hand-in, as paths from `directory` (posix), litter left out, links not followed, up to 4 deep. */
function handedInFiles(directory: string): string[] {
  const found: string[] = [];
  const walk = (folder: string, path: string, depth: number) => {
    for (const entry of handedIn(folder)) {
      if (found.length >= MAX_ENTRIES) return;
      const relative = path ? posix.join(path, entry.name) : entry.name;
      if (entry.isDirectory() && depth < MAX_DEPTH) walk(join(folder, entry.name), relative, depth + 1);
      else if (!entry.isDirectory()) found.push(relative);
    }
  };
  walk(directory, '', 0);
  return found;
}

/**
 * What a submission folder holds in place of `missing` (file names the config gives), in words for the sentence of
 * its `MISSING_FILES` error: a file of that name in another case ("found Phong.frag.glsl: the config names
 * phong.frag.glsl"), in a sub-folder ("found src/phong.frag.glsl: files are read at the top of the folder…"), an
 * archive ("found hw3.zip: …"), else what the folder holds ("it holds notes.txt, phong.fs"), or that it holds nothing.
 */
export function whatWasFound(directory: string, missing: readonly string[]): string {
  const files = handedInFiles(directory);
  const parts: string[] = [];
  for (const name of missing) {
    const lower = basename(name).toLowerCase();
    for (const file of files.filter((f) => basename(f).toLowerCase() === lower && f !== name).slice(0, 3)) {
      const deeper = file.includes('/');
      if (basename(file) !== basename(name))
        parts.push(`found ${file}: the config names ${name}${deeper ? ', at the top of the folder' : ''}`);
      else
        parts.push(
          `found ${file}: files are read at the top of the folder, or of its one folder if it holds nothing else`,
        );
    }
  }
  for (const file of files.filter((f) => ARCHIVE.test(f)).slice(0, 3))
    parts.push(`found ${file}: archives are not unpacked; hand in the files it holds`);
  if (parts.length > 0) return parts.join('; ');
  if (files.length === 0) return 'it holds no other file';
  return `it holds ${files.slice(0, 6).join(', ')}${files.length > 6 ? ` and ${files.length - 6} more` : ''}`;
}
