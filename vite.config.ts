import { readdirSync, readFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { join } from 'node:path';
import { defineConfig } from 'vitest/config';
import { lessonCheckPlugin } from './build/lessonCheckPlugin.ts';
import { lessonDocumentsPlugin } from './build/lessonDocumentsPlugin.ts';
import { messagesPlugin } from './build/messagesPlugin.ts';
import { offlinePlugin } from './build/offlinePlugin.ts';

// The unit test files that need a project of their own, read once from their text: those with a
// mocked module (vi.mock replaces it in the registry) get fresh modules (project `isolated`);
// those with a DOM environment and no mock share their worker's window and modules (project `dom`).
const UNIT = unitTestFiles('tests/unit');

function unitTestFiles(dir: string): { mocked: string[]; dom: string[] } {
  const files = readdirSync(dir, { recursive: true, encoding: 'utf8' })
    .filter((file) => file.endsWith('.test.ts'))
    .map((file) => ({ file: join(dir, file), text: readFileSync(join(dir, file), 'utf8') }));
  const mocked = files.filter(({ text }) => /vi\.(mock|doMock|stubGlobal|stubEnv)\(/.test(text));
  const dom = files.filter((entry) => !mocked.includes(entry) && /@vitest-environment/.test(entry.text));
  return { mocked: mocked.map(({ file }) => file), dom: dom.map(({ file }) => file) };
}

// A relative base makes dist/ work from any static host or sub-folder.
export default defineConfig({
  base: './',
  // The lesson check fails the build and the dev server on a bad document; under Vitest the unit
  // tests run that check themselves (tests/unit/lessons/documents.test.ts), in a worker, in parallel.
  plugins: [messagesPlugin(), ...(process.env.VITEST ? [] : [lessonCheckPlugin()]), lessonDocumentsPlugin(), offlinePlugin()],
  build: {
    target: 'es2022',
    sourcemap: false,
    chunkSizeWarningLimit: 900,
  },
  test: {
    setupFiles: ['tests/unit/setup.ts'],
    environment: 'node',
    // Vitest's default is one worker fewer than the cores (one worker on a 2-core machine).
    maxWorkers: availableParallelism(),
    pool: 'threads',
    // A deadline for a test that hangs, not a speed check (speed lives in npm run bench): the
    // folder checks take seconds, and on a machine shared with other work two workers share it too.
    testTimeout: 60_000,
    projects: [
      // Most files share their worker's modules (no fresh module graph per file: the math, the
      // catalogues and the lesson documents are loaded once a worker, not once a file). They
      // leave no global state behind (each sets the language back, uses real timers after fake).
      { extends: true, test: { name: 'shared', include: ['tests/unit/**/*.test.ts'], exclude: [...UNIT.mocked, ...UNIT.dom], isolate: false } },
      // The files with a DOM (`// @vitest-environment happy-dom`) and no mock: one window and one set of
      // modules a worker, as `shared` has (a happy-dom window and the app's modules cost about half a
      // second a file); each file leaves the window as it found it (tests/unit/setup.ts empties the body).
      { extends: true, test: { name: 'dom', include: UNIT.dom, environment: 'happy-dom', isolate: false } },
      // A file with a mocked module gets fresh modules, as by default.
      { extends: true, test: { name: 'isolated', include: UNIT.mocked } },
    ],
  },
});
