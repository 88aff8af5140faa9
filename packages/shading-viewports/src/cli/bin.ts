// The `shading-viewports` command (package.json "bin"): see main.ts.
import { main } from './main';

/** Once main has answered, the process ends within this; anything still open then is named on stderr. */
const EXIT_GRACE_MS = 5000;

function exitSoon(code: number): void {
  process.exitCode = code;
  setTimeout(() => {
    const open = process.getActiveResourcesInfo().filter((kind) => kind !== 'TTYWrap' && kind !== 'Timeout');
    console.error(`shading-viewports: resources left open after the run (${open.join(', ') || 'none named'}); exiting`);
    process.exit(code);
  }, EXIT_GRACE_MS).unref();
}

main(process.argv.slice(2)).then(exitSoon, (error: unknown) => {
  console.error(error);
  exitSoon(2);
});
