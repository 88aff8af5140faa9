import { existsSync, readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { GradingResults, ModelResult, SceneResult } from './gradingResults';
import type { SubmissionTest } from './formats/SubmissionTest';
import { submissionTests, testTotals } from './formats/submissionTests';
import { notJudgedWarnings } from './notJudgedWarnings';

function escapeHtml(text: string): string {
  return text.replace(/[<>&"]/g, (c) => ({ '<': '&lt;', '>': '&gt;', '&': '&amp;', '"': '&quot;' })[c] as string);
}

// Text colours are at least 4.5:1 on the page's background (#fafafa): pass #0a6b2f 6.4:1, fail #b00020 7.0:1,
// captions #555 7.1:1. A verdict is always a word as well, never a colour alone. Pictures shrink to the width of a
// 320 px window and the summary table scrolls in its own region (WCAG 1.4.10).
const STYLE = `
body { font: 14px/1.45 system-ui, sans-serif; margin: 24px; color: #1d1d1d; background: #fafafa; }
@media (max-width: 480px) { body { margin: 12px; } }
h1 { font-size: 22px; } h2 { font-size: 18px; margin-top: 36px; border-top: 1px solid #ccc; padding-top: 16px; } h3 { font-size: 15px; } h4 { font-size: 14px; margin: 0 0 4px; }
.table { overflow-x: auto; max-width: 100%; }
table.summary { border-collapse: collapse; } table.summary td, table.summary th { border: 1px solid #ccc; padding: 3px 8px; text-align: left; }
table.summary caption { text-align: left; font-weight: 600; padding: 0 0 4px; }
.pass { color: #0a6b2f; font-weight: 600; } .fail { color: #b00020; font-weight: 600; }
pre.error { background: #3c0c0c; color: #ffe9e9; padding: 10px 12px; border-radius: 4px; white-space: pre-wrap; overflow-wrap: anywhere; font: 12px/1.4 ui-monospace, Menlo, Consolas, monospace; }
.scene { display: flex; gap: 12px; align-items: flex-start; margin: 10px 0 18px; flex-wrap: wrap; }
.scene figure { margin: 0; max-width: 100%; } .scene figcaption { font-size: 12px; color: #555; }
.scene img { display: block; image-rendering: pixelated; border: 1px solid #999; max-width: 100%; height: auto; box-sizing: border-box; }
.numbers { font-size: 13px; min-width: min(260px, 100%); overflow-wrap: anywhere; }
a:focus-visible, .table:focus-visible { outline: 2px solid #1d1d1d; outline-offset: 2px; }
.warning { color: #6b4100; background: #fff4db; border-left: 4px solid #b06d00; padding: 6px 10px; }
`;

/** A PNG of the results folder as a data: URL, so the report is one file. */
function inline(folder: string, file: string): string {
  const path = join(folder, file);
  return existsSync(path) ? `data:image/png;base64,${readFileSync(path).toString('base64')}` : '';
}

/** A scene's numbers in words ('' where nothing was compared): the text beside its pictures and their alternatives. */
function measured(scene: SceneResult): string {
  return scene.meanError === null
    ? ''
    : `mean error ${scene.meanError.toFixed(3)} levels, ${(100 * (scene.offFraction ?? 0)).toFixed(2)} % of ${scene.compared} pixels off, worst ${scene.worstError}`;
}

/** What each picture is, said in its alternative text before the scene's numbers. */
const PICTURES = {
  submission: (model: string, scene: string) => `The submission's ${model} shading of ${scene}`,
  reference: (model: string, scene: string) => `The reference ${model} shading of ${scene}`,
  difference: (model: string, scene: string) =>
    `The difference of the submission's ${model} shading of ${scene} from the reference (black where equal, brighter with the error, red more than the tolerance off, blue not compared)`,
} as const;

function sceneHtml(folder: string, model: string, scene: SceneResult, test: SubmissionTest | undefined): string {
  const word = scene.notJudged ? 'not judged' : scene.passed ? 'pass' : 'fail';
  const numbers = [word, measured(scene)].filter(Boolean).join(', ');
  const picture = (kind: string, alt: string, file: string, caption: string) =>
    `<figure><img data-picture="${kind}" alt="${escapeHtml(alt)}" src="${inline(folder, file)}" width="${scene.width}" height="${scene.height}"><figcaption>${caption}</figcaption></figure>`;
  const figures = scene.pictures
    ? (['submission', 'reference', 'difference'] as const)
        .map((kind) => picture(kind, `${PICTURES[kind](model, scene.name)}: ${numbers}`, scene.pictures![kind], kind))
        .join('')
    : '';
  const verdict = verdictSpan(scene.passed, word);
  const d = scene.diagnosis;
  const mistake = d
    ? picture(
        'mistake',
        `The mistake "${d.description}" drawn in ${scene.name}: the submission is a mean of ${d.mistakeMean.toFixed(1)} levels from it and ${d.correctMean.toFixed(1)} from the correct shading`,
        d.picture,
        escapeHtml(d.description),
      )
    : '';
  const sentence = d
    ? `<b>Diagnosis:</b> matches <i>${escapeHtml(d.description)}</i> at a mean of ${d.mistakeMean.toFixed(1)} levels; the correct shading is ${d.correctMean.toFixed(1)} levels away`
    : '';
  const points = `points ${test?.points ?? Math.round(scene.points * 100) / 100} of ${test?.maxPoints ?? Math.round(scene.maxPoints * 100) / 100}${scene.hidden ? ' (hidden from students until after the due date)' : ''}`;
  const lines = [
    measured(scene),
    ...[scene.notJudged ?? '', ...scene.failures].map(escapeHtml),
    sentence,
    points,
  ].filter(Boolean);
  return `<div class="scene">${figures}${mistake}<div class="numbers"><h4>${escapeHtml(scene.name)}${scene.width ? ` (${scene.width} × ${scene.height})` : ''}: ${verdict}</h4>${lines.join('<br>')}</div></div>`;
}

function modelHtml(folder: string, model: string, result: ModelResult, tests: readonly SubmissionTest[]): string {
  const verdict = verdictSpan(result.passed, result.error ? result.error.code : undefined);
  const error = result.error
    ? `<pre class="error">${escapeHtml([result.error.message, result.error.log && !result.error.message.includes(result.error.log) ? result.error.log : ''].filter(Boolean).join('\n\n'))}</pre>`
    : '';
  return `<h3>${escapeHtml(model)}: ${verdict}</h3>${error}${result.scenes
    .map((scene, i) =>
      sceneHtml(
        folder,
        model,
        scene,
        tests.find((t) => t.model === model && t.scene === i),
      ),
    )
    .join('')}`;
}

/** A verdict as a word in its colour: the word says it, the colour only repeats it. */
const verdictSpan = (passed: boolean, word = passed ? 'pass' : 'fail') =>
  `<span class="${passed ? 'pass' : 'fail'}">${escapeHtml(word)}</span>`;

/**
 * report.html: one self-contained page (pictures inlined) with a summary table, then for each submission and model
 * its error (compile, link or binding, with the log and the lines it points at) and, for each scene, the
 * submission's picture, the reference, the difference heat map and the numbers. Accessible as WCAG 2.1 AA asks
 * (docs/accessibility.md): a language and a title, a banner and a main landmark, headings by submission (h2), model
 * (h3) and scene (h4), a table with a caption and scoped headers, and each picture's alternative text saying what it
 * shows and the scene's verdict with its numbers (tests/visual/a11yReport.spec.ts).
 */
export function reportHtml(results: GradingResults, folder: string): string {
  const models = [...new Set(results.submissions.flatMap((s) => Object.keys(s.models)))];
  const rows = results.submissions
    .map(
      (s) =>
        `<tr><th scope="row"><a href="#${encodeURIComponent(s.name)}">${escapeHtml(s.name)}</a></th><td>${verdictSpan(s.passed)}</td>${models
          .map((m) => {
            const r = s.models[m];
            return `<td>${r ? verdictSpan(r.passed, r.error ? r.error.code : undefined) : 'not graded'}</td>`;
          })
          .join('')}</tr>`,
    )
    .join('');
  const sections = results.submissions
    .map((s) => {
      // The points every format gives: the tests' rounded points, which sum to the config's total.
      const tests = submissionTests(s, results.scenes);
      const { score, maxScore } = testTotals(tests);
      return `<section><h2 id="${encodeURIComponent(s.name)}">${escapeHtml(s.name)}: ${verdictSpan(s.passed)}, ${score} of ${maxScore} points</h2>${Object.entries(
        s.models,
      )
        .map(([m, r]) => modelHtml(folder, m, r, tests))
        .join('')}</section>`;
    })
    .join('');
  const passed = results.submissions.filter((s) => s.passed).length;
  const heading = `Grading report${results.shard ? ` (shard ${escapeHtml(results.shard)})` : ''}: ${passed} of ${results.submissions.length} submissions passed`;
  return `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1"><title>${heading}</title><style>${STYLE}</style></head>
<body>
<header><h1>${heading}</h1>
<p>Scenes: ${results.scenes.map((s) => `${escapeHtml(s.name)} (${escapeHtml(s.mesh)}, ${s.width} × ${s.height} CSS px)`).join('; ')}. Difference: black where equal, brighter with the error, red more than the tolerance off, blue not compared.</p>${notJudgedWarnings(
    results,
  )
    .map((warning) => `\n<p class="warning">${escapeHtml(warning)}</p>`)
    .join('')}</header>
<main>
<div class="table" role="region" aria-label="Summary" tabindex="0"><table class="summary"><caption>Each submission's verdict, in all and by model</caption><thead><tr><th scope="col">submission</th><th scope="col">all</th>${models.map((m) => `<th scope="col">${escapeHtml(m)}</th>`).join('')}</tr></thead><tbody>${rows}</tbody></table></div>
${sections}
</main>
</body></html>
`;
}
