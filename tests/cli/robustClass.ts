// A class with the hand-ins that used to end or leak the whole run, graded by the packed CLI in Chromium with
// --jobs 2: a fragment shader that loops forever is a TIME_LIMIT error of its model (the others graded) while the rest of the class is
// graded (the good submission drawn beside it passes), a bindings.json linked to /etc/passwd is OUTSIDE_FOLDER with
// none of its text in results.json, report.html or junit.xml, and an empty folder is EMPTY_FOLDER. Registered by
// courseRobust.test.ts; handIns.test.ts checks each refusal's sentence without a browser.
import { cpSync, mkdirSync, readFileSync, symlinkSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import type { GradingResults } from '../../packages/shading-viewports/src/cli/gradingResults';

// Shorter than a course's (the loop is met twice, and waited out each time), and still well above the good
// submission's time here: about 3 s beside the loop, 6 s on a machine with a load of 17 on its 2 cores.
const LIMIT = 10;

/** Registers the test; `course()` is the packed course folder, `cli` runs `npx shading-viewports` there. */
export function describeRobustClass(
  course: () => string,
  cli: (...args: string[]) => { code: number | null; stdout: string; stderr: string },
): void {
  describe('a class with hand-ins that hang or escape', () => {
    it('reports the endless loop as TIME_LIMIT within the limit and grades the rest; leaks no linked file', () => {
      const own = join(course(), 'submissions', 'own-es300');
      const klass = join(course(), 'robust-class');
      cpSync(own, join(klass, 'a-loop'), { recursive: true });
      const fragment = join(klass, 'a-loop', 'phong.frag.glsl');
      const text = readFileSync(fragment, 'utf8');
      const end = '  fragColor = vec4(clamp(color, 0.0, 1.0), 1.0);';
      expect(text).toContain(end);
      // A loop the compiler cannot remove: its counter reaches the colour, its exit is never taken.
      writeFileSync(
        fragment,
        text.replace(
          end,
          `  float spin = 0.0;\n  while (uShininess > 0.0) { spin += 1.0; if (spin < -1.0 + sin(spin) * 0.0) break; }\n${end}\n  if (spin > 1e30) fragColor.r = 0.0;`,
        ),
      );
      cpSync(own, join(klass, 'b-good'), { recursive: true });
      cpSync(own, join(klass, 'c-linked-bindings'), { recursive: true });
      symlinkSync('/etc/passwd', join(klass, 'c-linked-bindings', 'bindings.json'));
      mkdirSync(join(klass, 'd-empty'));
      const config = JSON.parse(readFileSync(join(course(), 'grading.json'), 'utf8')) as { scenes: unknown[] };
      writeFileSync(
        join(course(), 'robust.json'),
        JSON.stringify({ ...config, scenes: config.scenes.slice(0, 1), timeLimit: LIMIT }),
      );

      const started = performance.now();
      const run = cli('grade', 'robust-class', '--config', 'robust.json', '--out', 'robust-out', '--jobs', '2');
      const seconds = (performance.now() - started) / 1000;
      console.log(run.stdout, `${seconds.toFixed(1)} s`);
      expect(run.code, run.stderr).toBe(1);
      const results = JSON.parse(readFileSync(join(course(), 'robust-out', 'results.json'), 'utf8')) as GradingResults;
      const byName = Object.fromEntries(results.submissions.map((s) => [s.name, s]));
      expect(Object.keys(byName)).toEqual(['a-loop', 'b-good', 'c-linked-bindings', 'd-empty']);
      const loop = byName['a-loop']!;
      // The loop is in phong.frag.glsl alone: graded again model by model, only phong is TIME_LIMIT.
      expect(Object.values(loop.models).map((m) => m.error?.code ?? null)).toEqual([null, null, 'TIME_LIMIT']);
      expect(loop.models.phong!.error!.message).toBe(
        `phong (phong.vert.glsl, phong.frag.glsl) ran past the time limit of ${LIMIT} s alone (a shader that loops forever or runs too long); it is not graded, the other models are`,
      );
      expect(loop.models.flat!.passed && loop.models.gouraud!.passed).toBe(true);
      expect(byName['b-good']!.passed).toBe(true);
      expect(byName['c-linked-bindings']!.models.phong!.error!.code).toBe('OUTSIDE_FOLDER');
      expect(byName['d-empty']!.models.phong!.error!.code).toBe('EMPTY_FOLDER');
      for (const file of ['results.json', 'report.html', 'junit.xml'])
        expect(readFileSync(join(course(), 'robust-out', file), 'utf8'), file).not.toContain('root:x');
      // The loop is met three times (drawn beside another, then alone, then phong alone), each stopped at the limit.
      expect(seconds).toBeLessThan(6 * LIMIT + 90);
    }, 600_000);
  });
}
