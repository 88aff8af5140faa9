import { StrictMode } from 'react';
import { createRoot } from 'react-dom/client';
import { LabPage } from './LabPage';

createRoot(document.getElementById('root') as HTMLElement).render(
  <StrictMode>
    <LabPage />
  </StrictMode>,
);
