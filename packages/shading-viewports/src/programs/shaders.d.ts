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
