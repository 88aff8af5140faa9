// The path of the tarball that packedTarball.globalSetup.ts packed for this vitest run.
import { inject } from 'vitest';

declare module 'vitest' {
  export interface ProvidedContext {
    /** The path of the packed package's tarball (in a temp folder of this run). */
    packedTarball: string;
  }
}

/** The tarball this run packed; only the files of the "packed" project in vitest.config.ts have one. */
export function packedTarball(): string {
  const tarball = inject('packedTarball');
  if (!tarball) throw new Error('no packed tarball: list this test file in the "packed" project of vitest.config.ts');
  return tarball;
}
