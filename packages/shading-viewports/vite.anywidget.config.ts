import { mergeConfig } from 'vite';
import standalone from './vite.standalone.config';

// The Jupyter widget module (dist/anywidget.js): built as the standalone bundle is (one file, no bare imports, for
// anywidget loads a widget's `_esm` from a string or a URL, where nothing else resolves), from src/anywidget.
// A build of its own, so the main entry's files are untouched.
export default mergeConfig(standalone, {
  publicDir: false,
  build: {
    copyPublicDir: false,
    lib: { entry: 'src/anywidget/index.ts', fileName: () => 'anywidget.js' },
    // One entry, so the packages' lazy modules (three's meshopt decoder and DRACOLoader) can be inlined, still lazy.
    rollupOptions: { output: { codeSplitting: false } },
  },
});
