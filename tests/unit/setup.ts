// Property tests run from a fixed seed, so a CI run is repeatable; FC_SEED=<n> (or
// FC_SEED=random) explores other inputs locally. A failure prints its seed and path.
import fc from 'fast-check';

const requested = process.env.FC_SEED;
const seed = requested === 'random' ? Date.now() : requested ? Number(requested) : 20261214;
fc.configureGlobal({ ...fc.readConfigureGlobal(), seed });

// The app loads the catalogues' later part right after start-up (src/i18n/parts.ts); tests
// switch language at will, so every language's whole catalogue is in from the start.
import { loadLaterMessages } from '../../src/i18n';

await loadLaterMessages(['en', 'es']);

// The built-in lessons' documents, which main.ts loads before the lesson chunks (the catalogue compiles them).
import { loadBuiltInDocuments } from '../../src/lessons/builtInDocuments';

await loadBuiltInDocuments('en');

// The files with a DOM and no mocked module share their worker's window (project `dom` in
// vite.config.ts): each leaves it as it found it, an empty body at the first file's address.
import { afterAll } from 'vitest';

if (typeof document !== 'undefined') {
  const shared = globalThis as { gimbalLabTestAddress?: string };
  const address = (shared.gimbalLabTestAddress ??= location.href);
  afterAll(() => {
    document.body.replaceChildren();
    if (location.href !== address) history.replaceState(null, '', address);
  });
}
