// Writes dist/grading.schema.json: the JSON Schema of a grading config, made from the same field descriptions as the
// config's check (src/grading/), for courses' editors ("$schema" in their config). Run by `npm run build`.
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { runnerImport } from 'vite';

const source = fileURLToPath(new URL('../src/grading/checkGradingConfig.ts', import.meta.url));
const out = fileURLToPath(new URL('../dist/grading.schema.json', import.meta.url));
const { module } = await runnerImport(source, { configFile: false, logLevel: 'silent' });
writeFileSync(out, `${JSON.stringify(module.gradingJsonSchema(), null, 2)}\n`);
console.log(`wrote ${out}`);
