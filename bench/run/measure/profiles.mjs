// @ts-check
// CPU profiles of frames and first frames (--profile).
import { pageFor } from '../BenchPage.mjs';
import { results } from '../setup.mjs';

export async function measureProfiles(pages) {
  const triangles = 10_000;
  const out = {};
  for (const kind of ['component', 'baseline']) {
    const page = pages[kind];
    await page.open(pageFor[kind]);
    await page.evaluate((n) => window.bench.makeMesh(n), triangles);
    await page.startProfile();
    await page.evaluate(() => window.bench.mount());
    out[`${kind}FirstFrame`] = await page.stopProfile(`${kind}-first-frame-10k`);
    for (let i = 0; i < 3; i++) await page.evaluate(() => window.bench.frame());
    await page.startProfile();
    for (let i = 0; i < 20; i++) await page.evaluate(() => window.bench.frame());
    out[`${kind}Frames`] = await page.stopProfile(`${kind}-20-frames-10k`);
  }
  // The course-JSON load of the teapot, many times over, against JSON.parse alone.
  const page = pages.baseline;
  await page.open('parse.html');
  await page.startProfile();
  await page.evaluate(() => window.parseBench.run('/data/teapot.json', 20, 20));
  out.parseTeapot = await page.stopProfile('parse-teapot-browser');
  results.profile = out;
}
