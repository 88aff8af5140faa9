// The driver methods both benchmark pages share, so that the component and the baseline are driven the same way.
import type { BenchPage } from './benchTypes';
import { glCensus, resetDraws, webglCounters } from './instrumentWebGL';
import { whenReadyAndDrawn } from './syncFrame';

/** `frame` (an ArrowRight on the first canvas under `host`, timed to the read-back), `glCensus` and `idle`. */
export function sharedDriver(host: Element): Pick<BenchPage, 'frame' | 'glCensus' | 'idle'> {
  const driver: Pick<BenchPage, 'frame' | 'glCensus' | 'idle'> = {
    frame() {
      const canvas = host.querySelector('canvas');
      if (!canvas) throw new Error('mount first');
      const start = performance.now();
      const drawn = whenReadyAndDrawn(host, start);
      canvas.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowRight', bubbles: true, cancelable: true }));
      return drawn;
    },
    glCensus(frames) {
      return glCensus(async () => {
        for (let i = 0; i < frames; i++) await driver.frame();
      });
    },
    async idle(ms) {
      resetDraws();
      await new Promise((wake) => setTimeout(wake, ms));
      return webglCounters.draws;
    },
  };
  return driver;
}
