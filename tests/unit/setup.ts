// Property tests run from a fixed seed, so a CI run is repeatable; FC_SEED=<n> (or
// FC_SEED=random) explores other inputs locally. A failure prints its seed and path.
import fc from 'fast-check';
import { LOCALES, loadCatalogue } from '../../src/i18n';

const requested = process.env.FC_SEED;
const seed = requested === 'random' ? Date.now() : requested ? Number(requested) : 20261214;
fc.configureGlobal({ ...fc.readConfigureGlobal(), seed });

// Every catalogue at hand, as the page has its own once src/boot.ts has fetched it.
await Promise.all(LOCALES.map((locale) => loadCatalogue(locale)));
