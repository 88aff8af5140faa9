// Makes the course folder that the course tests grade in (courseFolder.test.ts, courseRecipes.test.ts,
// courseMistakes.test.ts, courseRobust.test.ts), once per vitest run and only when one of them runs (the "course"
// project of vitest.config.ts), so that they can run side by side: the packed package (the suite's one tarball,
// tests/package/packPackage.ts) installed from its tarball next to three and playwright from the registry, every
// fixture submission folder in submissions/ and their config as grading.json. Removed when the run ends.
import { execFileSync } from 'node:child_process';
import { copyFileSync, cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { basename, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { TestProject } from 'vitest/node';
import { packedPackage } from '../package/packPackage';

const fixtures = fileURLToPath(new URL('../fixtures/submissions/', import.meta.url));
const playwrightVersion = (
  JSON.parse(
    readFileSync(fileURLToPath(new URL('../../node_modules/playwright/package.json', import.meta.url)), 'utf8'),
  ) as { version: string }
).version;

export default function setup(project: TestProject): () => void {
  const course = mkdtempSync(join(tmpdir(), 'shading-viewports-course-'));
  const tarball = basename(packedPackage());
  copyFileSync(packedPackage(), join(course, tarball));
  writeFileSync(join(course, 'package.json'), JSON.stringify({ name: 'course', private: true, type: 'module' }));
  execFileSync(
    'npm',
    [
      'install',
      '--no-audit',
      '--no-fund',
      '--prefer-offline',
      `./${tarball}`,
      'three@~0.187.0',
      `playwright@${playwrightVersion}`,
    ],
    { cwd: course, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] },
  );
  cpSync(fixtures, join(course, 'submissions'), {
    recursive: true,
    filter: (source) => !source.endsWith('grading.config.json'),
  });
  cpSync(join(fixtures, 'grading.config.json'), join(course, 'grading.json'));
  project.provide('courseFolder', course);
  return () => rmSync(course, { recursive: true, force: true });
}
