// The console is served by fsae-operator from dist/ (operator.web_root); `npm run dev` proxies
// /api to a running operator so the pages can be worked on with hot reload.
import { defineConfig } from 'vite';

export default defineConfig({
  base: '/',
  build: { outDir: 'dist', emptyOutDir: true, chunkSizeWarningLimit: 400 },
  server: {
    proxy: { '/api': { target: process.env.FSAE_OPERATOR_URL ?? 'http://127.0.0.1:8080', changeOrigin: false } },
  },
});
