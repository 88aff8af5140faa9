import { lookedFor, seenFiles, type SubmissionContents } from './readSubmissionFiles';
import type { SubmissionModelFiles } from './submissionFiles';
import type { ZipEntry } from './zip';

/**
 * What "Open submission" says after reading `files` into `contents`: the models opened and from where, or that
 * nothing was, with the files it saw and the names it looked for; then each problem. `problem` is true when
 * something was not read.
 */
export function openMessage(
  files: readonly ZipEntry[],
  contents: SubmissionContents,
  models?: SubmissionModelFiles,
): { text: string; problem: boolean } {
  const opened = Object.keys(contents.sources);
  if (opened.length > 0)
    return {
      text: [`Opened ${opened.join(', ')} from ${contents.folder || 'the files'}.`, ...contents.problems].join(' '),
      problem: contents.problems.length > 0,
    };
  // "No shader files were found among …" names both already; otherwise say what the folder held.
  const named = contents.problems.some((p) => p.startsWith('No shader files were found'));
  const inFolder = files.map((f) => f.name.replace(/\\/g, '/')).filter((name) => name.startsWith(contents.folder));
  const nothing = named
    ? 'Nothing was opened.'
    : `Nothing was opened from ${contents.folder || 'the files'}: among ${seenFiles(inFolder)}, the lab looks for ${lookedFor(models)}.`;
  return { text: [nothing, ...contents.problems].join(' '), problem: true };
}
