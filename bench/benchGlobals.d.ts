// What bench/lab.mjs's init script keeps in the lab's page: each verdict event with its time, the page's start and
// each model's last keystroke (performance.now() milliseconds), with the model being typed in.
export {};

declare global {
  interface Window {
    benchVerdicts: { model: string; passed: boolean; at: number }[];
    benchStart: number;
    benchLastKeys: Record<string, number>;
    benchModel: string | undefined;
  }
}
