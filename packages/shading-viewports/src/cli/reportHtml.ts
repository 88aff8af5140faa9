import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { GradingResults, ModelResult, SceneResult } from './gradingResults';
import type { SubmissionTest } from './formats/SubmissionTest';
import { submissionTests, testTotals } from './formats/submissionTests';

function escapeHtml(text: string): string {
  return text.replace(/[<>&"]/g, (c) => ({ '<': '&lt;', '>': '&gt;', '&': '&amp;', '"': '&quot;' })[c] as string);
}

const STYLE = `
body { font: 14px/1.45 system-ui, sans-serif; margin: 24px; color: #1d1d1d; background: #fafafa; }
h1 { font-size: 22px; } h2 { font-size: 18px; margin-top: 36px; border-top: 1px solid #ccc; padding-top: 16px; } h3 { font-size: 15px; }
table.summary { border-collapse: collapse; } table.summary td, table.summary th { border: 1px solid #ccc; padding: 3px 8px; text-align: left; }
.pass { color: #0a6b2f; font-weight: 600; } .fail { color: #b00020; font-weight: 600; }
pre.error { background: #3c0c0c; color: #ffe9e9; padding: 10px 12px; border-radius: 4px; white-space: pre-wrap; font: 12px/1.4 ui-monospace, Menlo, Consolas, monospace; }
.scene { display: flex; gap: 12px; align-items: flex-start; margin: 10px 0 18px; flex-wrap: wrap; }
.scene figure { margin: 0; } .scene figcaption { font-size: 12px; color: #555; }
.scene img { display: block; image-rendering: pixelated; border: 1px solid #999; }
.numbers { font-size: 13px; min-width: 260px; }
`;

/** A PNG of the results folder as a data: URL, so the report is one file. */
function inline(folder: string, file: string): string {
  const path = join(folder, file);
  return existsSync(path) ? `data:image/png;base64,${readFileSync(path).toString('base64')}` : '';
}

function sceneHtml(folder: string, scene: SceneResult, test: SubmissionTest | undefined): string {
  const figures = scene.pictures
    ? (['submission', 'reference', 'difference'] as const)
        .map(
          (kind) =>
            `<figure><img alt="${kind}" src="${inline(folder, scene.pictures![kind])}" width="${scene.width}" height="${scene.height}"><figcaption>${kind}</figcaption></figure>`,
        )
        .join('')
    : '';
  const numbers =
    scene.meanError === null
      ? ''
      : `mean error ${scene.meanError.toFixed(3)} levels · ${(100 * (scene.offFraction ?? 0)).toFixed(2)} % of ${scene.compared} pixels off · worst ${scene.worstError}`;
  const verdict = scene.passed ? '<span class="pass">pass</span>' : '<span class="fail">fail</span>';
  const d = scene.diagnosis;
  const mistake = d
    ? `<figure><img alt="mistake" src="${inline(folder, d.picture)}" width="${scene.width}" height="${scene.height}"><figcaption>${escapeHtml(d.description)}</figcaption></figure>`
    : '';
  const sentence = d
    ? `<br><b>Diagnosis:</b> matches <i>${escapeHtml(d.description)}</i> at a mean of ${d.mistakeMean.toFixed(1)} levels; the correct shading is ${d.correctMean.toFixed(1)} levels away`
    : '';
  const points = `<br>points ${test?.points ?? Math.round(scene.points * 100) / 100} of ${test?.maxPoints ?? Math.round(scene.maxPoints * 100) / 100}${scene.hidden ? ' (hidden from students until after the due date)' : ''}`;
  return `<div class="scene">${figures}${mistake}<div class="numbers"><b>${escapeHtml(scene.name)}</b> (${scene.width} × ${scene.height}) ${verdict}<br>${numbers}${scene.failures.length ? `<br>${scene.failures.map(escapeHtml).join('<br>')}` : ''}${sentence}${points}</div></div>`;
}

function modelHtml(folder: string, model: string, result: ModelResult, tests: readonly SubmissionTest[]): string {
  const verdict = result.error
    ? `<span class="fail">${escapeHtml(result.error.code)}</span>`
    : result.passed
      ? '<span class="pass">pass</span>'
      : '<span class="fail">fail</span>';
  const error = result.error
    ? `<pre class="error">${escapeHtml([result.error.message, result.error.log && !result.error.message.includes(result.error.log) ? result.error.log : ''].filter(Boolean).join('\n\n'))}</pre>`
    : '';
  return `<h3>${escapeHtml(model)}: ${verdict}</h3>${error}${result.scenes
    .map((scene, i) =>
      sceneHtml(
        folder,
        scene,
        tests.find((t) => t.model === model && t.scene === i),
      ),
    )
    .join('')}`;
}

/**
 * report.html: one self-contained page (pictures inlined) with a summary table, then for each submission and model
 * its error (compile, link or binding, with the log and the lines it points at) and, for each scene, the
 * submission's picture, the reference, the difference heat map and the numbers.
 */
export function reportHtml(results: GradingResults, folder: string): string {
  const models = [...new Set(results.submissions.flatMap((s) => Object.keys(s.models)))];
  const rows = results.submissions
    .map(
      (s) =>
        `<tr><td><a href="#${encodeURIComponent(s.name)}">${escapeHtml(s.name)}</a></td><td class="${s.passed ? 'pass' : 'fail'}">${s.passed ? 'pass' : 'fail'}</td>${models
          .map((m) => {
            const r = s.models[m];
            return `<td class="${r?.passed ? 'pass' : 'fail'}">${r ? (r.error ? escapeHtml(r.error.code) : r.passed ? 'pass' : 'fail') : ''}</td>`;
          })
          .join('')}</tr>`,
    )
    .join('');
  const sections = results.submissions
    .map((s) => {
      // The points every format gives: the tests' rounded points, which sum to the config's total.
      const tests = submissionTests(s, results.scenes);
      const { score, maxScore } = testTotals(tests);
      return `<h2 id="${encodeURIComponent(s.name)}">${escapeHtml(s.name)}: <span class="${s.passed ? 'pass' : 'fail'}">${s.passed ? 'pass' : 'fail'}</span>, ${score} of ${maxScore} points</h2>${Object.entries(
        s.models,
      )
        .map(([m, r]) => modelHtml(folder, m, r, tests))
        .join('')}`;
    })
    .join('');
  const passed = results.submissions.filter((s) => s.passed).length;
  return `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Grading report</title><style>${STYLE}</style></head>
<body>
<h1>Grading report${results.shard ? ` (shard ${escapeHtml(results.shard)})` : ''}: ${passed} of ${results.submissions.length} submissions passed</h1>
<p>Scenes: ${results.scenes.map((s) => `${escapeHtml(s.name)} (${escapeHtml(s.mesh)}, ${s.width} × ${s.height} CSS px)`).join('; ')}. Difference: black where equal, brighter with the error, red more than the tolerance off, blue not compared.</p>
<table class="summary"><tr><th>submission</th><th>all</th>${models.map((m) => `<th>${escapeHtml(m)}</th>`).join('')}</tr>${rows}</table>
${sections}
</body></html>
`;
}
