// The built-in lessons as the page gets them (build/lessonDocumentsPlugin.ts): the documents
// the build read, in each language, the same as reading the files now, through JSON.
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import english from 'virtual:lesson-documents/en';
import spanish from 'virtual:lesson-documents/es';
import { LESSONS } from '../../../src/lessons/catalogue';
import { builtInDocuments } from '../../../src/lessons/builtInDocuments';
import { compileLibrary, readLibrary } from '../../../src/lessons/doc/library';
import { TRANSLATION_LOCALES } from '../../../src/lessons/doc/locale';

const ROOT = resolve(__dirname, '../../..');
const FILES = readdirSync(join(ROOT, 'src/lessons/documents'))
  .filter((n) => n.endsWith('.md'))
  .sort()
  .map((n) => ({ file: `src/lessons/documents/${n}`, text: readFileSync(join(ROOT, 'src/lessons/documents', n), 'utf8') }));

describe.each([['en', english], ['es', spanish]] as const)('the built-in documents in %s', (locale, documents) => {
  it('are the documents the files read as, to the last −0', () => {
    const read = readLibrary(FILES, locale);
    expect(documents.map((d) => d.id)).toEqual(read.map((d) => d.id));
    expect(documents).toEqual(read);
  });
  it('compile to the lessons of the files', () => {
    const lessons = compileLibrary(documents).lessons;
    expect(lessons.map((l) => [l.id, l.title])).toEqual(compileLibrary(readLibrary(FILES, locale)).lessons.map((l) => [l.id, l.title]));
  });
});

describe('the catalogue', () => {
  it('is compiled from the documents loaded (English in a test)', () => {
    expect(builtInDocuments()).toBe(english);
    expect(LESSONS.map((l) => l.id)).toEqual(english.map((d) => d.id));
  });
  it('has a documents module for every language the lessons are translated into', () => {
    expect(TRANSLATION_LOCALES).toEqual(['es']);
  });
});
