// The component page with React's ordinary production build (timings).
import './instrumentWebGL';
import './countGeometries';
import { createRoot } from 'react-dom/client';
import { startComponentPage } from './componentPage';

startComponentPage(createRoot);
