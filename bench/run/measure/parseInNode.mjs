// @ts-check
// Mesh parsing in Node: JSON.parse against loadMesh's reader.
import { join } from 'node:path';
import { summary } from '../../lib/stats.mjs';
import { DATA_CACHE, MILLION_FILE, PLAN, TARGETS, TEAPOT, log, results } from '../setup.mjs';

export async function measureParseInNode(parseModule) {
  for (const item of PLAN.parse) {
    const path = item.file === MILLION_FILE ? join(DATA_CACHE, MILLION_FILE) : TEAPOT;
    const s = await parseModule.benchParseFile(item.name, path, item.rounds, item.perRound);
    const j = summary(s.jsonParse);
    const p = summary(s.parseCourseMesh);
    const l = summary(s.loadMeshBytes);
    results.parse.node.push({
      name: item.name,
      bytes: s.bytes,
      triangles: s.triangles,
      jsonParse: j,
      parseCourseMesh: p,
      loadMeshBytes: l,
      ratioParseCourseMesh: p.median / j.median,
      ratioLoadMesh: l.median / j.median,
      target: TARGETS.parseRatio,
      pass: p.median / j.median <= TARGETS.parseRatio && l.median / j.median <= TARGETS.parseRatio,
      geometriesPerLoad: s.geometriesPerLoad,
    });
    log(
      `node parse ${item.name}: parseCourseMesh ${p.median.toFixed(1)} / loadMesh ${l.median.toFixed(1)} vs JSON.parse ${j.median.toFixed(1)} ms`,
    );
  }
}
