import { defineConfig } from 'vitest/config';
import { lessonCheckPlugin } from './build/lessonCheckPlugin.ts';
import { lessonDocumentsPlugin } from './build/lessonDocumentsPlugin.ts';
import { messagesPlugin } from './build/messagesPlugin.ts';
import { offlinePlugin } from './build/offlinePlugin.ts';

// A relative base makes dist/ work from any static host or sub-folder.
export default defineConfig({
  base: './',
  plugins: [messagesPlugin(), lessonCheckPlugin(), lessonDocumentsPlugin(), offlinePlugin()],
  build: {
    target: 'es2022',
    sourcemap: false,
    chunkSizeWarningLimit: 900,
  },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    setupFiles: ['tests/unit/setup.ts'],
    environment: 'node',
  },
});
