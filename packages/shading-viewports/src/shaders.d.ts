// GLSL files are imported as plain strings (`?raw`); the build inlines them, so users need no loader.
declare module '*.glsl?raw' {
  const source: string;
  export default source;
}
