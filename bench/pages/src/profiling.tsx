// The component page with React's profiling build, so that `<Profiler onRender>` is called (the ordinary production
// build never calls it), and a DevTools hook that names the components rendered in each commit (slider drag).
import { commitRecords } from './reactCommitHook';
import './instrumentWebGL';
import './countGeometries';
import { createRoot } from 'react-dom/profiling';
import { startComponentPage } from './componentPage';

startComponentPage(createRoot, { commits: commitRecords });
