// @ts-check
// The light-x slider dragged: commits of the component tree, draws per step.
import { PLAN, TARGETS, results } from '../setup.mjs';

/** The light-x slider drag, on the profiling page (React's profiling build, so <Profiler onRender> runs). */
export async function measureDrag(pages) {
  const page = pages.component;
  await page.open('profiling.html');
  await page.evaluate(() => window.bench.makeMesh(10_000));
  await page.evaluate(() => window.bench.mount());
  // The panel mounts once the first picture is on screen.
  await page.page.waitForFunction(() =>
    [...document.querySelectorAll('label')].some((l) => l.textContent?.trim() === 'light x'),
  );
  const slider = await page.evaluate(() => {
    const label = [...document.querySelectorAll('label')].find((l) => l.textContent?.trim() === 'light x');
    const input = label && document.getElementById(label.htmlFor);
    const track = input?.parentElement?.previousElementSibling;
    if (!(input instanceof HTMLInputElement) || !track) return null;
    const r = track.getBoundingClientRect();
    return { left: r.left, width: r.width, y: r.top + r.height / 2, value: input.value, id: input.id };
  });
  if (!slider) throw new Error("the panel's 'light x' slider was not found");
  const mouse = page.page.mouse;
  const value = () =>
    page.evaluate((id) => /** @type {HTMLInputElement} */ (document.getElementById(id)).value, slider.id);

  const drag = async (paced) => {
    const startX = slider.left + slider.width * 0.15;
    const stepX = (slider.width * 0.7) / PLAN.dragSteps;
    await mouse.move(startX, slider.y);
    let ready = (await page.evaluate(() => window.bench.counters())).readyCount;
    await mouse.down();
    ready = await page.evaluate(([n]) => window.bench.waitReadyCount(n, 15_000).catch(() => n), [ready]);
    await page.evaluate(() => window.bench.resetCounters());
    const commitsBefore = (
      await page.evaluate(() => /** @type {Required<typeof window.bench>} */ (window.bench).commits())
    ).length;
    const valueBefore = await value();
    let stalled = 0;
    const t0 = Date.now();
    for (let step = 1; step <= PLAN.dragSteps; step++) {
      await mouse.move(startX + step * stepX, slider.y);
      if (paced) {
        const next = await page.evaluate(([n]) => window.bench.waitReadyCount(n, 5_000).catch(() => -1), [ready]);
        if (next < 0) stalled++;
        else ready = next;
        // A step that brings no frame within 5 s means the slider no longer reaches the canvases: stop, and say so.
        if (stalled >= 3 && stalled === step) break;
      }
    }
    await mouse.up();
    // Let any frame still asked for land, then a little more: extra frames would show up here.
    await page.evaluate(() => new Promise((done) => setTimeout(done, 200)));
    await page.page.waitForFunction(
      () => document.querySelector('[data-shading-viewports]')?.getAttribute('data-ready') === 'true',
    );
    await page.evaluate(() => new Promise((done) => setTimeout(done, 500)));
    const wallMs = Date.now() - t0;
    const counters = await page.evaluate(() => window.bench.counters());
    const commits = (
      await page.evaluate(() => /** @type {Required<typeof window.bench>} */ (window.bench).commits())
    ).slice(commitsBefore);
    const dom = commits.filter((c) => c.renderer === 1);
    const componentCommits = dom.filter((c) => c.other.length > 0);
    const names = {};
    for (const c of componentCommits) for (const n of c.other) names[n] = (names[n] ?? 0) + 1;
    return {
      paced,
      steps: PLAN.dragSteps,
      stalledSteps: stalled,
      wallMs,
      valueBefore,
      valueAfter: await value(),
      draws: counters.webgl.draws,
      drawsPerStep: counters.webgl.draws / PLAN.dragSteps,
      profilerCommits: counters.profilerCommits,
      reactDomCommits: dom.length,
      componentTreeCommits: componentCommits.length,
      panelOnlyCommits: dom.length - componentCommits.length,
      canvasRendererCommits: commits.length - dom.length,
      componentTreeRendered: names,
    };
  };
  const paced = await drag(true);
  const fast = await drag(false);
  results.drag = {
    paced,
    fast,
    targets: { componentTreeCommits: TARGETS.dragCommits, drawsPerStep: TARGETS.dragDrawsPerStep },
    pass:
      paced.componentTreeCommits <= TARGETS.dragCommits &&
      fast.componentTreeCommits <= TARGETS.dragCommits &&
      paced.drawsPerStep <= TARGETS.dragDrawsPerStep &&
      fast.drawsPerStep <= TARGETS.dragDrawsPerStep,
  };
}
