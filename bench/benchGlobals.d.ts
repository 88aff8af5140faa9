// What bench/lab.mjs's init script keeps in the lab's page: each verdict event with its time, the page's start and the
// last keystroke (performance.now() milliseconds).
export {};

declare global {
  interface Window {
    benchVerdicts: { model: string; passed: boolean; at: number }[];
    benchStart: number;
    benchLastKey: number;
  }
}
