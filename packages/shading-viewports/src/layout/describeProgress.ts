import type { MeshProgress } from '../mesh/MeshProgress';

function megabytes(bytes: number): string {
  return `${(bytes / 1e6).toFixed(bytes < 1e7 ? 1 : 0)} MB`;
}

/** The loading line: bytes while downloading, then the parsing step. */
export function describeProgress(progress: MeshProgress | undefined): string {
  if (!progress) return 'Loading mesh…';
  if (progress.phase === 'parse') return 'Reading the mesh…';
  if (progress.total)
    return `Downloading mesh: ${megabytes(progress.loaded)} of ${megabytes(progress.total)} (${Math.round((100 * progress.loaded) / progress.total)} %)`;
  return `Downloading mesh: ${megabytes(progress.loaded)}`;
}
