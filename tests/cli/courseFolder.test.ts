// Proves the grading CLI does what a course needs, in the course folder with the packed package installed from its
// tarball (courseFolder.globalSetup.ts): one command grades real student programs as written with their own names
// bound, a correct GLSL ES 3.00 and a correct ES 1.00 submission pass every scene (odd, non-square and fractional
// sizes), the same program with the specular sign flipped fails, report.html holds every picture, junit.xml one case
// per submission and model, a shard graded with --jobs 2 holds its share of the class with the same results as the
// whole class graded with --jobs 1 and merges with the other share's saved results back to the same results, and the
// exit code says 0 / 1 / 2. The same folder's recipes, mistakes class and endless loop are courseRecipes.test.ts's,
// courseMistakes.test.ts's and courseRobust.test.ts's; which submissions a shard takes, and merging's refusals, are
// shards.test.ts's. It does not test the reference's agreement itself (tests/visual/referenceRandom.spec.ts).
import { cpSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { decodePng } from '../../packages/shading-viewports/src/testing';
import type { GradingResults } from '../../packages/shading-viewports/src/cli/gradingResults';
import { cli, courseFolder } from './courseFolder';

const course = courseFolder();
const results = (dir: string) => JSON.parse(readFileSync(join(course, dir, 'results.json'), 'utf8')) as GradingResults;

describe('npx shading-viewports grade, in a course folder', () => {
  it('grades the class with one command: the correct programs pass every scene, the flipped sign and the other course fail', () => {
    const { code, stdout, stderr } = cli('grade', 'submissions', '--config', 'grading.json', '--out', 'out');
    console.log(stdout);
    expect(stderr.replace(/^.*unexpected operator.*$/gm, '').trim()).toBe('');
    expect(code, 'some submission failed').toBe(1);
    const all = results('out');
    const byName = Object.fromEntries(all.submissions.map((s) => [s.name, s]));
    expect(Object.keys(byName)).toEqual([
      'cs360-m0nil',
      'ntu-icg-s3131212',
      'own-es100',
      'own-es300',
      'own-es300-flipped-specular',
    ]);
    // The scenes are odd, non-square and fractional; the canvases have floor(CSS size) pixels.
    expect(all.scenes.map((s) => [s.width, s.height])).toEqual([
      [301, 257],
      [299, 298],
      [240.5, 333.25],
    ]);
    for (const name of ['own-es300', 'own-es100']) {
      expect(byName[name]!.passed, name).toBe(true);
      for (const [model, result] of Object.entries(byName[name]!.models)) {
        expect(result.error, `${name} ${model}`).toBeNull();
        expect(result.scenes.map((s) => [s.width, s.height, s.passed])).toEqual([
          [301, 257, true],
          [299, 298, true],
          [240, 333, true],
        ]);
      }
    }
    const flipped = byName['own-es300-flipped-specular']!;
    expect(flipped.passed).toBe(false);
    expect(flipped.models.phong!.scenes.some((s) => !s.passed)).toBe(true);
    // Real programs, as written, with their own names bound: graded (no binding error), and they differ from the course's equations.
    const m0nil = byName['cs360-m0nil']!;
    for (const result of Object.values(m0nil.models)) {
      expect(result.error).toBeNull();
      expect(result.scenes).toHaveLength(3);
    }
    const ntu = byName['ntu-icg-s3131212']!;
    expect(ntu.models.flat!.error?.code).toBe('SHADER_COMPILE');
    expect(ntu.models.flat!.error?.message).toContain("'dFdx' : no matching overloaded function found");
    expect(ntu.models.gouraud!.error).toBeNull();
    expect(stdout).toMatch(
      /2 of 5 submissions passed; [\d.]+ s in all, [\d.]+ s per submission \(3 models × 3 scenes\)/,
    );
  }, 600_000);

  it('writes a report with every picture inlined, and junit.xml with one case per submission and model', async () => {
    const all = results('out');
    const html = readFileSync(join(course, 'out', 'report.html'), 'utf8');
    const images = [
      ...html.matchAll(
        /<img data-picture="(\w+)" alt="[^"]+" src="data:image\/png;base64,([^"]+)" width="(\d+)" height="(\d+)">/g,
      ),
    ];
    const scenes = all.submissions.flatMap((s) => Object.values(s.models).flatMap((m) => m.scenes));
    const pictured = scenes.filter((scene) => scene.pictures);
    expect(images.filter((m) => m[1] !== 'mistake')).toHaveLength(pictured.length * 3);
    // A diagnosed scene shows the mistake's picture too. The flipped specular sign only loses the highlight on the
    // teapot (a mirrored highlight falls on faces turned away), which many lines do: no line is named, the effect is.
    expect(images.filter((m) => m[1] === 'mistake')).toHaveLength(scenes.filter((scene) => scene.diagnosis).length);
    const flippedScenes = all.submissions.find((s) => s.name === 'own-es300-flipped-specular')!.models.phong!.scenes;
    expect(flippedScenes.map((s) => s.diagnosis)).toEqual([null, null, null]);
    expect(flippedScenes.flatMap((s) => s.failures)).toContain(
      'What differs from the correct shading: the highlight is missing.',
    );
    expect(html).toContain('What differs from the correct shading: the highlight is missing.');
    for (const [, , base64, width, height] of images.slice(0, 9)) {
      const png = await decodePng(new Uint8Array(Buffer.from(base64!, 'base64')));
      expect([png.width, png.height]).toEqual([Number(width), Number(height)]);
    }
    // The compile error with its log and the line it points at.
    expect(html).toContain('flat: <span class="fail">SHADER_COMPILE</span>');
    expect(html).toMatch(/&gt; 23 \| {5}vec3 dx = dFdx\(mvVertex\);/);
    const junit = readFileSync(join(course, 'out', 'junit.xml'), 'utf8');
    expect(junit.match(/<testcase /g)).toHaveLength(15);
    expect(junit).toContain('<testcase classname="own-es300" name="phong"');
    expect(junit).toContain('<error type="SHADER_COMPILE"');
  }, 600_000);

  it('grades a shard with --jobs 2: its share of the class, as the whole class graded; merged with the saved other share, the whole class again', () => {
    // The class in name order is cs360-m0nil, ntu-icg-s3131212, own-es100, own-es300, own-es300-flipped-specular; shard
    // 2/2 takes every second one from the second.
    const shard = cli(...'grade submissions --config grading.json --out shard-2 --shard 2/2 --jobs 2'.split(' '));
    expect(shard.code, shard.stderr).toBe(1);
    expect(shard.stdout).toContain('grading 2 submissions (shard 2/2)');
    expect(shard.stdout).toContain('2 at once');
    const strip = (r: GradingResults) => r.submissions.map((s) => ({ ...s, seconds: 0 }));
    const whole = results('out');
    const two = results('shard-2');
    expect(two.shard).toBe('2/2');
    expect(two.submissions.map((s) => s.name)).toEqual(['ntu-icg-s3131212', 'own-es300']);
    expect(strip(two)).toEqual(strip(whole).filter((s) => two.submissions.some((t) => t.name === s.name)));
    // The other share as its shard would have saved it: its results.json and the pictures they name.
    const saved = {
      ...whole,
      shard: '1/2',
      submissions: whole.submissions.filter((s) => !two.submissions.some((t) => t.name === s.name)),
    };
    expect(saved.submissions.map((s) => s.name)).toEqual(['cs360-m0nil', 'own-es100', 'own-es300-flipped-specular']);
    saved.passed = saved.submissions.every((s) => s.passed);
    mkdirSync(join(course, 'shard-1'));
    writeFileSync(join(course, 'shard-1', 'results.json'), JSON.stringify(saved));
    const pictures = saved.submissions.flatMap((s) =>
      Object.values(s.models).flatMap((m) =>
        m.scenes.flatMap((scene) => [
          ...Object.values(scene.pictures ?? {}),
          ...(scene.diagnosis ? [scene.diagnosis.picture] : []),
        ]),
      ),
    );
    expect(pictures.length).toBeGreaterThan(0);
    for (const picture of pictures) cpSync(join(course, 'out', picture), join(course, 'shard-1', picture));
    expect(cli('merge', 'shard-1', 'shard-2', '--out', 'merged').code).toBe(1);
    const merged = results('merged');
    expect(strip(merged)).toEqual(strip(whole));
    expect(merged.shard).toBeNull();
    const images = (dir: string) =>
      [
        ...readFileSync(join(course, dir, 'report.html'), 'utf8').matchAll(
          /<img data-picture="\w+" alt="[^"]+" src="([^"]*)"/g,
        ),
      ].map((m) => m[1]);
    expect(images('merged')).toEqual(images('out'));
    expect(readFileSync(join(course, 'merged', 'junit.xml'), 'utf8').match(/<testcase /g)).toHaveLength(15);
  }, 600_000);

  it('exits 0 when every graded submission passes, and 2 with a sentence for a usage or config mistake', () => {
    expect(
      cli('grade', 'submissions/own-es300', 'submissions/own-es100', '--config', 'grading.json', '--out', 'good').code,
    ).toBe(0);
    writeFileSync(
      join(course, 'bad.json'),
      JSON.stringify({
        models: { phong: { vertex: 'a', fragment: 'b' } },
        scenes: [{ mesh: 'teapot', width: 100, height: 100, material: 'cardboard' }],
      }),
    );
    const bad = cli('grade', 'submissions', '--config', 'bad.json', '--out', 'bad');
    expect(bad.code).toBe(2);
    expect(bad.stderr).toMatch(/shading-viewports: scenes\[0\]: material "cardboard" is not a preset/);
    const missing = cli('grade', 'submissions', '--out', 'x');
    expect([missing.code, missing.stderr.trim()]).toEqual([
      2,
      'shading-viewports: grade needs --config <grading.json>',
    ]);
    expect(cli('grde').code).toBe(2);
  }, 600_000);

  it('grades Blinn-Phong, a model of the registry: the half-vector program passes, the Phong program handed in for it fails', () => {
    // Two submissions made from own-es300 by one change each: its Phong fragment shader with (N·H) in place of (R·V),
    // and the Phong fragment shader as it is.
    const own = join(course, 'submissions', 'own-es300');
    const phongFragment = readFileSync(join(own, 'phong.frag.glsl'), 'utf8');
    const blinnFragment = phongFragment
      .replace('vec3 R = normalize(-reflect(L, N));', 'vec3 H = normalize(L + V);')
      .replace('pow(max(dot(R, V), 0.0), uShininess)', 'pow(max(dot(N, H), 0.0), uShininess)');
    expect(blinnFragment).not.toBe(phongFragment);
    expect(blinnFragment).toContain('dot(N, H)');
    for (const [name, fragment] of [
      ['half-vector', blinnFragment],
      ['phong-as-blinn', phongFragment],
    ] as const) {
      const folder = join(course, 'blinn-class', name);
      cpSync(join(own, 'phong.vert.glsl'), join(folder, 'blinn-phong.vert.glsl'));
      writeFileSync(join(folder, 'blinn-phong.frag.glsl'), fragment);
    }
    const config = JSON.parse(readFileSync(join(course, 'grading.json'), 'utf8')) as { models: unknown };
    config.models = { 'blinn-phong': { vertex: 'blinn-phong.vert.glsl', fragment: 'blinn-phong.frag.glsl' } };
    writeFileSync(join(course, 'blinn.json'), JSON.stringify(config));
    const { code, stdout } = cli('grade', 'blinn-class', '--config', 'blinn.json', '--out', 'blinn-out');
    console.log(stdout);
    expect(code).toBe(1);
    const byName = Object.fromEntries(results('blinn-out').submissions.map((s) => [s.name, s]));
    expect(Object.keys(byName['half-vector']!.models)).toEqual(['blinn-phong']);
    expect(byName['half-vector']!.passed).toBe(true);
    expect(byName['phong-as-blinn']!.passed).toBe(false);
  }, 600_000);
});
