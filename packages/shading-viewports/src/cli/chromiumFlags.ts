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

/**
 * The grading CLI's flags (and doctor's): the suite's, with the page's compositing on the CPU too. The CLI reads each
 * canvas's own pixels (WebGL, still ANGLE on SwiftShader), never a screenshot, so its pictures are the same byte for
 * byte, and the GPU process keeps no compositor surfaces: about 40 MB less at the peak of one submission (issue 28's
 * 600 MB, docs/grading.md). The suite keeps GPU compositing: its baselines are screenshots.
 */
export const GRADING_CHROMIUM_ARGS: string[] = [...CHROMIUM_ARGS, '--disable-gpu-compositing'];
