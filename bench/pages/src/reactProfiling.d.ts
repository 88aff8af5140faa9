// react-dom's profiling entry has the client API (createRoot, hydrateRoot); @types/react-dom does not declare it.
declare module 'react-dom/profiling' {
  export * from 'react-dom/client';
}
