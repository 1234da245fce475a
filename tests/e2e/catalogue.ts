// The lesson catalogue as the app builds it, read from src/lessons/documents/ on disk (the
// specs run outside Vite, where the app's bundled import of the folder does not exist).
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { buildLibrary } from '../../src/lessons/doc/library';

const FOLDER = resolve(dirname(fileURLToPath(import.meta.url)), '../../src/lessons/documents');

const library = buildLibrary(
  readdirSync(FOLDER)
    .filter((name) => name.endsWith('.md'))
    .map((name) => ({ file: `src/lessons/documents/${name}`, text: readFileSync(join(FOLDER, name), 'utf8') })),
);

export const LESSONS = library.lessons;
