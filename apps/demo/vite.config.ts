import react from '@vitejs/plugin-react';
import { defineConfig } from 'vite';

// The demo uses the package through its name, as a user's app does; `npm run build` at the root builds it first.
export default defineConfig({
  plugins: [react()],
  server: { port: 5173, strictPort: false },
});
