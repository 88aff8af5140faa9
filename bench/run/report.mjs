// @ts-check
// The report: the table of figures against their targets, printed, and the checks written into the results.
import { MB, fmt, kB, label, spread } from './format.mjs';
import { TARGETS, results } from './setup.mjs';

export function check(name, value, target, pass) {
  results.checks.push({ name, value, target, pass });
}

export function report() {
  const rows = [];
  const row = (metric, component, baseline, ratio, target, pass) =>
    rows.push([metric, component, baseline, ratio, target, pass === undefined ? '' : pass ? 'pass' : 'FAIL']);
  for (const [n, f] of Object.entries(results.frames)) {
    row(
      `frame ${label(n)} ms (min/med/p95/max, n=${f.component.n})`,
      spread(f.component),
      spread(f.baseline),
      fmt(f.ratio, 3),
      `≤ ${f.target}`,
      f.pass,
    );
    row(
      `  paired ratios min/med/max; ratio of minima`,
      `${fmt(f.pairedRatio.min, 2)} / ${fmt(f.pairedRatio.median, 3)} / ${fmt(f.pairedRatio.max, 2)}`,
      '',
      fmt(f.component.min / f.baseline.min, 3),
      '',
      undefined,
    );
    check(`frame time ratio ${label(n)}`, f.ratio, `≤ ${f.target}`, f.pass);
    row(
      `  of which wait for rAF (median)`,
      fmt(f.waitForFrameMs.component.median),
      fmt(f.waitForFrameMs.baseline.median),
      '',
      '',
      undefined,
    );
    row(
      `  of which read-back/GPU (median)`,
      fmt(f.readBackMs.component.median),
      fmt(f.readBackMs.baseline.median),
      '',
      '',
      undefined,
    );
    row(
      `  draws per frame; pixel mismatches`,
      `${fmt(f.drawsPerFrame.component, 2)}`,
      `${fmt(f.drawsPerFrame.baseline, 2)}`,
      `${f.pixelMismatches} of ${f.component.n}`,
      '3; 0',
      f.drawsPerFrame.component <= 3 && f.pixelMismatches === 0,
    );
    if (f.glCallsPer2Frames) {
      const calls = (c) =>
        Object.entries(c)
          .map(([k, v]) => `${k} ${v}`)
          .join(', ');
      row(
        `  WebGL calls in 2 frames (drawing calls the same on both pages: ${f.sameGlCalls})`,
        calls(f.glCallsPer2Frames.component),
        f.sameGlCalls ? 'same' : calls(f.glCallsPer2Frames.baseline),
        '',
        'same',
        f.sameGlCalls,
      );
      check(`same WebGL calls per frame ${label(n)}`, f.sameGlCalls, 'true', f.sameGlCalls);
    }
  }
  for (const [n, f] of Object.entries(results.propFrames ?? {})) {
    row(
      `redraw after a prop change (${f.prop}) ${label(n)} ms (min/med/p95/max, n=${f.component.n})`,
      spread(f.component),
      spread(f.baseline),
      fmt(f.ratio, 3),
      `≤ ${f.target}`,
      f.pass,
    );
    row(
      `  paired ratios min/med/max; ratio of minima`,
      `${fmt(f.pairedRatio.min, 2)} / ${fmt(f.pairedRatio.median, 3)} / ${fmt(f.pairedRatio.max, 2)}`,
      '',
      fmt(f.component.min / f.baseline.min, 3),
      '',
      undefined,
    );
    row(
      `  of which wait for rAF (median); read-back/GPU (median)`,
      `${fmt(f.waitForFrameMs.component.median)}; ${fmt(f.readBackMs.component.median)}`,
      `${fmt(f.waitForFrameMs.baseline.median)}; ${fmt(f.readBackMs.baseline.median)}`,
      '',
      '',
      undefined,
    );
    row(
      `  draws per redraw; pixel mismatches`,
      fmt(f.drawsPerFrame.component, 2),
      fmt(f.drawsPerFrame.baseline, 2),
      `${f.pixelMismatches} of ${f.component.n}`,
      '3; 0',
      f.drawsPerFrame.component <= 3 && f.pixelMismatches === 0,
    );
    check(`prop-change redraw ratio ${label(n)}`, f.ratio, `≤ ${f.target}`, f.pass);
  }
  for (const [n, f] of Object.entries(results.firstFrame)) {
    row(
      `first frame ${label(n)} ms (min/med/p95/max, n=${f.component.n})`,
      spread(f.component),
      spread(f.baseline),
      fmt(f.ratio, 3),
      `≤ ${f.target}`,
      f.pass,
    );
    row(
      `  component with controls={false} (no panel)`,
      spread(f.componentNoPanel),
      '',
      fmt(f.componentNoPanel.median / f.baseline.median, 3),
      '',
      undefined,
    );
    row(
      `  paired ratios min/med/max; ratio of minima`,
      `${fmt(f.pairedRatio.min, 2)} / ${fmt(f.pairedRatio.median, 3)} / ${fmt(f.pairedRatio.max, 2)}`,
      '',
      fmt(f.component.min / f.baseline.min, 3),
      '',
      undefined,
    );
    check(`first frame ratio ${label(n)}`, f.ratio, `≤ ${f.target}`, f.pass);
  }
  if (results.idle) {
    row(
      `idle draws in ${results.idle.ms / 1000} s`,
      String(results.idle.component),
      String(results.idle.baseline),
      '',
      `${results.idle.target}`,
      results.idle.pass,
    );
    check('idle draws', results.idle.component, `${results.idle.target}`, results.idle.pass);
  }
  if (results.drag) {
    for (const d of [results.drag.paced, results.drag.fast]) {
      const what = d.paced ? 'paced (waits for each frame)' : 'fast (no waiting)';
      const passCommits = d.componentTreeCommits <= TARGETS.dragCommits;
      const passDraws = d.drawsPerStep <= TARGETS.dragDrawsPerStep;
      row(
        `drag ${d.steps} steps ${what}: component-tree commits`,
        String(d.componentTreeCommits),
        '',
        '',
        `${TARGETS.dragCommits}`,
        passCommits,
      );
      row(
        `  Profiler onRender calls / panel-only commits / r3f commits`,
        `${d.profilerCommits} / ${d.panelOnlyCommits} / ${d.canvasRendererCommits}`,
        '',
        '',
        '',
        undefined,
      );
      row(
        `  draws (per step); stalled steps`,
        `${d.draws} (${fmt(d.drawsPerStep, 2)}); ${d.stalledSteps}`,
        '',
        '',
        `≤ ${TARGETS.dragDrawsPerStep}/step`,
        passDraws,
      );
      check(
        `drag ${d.paced ? 'paced' : 'fast'} component-tree commits`,
        d.componentTreeCommits,
        `${TARGETS.dragCommits}`,
        passCommits,
      );
      check(
        `drag ${d.paced ? 'paced' : 'fast'} draws per step`,
        d.drawsPerStep,
        `≤ ${TARGETS.dragDrawsPerStep}`,
        passDraws,
      );
    }
  }
  for (const h of results.handoff ?? []) {
    row(
      `hand-off ${h.size}×${h.size} px (in a ${h.sharedSize}² shared canvas): render+drawImage+read-back vs render+read-back ms`,
      spread(h.handoff),
      spread(h.shared),
      fmt(h.ratio, 3),
      '',
      undefined,
    );
    row(
      `  per viewport: hand-off cost (difference of medians); vs a WebGL canvas of its own`,
      `${fmt(h.costPerViewportMs, 2)} ms`,
      spread(h.own),
      fmt(h.ratioToOwnCanvas, 3),
      '',
      undefined,
    );
    row(
      `  pixel mismatches between the three variants`,
      `${h.pixelMismatches} of ${h.handoff.n}`,
      '',
      '',
      '0',
      h.pixelMismatches === 0,
    );
  }
  for (const f of results.figureHandoff ?? []) {
    row(
      `figure hand-off ${f.triangles / 1000}k, 3 views of ${f.size} px: one context copying (drawImage) vs a WebGL canvas per view ms`,
      spread(f.copy),
      spread(f.own),
      fmt(f.copyRatio, 3),
      '',
      undefined,
    );
    row(
      `  one OffscreenCanvas transferring its frames (transferToImageBitmap) vs a WebGL canvas per view`,
      spread(f.transfer),
      spread(f.own),
      fmt(f.transferRatio, 3),
      '',
      undefined,
    );
    row(
      `  blocks whose last pixels differed between the variants`,
      String(f.pixelMismatches),
      '',
      '',
      '0',
      f.pixelMismatches === 0,
    );
  }
  if (results.wall) {
    const w = results.wall;
    const runs = w.runs
      .map((r) =>
        r.allReadyMs === null
          ? `${r.viewportsDrawn} of ${r.viewports} drawn, ${r.instancesReady} ready (${r.stopped} at ${fmt(r.elapsedMs / 1000)} s)`
          : `${fmt(r.allReadyMs, 0)}`,
      )
      .join('; ');
    row(
      `wall: ${w.instances} figures, ${w.window.width}×${w.window.height}, ${label(w.triangles)}: mount to all ${w.expectedViewports} viewports ready and shaded ms`,
      w.allReadyMs ? spread(w.allReadyMs) : 'not all drawn',
      '',
      '',
      `${w.expectedViewports} of ${w.expectedViewports}`,
      w.passDrawn,
    );
    row(`  each run`, runs, '', '', '', undefined);
    row(
      `  WebGL contexts created (lost); viewport CSS px (canvas px)`,
      `${w.contextsCreated} (${w.contextsLost}); ${fmt(w.runs[0].viewportCssWidth)} (${w.runs[0].canvasWidth})`,
      '',
      '',
      '',
      undefined,
    );
    row(
      `  GPU buffer bytes live vs one copy of the mesh per figure`,
      MB(w.gpuBufferBytesLive),
      `${w.instances} × ${MB(w.meshBytes)}`,
      fmt(w.bufferRatio, 3),
      `≤ ${w.targets.bufferRatio}`,
      w.passBuffers,
    );
    check('wall viewports drawn', w.viewportsDrawn, `${w.expectedViewports}`, w.passDrawn);
    check('wall GPU buffer ratio', w.bufferRatio, `≤ ${w.targets.bufferRatio}`, w.passBuffers);
  }
  for (const p of results.parse.node) {
    row(`parse (Node) ${p.name}: JSON.parse ms`, '', spread(p.jsonParse), '', '', undefined);
    row(
      `  parseCourseMesh(JSON.parse) ms`,
      spread(p.parseCourseMesh),
      '',
      fmt(p.ratioParseCourseMesh, 3),
      `≤ ${p.target}`,
      p.ratioParseCourseMesh <= p.target,
    );
    row(
      `  loadMesh(bytes) ms; geometries per load`,
      `${spread(p.loadMeshBytes)}; ${p.geometriesPerLoad}`,
      '',
      fmt(p.ratioLoadMesh, 3),
      `≤ ${p.target}; 1`,
      p.ratioLoadMesh <= p.target && p.geometriesPerLoad === 1,
    );
    check(
      `parse Node ${p.name} parseCourseMesh ratio`,
      p.ratioParseCourseMesh,
      `≤ ${p.target}`,
      p.ratioParseCourseMesh <= p.target,
    );
    check(`parse Node ${p.name} loadMesh ratio`, p.ratioLoadMesh, `≤ ${p.target}`, p.ratioLoadMesh <= p.target);
  }
  for (const p of results.parse.browser) {
    row(
      `parse (browser) ${p.name}: loadMesh(bytes) vs JSON.parse ms`,
      spread(p.loadMeshBytes),
      spread(p.jsonParse),
      fmt(p.ratio, 3),
      `≤ ${p.target}`,
      p.pass,
    );
    if (p.worker !== false) check(`parse browser ${p.name} loadMesh ratio`, p.ratio, `≤ ${p.target}`, p.pass);
  }
  for (const [n, g] of Object.entries(results.geometries)) {
    const pass = g.component.rendered === TARGETS.geometriesPerMesh;
    row(
      `context attributes equal (antialias ${g.contextAttributes.component?.antialias}, alpha ${g.contextAttributes.component?.alpha})`,
      String(g.sameContextAttributes),
      '',
      '',
      'true',
      g.sameContextAttributes,
    );
    check(`same context attributes ${label(n)}`, g.sameContextAttributes, 'true', g.sameContextAttributes);
    row(
      `CPU geometries ${label(n)}: drawn by the 3 canvases (created)`,
      `${g.component.rendered} (${g.component.createdLarge} large)`,
      `${g.baseline.rendered} (${g.baseline.createdLarge} large)`,
      '',
      '1',
      pass,
    );
    check(`geometries drawn ${label(n)}`, g.component.rendered, '1', pass);
  }
  for (const [n, m] of Object.entries(results.memory)) {
    const c = m.component;
    const b = m.baseline;
    row(
      `memory ${label(n)}: JS heap after mount (added by mount)`,
      `${MB(c.jsHeapUsed)} (${MB(c.jsHeapUsedByMount)})`,
      `${MB(b.jsHeapUsed)} (${MB(b.jsHeapUsedByMount)})`,
      fmt(c.jsHeapUsed / b.jsHeapUsed, 2),
      '',
      undefined,
    );
    row(
      `  array buffers (added by mount)`,
      `${MB(c.backingStore)} (${MB(c.backingStoreByMount)})`,
      `${MB(b.backingStore)} (${MB(b.backingStoreByMount)})`,
      c.backingStore && b.backingStore ? fmt(c.backingStore / b.backingStore, 2) : '',
      '',
      undefined,
    );
    row(
      `  GPU buffer bytes (live, 3 contexts)`,
      MB(c.gpuBufferBytes),
      MB(b.gpuBufferBytes),
      fmt(c.gpuBufferBytes / b.gpuBufferBytes, 3),
      '',
      undefined,
    );
  }
  if (results.size) {
    const s = results.size;
    const upFront = s.upFrontGzip ?? s.packageGzip;
    row(
      `size: gzip the main entry loads up front (entry + static imports; peers excluded)`,
      kB(upFront),
      '',
      '',
      `≤ ${kB(s.budgets.package)}`,
      upFront <= s.budgets.package,
    );
    if (s.firstMeshGzip) {
      row(
        `  with what the first picture of a BufferGeometry needs`,
        kB(s.firstMeshGzip.geometry),
        '',
        '',
        '',
        undefined,
      );
      row(
        `  with what the first picture of mesh="teapot" needs (its data excluded)`,
        kB(s.firstMeshGzip.teapot),
        '',
        '',
        '',
        undefined,
      );
    }
    row(
      `  everything the entry can load (every format, worker, export; teapot data excluded)`,
      kB(s.packageGzip),
      '',
      '',
      '',
      undefined,
    );
    for (const f of s.files)
      row(
        `  ${f.file}${f.loaded ? ` (${f.loaded})` : ''}${f.counted ? '' : ` (not counted: ${f.note})`}`,
        kB(f.gzip),
        '',
        '',
        '',
        undefined,
      );
    for (const o of s.others ?? [])
      row(
        `  other entry ${o.subpath} (${o.file}, with its chunks; not in the budget)`,
        kB(o.gzip),
        '',
        '',
        '',
        undefined,
      );
    row(
      `size: standalone element bundle gzip`,
      s.standaloneGzip === null ? 'not built yet' : kB(s.standaloneGzip),
      '',
      '',
      `≤ ${kB(s.budgets.standalone)}`,
      s.standaloneGzip === null ? undefined : s.standaloneGzip <= s.budgets.standalone,
    );
    check('size dist gzip up front', upFront, `≤ ${s.budgets.package}`, upFront <= s.budgets.package);
    if (s.standaloneGzip !== null)
      check(
        'size standalone gzip',
        s.standaloneGzip,
        `≤ ${s.budgets.standalone}`,
        s.standaloneGzip <= s.budgets.standalone,
      );
  }
  const header = ['metric', 'component', 'baseline', 'ratio', 'target', ''];
  const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => String(r[i]).length)));
  const line = (r) => r.map((c, i) => String(c).padEnd(widths[i])).join(' | ');
  console.log(`\n${results.meta.command} — ${results.meta.renderer}`);
  console.log(
    `load average ${results.meta.loadAverageStart.join(' ')} → ${results.meta.loadAverageEnd.join(' ')} on ${results.meta.cpus} cores; ${results.meta.durationS} s\n`,
  );
  console.log(line(header));
  console.log(widths.map((w) => '-'.repeat(w)).join('-|-'));
  for (const r of rows) console.log(line(r));
  if (results.profile) {
    for (const [name, p] of Object.entries(results.profile)) {
      console.log(`\nprofile ${name} (${p.totalMs} ms sampled; ${p.file})`);
      for (const m of p.modules.slice(0, 8)) console.log(`  ${fmt(m.ms).padStart(8)} ms  ${m.what}`);
      console.log('  top functions (self time):');
      for (const f of p.functions.slice(0, 12)) console.log(`  ${fmt(f.ms).padStart(8)} ms  ${f.what}`);
    }
  }
  if (results.pageErrors.length > 0) console.log(`\npage errors:\n  ${results.pageErrors.join('\n  ')}`);
  const failed = results.checks.filter((c) => !c.pass);
  console.log(
    `\n${results.checks.length - failed.length} of ${results.checks.length} targets met${failed.length ? `; not met: ${failed.map((c) => c.name).join(', ')}` : ''}`,
  );
}
