// Packs the package once per vitest run (or takes the kept tarball that is still up to date, packPackage.ts), for the
// files of the "packed" project only (vitest.config.ts): the course folder installs it and the hygiene checks lint it,
// instead of each running `npm pack` (or publint's and attw's own). A test reads its path with `packedTarball()`.
import type { TestProject } from 'vitest/node';
import { packedPackage } from './packPackage';

export default function setup(project: TestProject): void {
  project.provide('packedTarball', packedPackage());
}
