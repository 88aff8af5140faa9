/**
 * Chromium's flags for the package's pictures, in one place: WebGL2 on the CPU (ANGLE on SwiftShader), the same pixels
 * on every machine, and no background traffic. The grading CLI (launchChromium), Playwright's config (and so every
 * spec and the baselines) and the benches launch Chromium with exactly these, in this order: baselines made with other
 * flags differ.
 */
export const CHROMIUM_ARGS: string[] = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
];
