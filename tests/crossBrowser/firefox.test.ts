// Proves Firefox ESR (Debian's, over WebDriver BiDi) draws the teapot as the reference renderer does, turns one viewport per drag, takes the keyboard journey (a turn, Home, the panel, a typed light), shows a 404 mesh's message, posts ready from a sandboxed cross-origin iframe, and, headless without WebGL, shows the CPU picture with its notice; it does not test antialiasing, other meshes or other Firefox versions.
import { describe, test } from 'vitest';
import { availability, describeBrowserWithWebGL, useBrowser } from './browserSuite';
import { checkCpuFallback, describeComparisons } from './checks';
import { openFirefox } from './sessions';

describeBrowserWithWebGL('Firefox ESR in a window (WebGL 2 on llvmpipe)', 'firefox', () => openFirefox('window'));

describe.skipIf(availability('headless Firefox', 'firefox-headless').skip)('headless Firefox (no WebGL)', () => {
  const { session, server } = useBrowser('firefox-headless', () => openFirefox('headless-without-webgl'));

  test('without WebGL: the CPU picture, a notice in each viewport and an error event WEBGL_UNAVAILABLE', async () => {
    console.log(describeComparisons('headless Firefox (CPU)', await checkCpuFallback(session(), server())));
  });
});
