/** Code loaded once a page, the first time something needs it (a dynamic import of its own chunk). */
export interface CodeOnFirstUse<M> {
  /** The module, once it has loaded; null before. */
  readonly loaded: M | null;
  /** Loads it (once: later calls share the first load); a load that failed is tried again by the next call. */
  load(): Promise<M>;
}

/** Wraps `importer` (a function calling `import()`, so the bundler sees the chunk) to load at most once a page. */
export function onFirstUse<M>(importer: () => Promise<M>): CodeOnFirstUse<M> {
  let loading: Promise<M> | null = null;
  const code: { loaded: M | null; load(): Promise<M> } = {
    loaded: null,
    load() {
      loading ??= importer().then(
        (module) => (code.loaded = module),
        (error: unknown) => {
          loading = null;
          throw error;
        },
      );
      return loading;
    },
  };
  return code;
}
