// GLSL files are imported as plain strings (`?raw`); the build inlines them, so users need no loader.
declare module '*.glsl?raw' {
  const source: string;
  export default source;
}

// A Web Worker module, inlined by the build (`?worker&inline`): constructing it starts the worker.
declare module '*?worker&inline' {
  const WorkerConstructor: new () => Worker;
  export default WorkerConstructor;
}

// Vite's import of many files at once; the package uses it only for the `?raw` text of every file of shaders/.
interface ImportMeta {
  glob<T>(
    pattern: string | readonly string[],
    options: { query: '?raw'; import: 'default'; eager: true },
  ): Record<string, T>;
}
