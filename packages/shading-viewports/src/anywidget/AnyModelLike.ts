/**
 * The part of anywidget's front-end model that `render` uses: a trait's value by name, and `change:<name>` events
 * (JupyterLab, VS Code and Colab hand every widget such a model; a test can hand a small object of its own).
 */
export interface AnyModelLike {
  /** The trait's current value (undefined for a trait the Python class does not declare). */
  get(name: string): unknown;
  /** Calls `callback` after the trait named in `event` (`change:light`) changed. */
  on(event: string, callback: () => void): void;
  /** Stops calling `callback` for `event`. */
  off(event: string, callback: () => void): void;
}
