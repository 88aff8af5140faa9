// The course folder that courseFolder.globalSetup.ts made for this vitest run, and the command run in it.
import { spawnSync } from 'node:child_process';
import { inject } from 'vitest';

declare module 'vitest' {
  export interface ProvidedContext {
    /** The course folder with the packed package installed (a temp folder of this run). */
    courseFolder: string;
  }
}

/** The course folder; only the files of the "course" project in vitest.config.ts have one. */
export function courseFolder(): string {
  const course = inject('courseFolder');
  if (!course) throw new Error('no course folder: list this test file in the "course" project of vitest.config.ts');
  return course;
}

/** `npx shading-viewports …` in the course folder: exit code and output. */
export function cli(...args: string[]): { code: number | null; stdout: string; stderr: string } {
  const run = spawnSync('npx', ['--no-install', 'shading-viewports', ...args], {
    cwd: courseFolder(),
    encoding: 'utf8',
    timeout: 600_000,
  });
  return { code: run.status, stdout: run.stdout, stderr: run.stderr };
}
