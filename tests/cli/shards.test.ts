// Proves, without a browser, how the CLI splits a class and joins it again: `--shard i/n` (shardOf, parseShard) takes
// every n-th submission in name order from the i-th, so the shards are disjoint and cover the class, and `merge`
// (mergeResults) joins saved shard results (results.json files written here) into the class's results.json, junit.xml
// and report.html, with their pictures, and refuses shards that overlap or graded other scenes. A shard graded in
// Chromium and merged is tests/cli/courseFolder.test.ts's.
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { GradingResults, SubmissionResult } from '../../packages/shading-viewports/src/cli/gradingResults';
import { mergeResults } from '../../packages/shading-viewports/src/cli/mergeResults';
import { parseShard, shardOf } from '../../packages/shading-viewports/src/cli/submissions';
import { seededRandom } from '../oracles/seededRandom';

describe('shardOf and parseShard', () => {
  it('takes every n-th item in order, from the i-th', () => {
    const names = ['a', 'b', 'c', 'd', 'e', 'f', 'g'];
    expect(shardOf(names, { index: 1, count: 3 })).toEqual(['a', 'd', 'g']);
    expect(shardOf(names, { index: 2, count: 3 })).toEqual(['b', 'e']);
    expect(shardOf(names, { index: 3, count: 3 })).toEqual(['c', 'f']);
    expect(shardOf(names, { index: 1, count: 1 })).toEqual(names);
    expect(shardOf(names, { index: 9, count: 9 })).toEqual([]);
    expect(shardOf(names, null)).toEqual(names);
    expect(shardOf(names, null)).not.toBe(names);
  });

  it('splits any class into disjoint shards that cover it, none more than one bigger than another (seeded)', () => {
    const random = seededRandom(20261225);
    for (let round = 0; round < 200; round++) {
      const size = Math.floor(random() * 40);
      const items = Array.from({ length: size }, (_, i) => `s${i}`);
      const count = 1 + Math.floor(random() * 8);
      const shards = Array.from({ length: count }, (_, i) => shardOf(items, { index: i + 1, count }));
      const all = shards.flat();
      expect(new Set(all).size, `${size} in ${count}`).toBe(all.length);
      expect([...all].sort((a, b) => Number(a.slice(1)) - Number(b.slice(1)))).toEqual(items);
      for (const shard of shards) {
        expect(shard).toEqual(items.filter((item) => shard.includes(item)));
        expect(shard.length).toBeGreaterThanOrEqual(Math.floor(size / count));
        expect(shard.length).toBeLessThanOrEqual(Math.ceil(size / count));
      }
    }
  });

  it('reads i/n, and refuses anything else with a sentence', () => {
    expect(parseShard(undefined)).toBeNull();
    expect(parseShard('2/4')).toEqual({ index: 2, count: 4 });
    expect(parseShard('1/1')).toEqual({ index: 1, count: 1 });
    for (const text of ['0/2', '3/2', '1/0', '2', '1/2/3', 'a/b', ' 1/2', '-1/2', ''])
      expect(() => parseShard(text), text).toThrow(
        `--shard must be i/n with 1 ≤ i ≤ n, such as --shard 2/4, got "${text}"`,
      );
  });
});

const SCENES: GradingResults['scenes'] = [
  { name: 'teapot', mesh: 'teapot', width: 301, height: 257 },
  { name: 'sphere', mesh: 'sphere', width: 240.5, height: 333.25 },
];

/** A saved submission result: one Phong model over SCENES, its pictures under pictures/<name>/. */
function submission(name: string, passed: boolean): SubmissionResult {
  const scenes = SCENES.map((scene, i) => ({
    name: scene.name,
    meanError: passed ? 0.1 : 12.5,
    offFraction: passed ? 0 : 0.25,
    worstError: passed ? 1 : 80,
    compared: 5000 + i,
    passed,
    failures: passed ? [] : ['mean error 12.500 levels is over 1 level'],
    width: Math.floor(scene.width),
    height: Math.floor(scene.height),
    pictures: {
      submission: `pictures/${name}/${i}-submission.png`,
      reference: `pictures/reference-${i}.png`,
      difference: `pictures/${name}/${i}-difference.png`,
    },
    points: passed ? 1 : 0,
    maxPoints: 1,
    hidden: false,
    diagnosis: null,
  }));
  const points = passed ? 2 : 0;
  return {
    name,
    outputName: name,
    passed,
    seconds: 1.5,
    score: points,
    maxScore: 2,
    models: { phong: { passed, error: null, scenes, points, maxPoints: 2 } },
  };
}

let root = '';
/** Writes a shard's --out folder as the CLI leaves it: results.json and the pictures it names. */
function saveShard(folder: string, shard: string, submissions: SubmissionResult[], scenes = SCENES): string {
  const dir = join(root, folder);
  const results: GradingResults = { passed: submissions.every((s) => s.passed), scenes, shard, submissions };
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, 'results.json'), JSON.stringify(results));
  for (const picture of submissions.flatMap((s) => s.models.phong!.scenes.flatMap((c) => Object.values(c.pictures!)))) {
    mkdirSync(join(dir, picture, '..'), { recursive: true });
    writeFileSync(join(dir, picture), `png of ${folder}/${picture}`);
  }
  return dir;
}

beforeAll(() => {
  root = mkdtempSync(join(tmpdir(), 'shading-viewports-shards-'));
});
afterAll(() => {
  if (root) rmSync(root, { recursive: true, force: true });
});

describe('merge, on saved shard results', () => {
  it("joins the shards into the class's results in name order, with junit.xml, report.html and every picture", () => {
    const one = saveShard('shard-1', '1/2', [submission('ada', true), submission('cy', false)]);
    const two = saveShard('shard-2', '2/2', [submission('bo', true), submission('dee', true)]);
    const out = join(root, 'merged');
    const merged = mergeResults([one, two], out);
    const written = JSON.parse(readFileSync(join(out, 'results.json'), 'utf8')) as GradingResults;
    expect(written).toEqual(merged);
    expect(written).toEqual({
      passed: false,
      scenes: SCENES,
      shard: null,
      submissions: [submission('ada', true), submission('bo', true), submission('cy', false), submission('dee', true)],
    });
    const junit = readFileSync(join(out, 'junit.xml'), 'utf8');
    expect(junit.match(/<testcase /g)).toHaveLength(4);
    expect(junit.match(/<failure /g)).toHaveLength(1);
    expect(junit).toContain('<testcase classname="cy" name="phong"');
    for (const name of ['ada', 'bo', 'cy', 'dee'])
      for (const file of ['0-submission.png', '1-difference.png'])
        expect(readFileSync(join(out, 'pictures', name, file), 'utf8')).toMatch(
          new RegExp(`^png of shard-[12]/pictures/${name}/`),
        );
    expect(existsSync(join(out, 'pictures', 'reference-1.png'))).toBe(true);
    const html = readFileSync(join(out, 'report.html'), 'utf8');
    const inlined = [...html.matchAll(/src="data:image\/png;base64,([^"]+)"/g)].map((m) =>
      Buffer.from(m[1]!, 'base64').toString(),
    );
    expect(inlined).toHaveLength(4 * 2 * 3);
    expect(inlined).toContain('png of shard-2/pictures/dee/1-submission.png');
  });

  it('refuses a submission in two shards, shards of other scenes, a folder without results, and no folder', () => {
    const one = saveShard('a-1', '1/2', [submission('ada', true)]);
    const again = saveShard('a-2', '2/2', [submission('ada', false)]);
    expect(() => mergeResults([one, again], join(root, 'a-out'))).toThrow(
      `ada is in ${one} and in ${again}; each submission must be in one shard only`,
    );
    const other = saveShard('a-3', '2/2', [submission('bo', true)], SCENES.slice(0, 1));
    expect(() => mergeResults([one, other], join(root, 'a-out'))).toThrow(
      `${other} graded other scenes than ${one}; merge shards of one config only`,
    );
    const empty = join(root, 'a-empty');
    mkdirSync(empty);
    expect(() => mergeResults([one, empty], join(root, 'a-out'))).toThrow(
      `${empty} has no results.json: give the --out folders of the shards`,
    );
    writeFileSync(join(empty, 'results.json'), '{ not json');
    expect(() => mergeResults([one, empty], join(root, 'a-out'))).toThrow(
      `${join(empty, 'results.json')} is not valid JSON`,
    );
    expect(() => mergeResults([], join(root, 'a-out'))).toThrow('merge needs the --out folders of the shards');
    expect(existsSync(join(root, 'a-out'))).toBe(false);
  });
});
