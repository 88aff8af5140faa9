// What grading one submission costs where Gradescope runs it (issue 28): the built CLI grades the course's correct
// own-es300 programs, 3 models × 3 scenes of the teapot (the fixture config's scenes, each on the teapot), from the
// process's start to results.json (--format gradescope), on one CPU (`taskset -c 0`), with the peak memory of the whole
// process tree (Node, Chromium and its children) sampled every ~50 ms as PSS (the sum of `Pss:` of
// /proc/<pid>/smaps_rollup over the tree: shared pages split among their sharers). Then a class of 30 copies on both
// cores (--jobs 1). Prints each figure against its target, the phases (from the CLI's own lines, timed as they come)
// and a JSON line.
// Usage: npm run bench:grade [-- --rounds N] [-- --no-class]
import { spawn } from 'node:child_process';
import { cpSync, mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = fileURLToPath(new URL('..', import.meta.url));
const cli = join(root, 'packages/shading-viewports/dist/cli.js');
const fixtures = join(root, 'tests/fixtures/submissions');
const args = process.argv.slice(2);
const roundsAt = args.indexOf('--rounds');
const rounds = roundsAt >= 0 ? Number(args[roundsAt + 1]) : 3;
if (!Number.isInteger(rounds) || rounds < 1)
  throw new Error(`--rounds takes a whole number ≥ 1, got ${args[roundsAt + 1]}`);
const TARGETS = { peakMB: 600, seconds: 8, classSecondsEach: 1.0 };

/** Every pid of the tree under `pid` (itself included), from /proc/<pid>/stat's parent field. */
function tree(pid) {
  const children = new Map();
  for (const name of readdirSync('/proc')) {
    if (!/^\d+$/.test(name)) continue;
    try {
      const stat = readFileSync(`/proc/${name}/stat`, 'utf8');
      const parent = Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]);
      if (!children.has(parent)) children.set(parent, []);
      children.get(parent).push(Number(name));
    } catch {
      // gone meanwhile
    }
  }
  const all = [];
  for (let queue = [pid]; queue.length > 0;) {
    const next = queue.shift();
    all.push(next);
    queue.push(...(children.get(next) ?? []));
  }
  return all;
}

/** PSS of the tree in bytes. */
function pss(pid) {
  let kB = 0;
  for (const p of tree(pid)) {
    try {
      const match = /^Pss:\s+(\d+) kB/m.exec(readFileSync(`/proc/${p}/smaps_rollup`, 'utf8'));
      kB += Number(match?.[1] ?? 0);
    } catch {
      // gone meanwhile
    }
  }
  return kB * 1024;
}

/** Runs `command`, sampling its tree's PSS every 50 ms; resolves to seconds, peak bytes and the timed stdout lines. */
function measure(command, commandArgs) {
  return new Promise((done, fail) => {
    const started = performance.now();
    const child = spawn(command, commandArgs, { stdio: ['ignore', 'pipe', 'pipe'] });
    const lines = [];
    let peak = 0;
    let rest = '';
    child.stdout.on('data', (chunk) => {
      const at = (performance.now() - started) / 1000;
      const text = rest + chunk.toString();
      const parts = text.split('\n');
      rest = parts.pop() ?? '';
      for (const line of parts) lines.push({ at, line });
    });
    let stderr = '';
    child.stderr.on('data', (chunk) => (stderr += chunk.toString()));
    const timer = setInterval(() => (peak = Math.max(peak, pss(child.pid))), 50);
    child.on('error', fail);
    child.on('exit', (code) => {
      clearInterval(timer);
      const seconds = (performance.now() - started) / 1000;
      if (code !== 0 && code !== 1) fail(new Error(`exit ${code}: ${stderr}`));
      else done({ seconds, peak, lines });
    });
  });
}

const dir = mkdtempSync(join(tmpdir(), 'bench-grade-'));
const config = JSON.parse(readFileSync(join(fixtures, 'grading.config.json'), 'utf8'));
config.scenes = config.scenes.map((scene) => ({ ...scene, mesh: 'teapot' }));
writeFileSync(join(dir, 'grading.json'), JSON.stringify(config));
cpSync(join(fixtures, 'own-es300'), join(dir, 'own-es300'), { recursive: true });
const mb = (bytes) => bytes / 2 ** 20;
const verdict = (value, target) => (value <= target ? 'meets' : 'MISSES');

const singles = [];
for (let round = 0; round < rounds; round++) {
  const out = join(dir, `out-${round}`);
  const run = await measure('taskset', [
    '-c',
    '0',
    'node',
    cli,
    'grade',
    join(dir, 'own-es300'),
    '--config',
    join(dir, 'grading.json'),
    '--out',
    out,
    '--format',
    `gradescope=${join(out, 'gradescope.json')}`,
  ]);
  const at = (pattern) => run.lines.find((l) => pattern.test(l.line))?.at ?? NaN;
  singles.push({
    seconds: run.seconds,
    peakMB: mb(run.peak),
    // The CLI's lines: "grading …" once Chromium has started; "PASS …" once the submission is graded.
    startSeconds: at(/^grading /),
    gradeSeconds: at(/^(PASS|FAIL) /) - at(/^grading /),
    writeSeconds: run.seconds - at(/^(PASS|FAIL) /),
  });
  console.log(
    `round ${round + 1}: ${run.seconds.toFixed(2)} s, peak ${mb(run.peak).toFixed(0)} MB PSS (start ${singles.at(-1).startSeconds.toFixed(2)} s, submission ${singles.at(-1).gradeSeconds.toFixed(2)} s, results ${singles.at(-1).writeSeconds.toFixed(2)} s)`,
  );
}
const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const single = {
  seconds: median(singles.map((s) => s.seconds)),
  peakMB: Math.max(...singles.map((s) => s.peakMB)),
  startSeconds: median(singles.map((s) => s.startSeconds)),
  gradeSeconds: median(singles.map((s) => s.gradeSeconds)),
};
console.log(
  `one submission on 1 CPU: ${single.seconds.toFixed(2)} s (median of ${rounds}; target ≤ ${TARGETS.seconds} s: ${verdict(single.seconds, TARGETS.seconds)}), peak ${single.peakMB.toFixed(0)} MB PSS (largest; target ≤ ${TARGETS.peakMB} MB: ${verdict(single.peakMB, TARGETS.peakMB)})`,
);

let klass = null;
if (!args.includes('--no-class')) {
  const folder = join(dir, 'class');
  mkdirSync(folder);
  for (let i = 1; i <= 30; i++)
    cpSync(join(fixtures, 'own-es300'), join(folder, `s${String(i).padStart(2, '0')}`), { recursive: true });
  const run = await measure('node', [
    cli,
    'grade',
    folder,
    '--config',
    join(dir, 'grading.json'),
    '--out',
    join(dir, 'class-out'),
  ]);
  klass = { seconds: run.seconds, each: run.seconds / 30, peakMB: mb(run.peak) };
  console.log(
    `class of 30 on 2 cores: ${run.seconds.toFixed(1)} s, ${klass.each.toFixed(2)} s a submission (target ≤ ${TARGETS.classSecondsEach} s: ${verdict(klass.each, TARGETS.classSecondsEach)}), peak ${klass.peakMB.toFixed(0)} MB PSS`,
  );
}
console.log(JSON.stringify({ single, singles, class: klass, targets: TARGETS }));
rmSync(dir, { recursive: true, force: true });
