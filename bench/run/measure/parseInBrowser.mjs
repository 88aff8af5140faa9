// @ts-check
// Mesh parsing in the browser (parse.html).
import { summary } from '../../lib/stats.mjs';
import { PLAN, TARGETS, log, results } from '../setup.mjs';

export async function measureParseInBrowser(page) {
  for (const worker of [true, false]) {
    await page.open(worker ? 'parse.html' : 'parse.html?worker=0');
    for (const item of PLAN.parse) {
      const s = await page.evaluate(
        ([url, rounds, perRound]) => window.parseBench.run(url, rounds, perRound),
        [`/data/${item.file}`, item.rounds, item.perRound],
      );
      const j = summary(s.jsonParse);
      const l = summary(s.loadMeshBytes);
      const name = worker ? item.name : `${item.name}, Worker unavailable`;
      results.parse.browser.push({
        name,
        worker,
        bytes: s.bytes,
        jsonParse: j,
        loadMeshBytes: l,
        ratio: l.median / j.median,
        target: TARGETS.parseRatio,
        pass: l.median / j.median <= TARGETS.parseRatio,
        geometriesPerLoad: s.geometriesPerLoad,
      });
      log(`browser parse ${name}: loadMesh ${l.median.toFixed(1)} ms vs JSON.parse ${j.median.toFixed(1)} ms`);
    }
  }
}
