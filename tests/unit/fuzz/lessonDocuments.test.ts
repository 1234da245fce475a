// Lesson documents are untrusted input (a shared link or file): the parser never throws, every
// error names a line and a field, and any document it accepts round-trips (parse(serialize(d))
// gives d), for generated documents and for mutations of the real ones.
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { DOCUMENTS } from '../../../src/lessons/catalogue';
import type { DocBlock, LessonDocument } from '../../../src/lessons/doc/document';
import { parseLessonDocument, serializeLessonDocument } from '../../../src/lessons/doc/parse';
import { REGISTRY } from '../../../src/lessons/doc/registry';
import { readLessonDocument } from '../../../src/lessons/doc/schema';

const RUNS = 150;
const FOLDER = resolve(__dirname, '../../../src/lessons/documents');
const TEXTS = readdirSync(FOLDER).map((n) => readFileSync(join(FOLDER, n), 'utf8'));
const names = { ...REGISTRY, lessons: new Set(DOCUMENTS.map((d) => d.id)) };

function wellFormed(result: ReturnType<typeof parseLessonDocument>): void {
  if (result.ok) return;
  expect(result.errors.length).toBeGreaterThan(0);
  for (const e of result.errors) {
    expect(Number.isInteger(e.line) && e.line >= 1).toBe(true);
    expect(typeof e.field === 'string' && e.field.length > 0).toBe(true);
    expect(typeof e.message === 'string' && e.message.length > 0).toBe(true);
  }
}

const mutation = fc.record({ at: fc.nat(), cut: fc.nat({ max: 40 }), insert: fc.string({ maxLength: 12 }) });

function mutate(text: string, edits: readonly { at: number; cut: number; insert: string }[]): string {
  let out = text;
  for (const { at, cut, insert } of edits) {
    const i = at % (out.length + 1);
    out = out.slice(0, i) + insert + out.slice(i + cut);
  }
  return out;
}

const SNIPPETS = fc.constantFrom(
  '---', '\n', ': ', '- ', '$', '$$', '{', '}', '::: figure ', '[](lesson:', '<script>', '&a', '*a', '!!js/function', '? ', '"', "'", '#', '=',
  'time: -1', 'keyframes: []', 'generator: nowhere', '  template:\n    params: {}', 'withhold: [everything]', '\\href{x}{y}',
);

describe('the lesson parser never throws', () => {
  it('on any text', () => {
    fc.assert(fc.property(fc.string({ maxLength: 400 }), (text) => wellFormed(parseLessonDocument(text, 'x.md'))), { numRuns: RUNS });
  });

  it('on anything that is not text', () => {
    fc.assert(fc.property(fc.anything(), (value) => wellFormed(parseLessonDocument(value, 'x.md'))), { numRuns: RUNS });
  });

  it('on mutations of the real documents', () => {
    fc.assert(
      fc.property(fc.constantFrom(...TEXTS), fc.array(mutation, { minLength: 1, maxLength: 4 }), (text, edits) => {
        wellFormed(parseLessonDocument(mutate(text, edits), 'x.md'));
      }),
      { numRuns: RUNS },
    );
    // Each valid mutation tries its template (or every kind) with 20 seeds: seconds of work on a busy machine.
  }, 30_000);

  it('on the real documents with pieces of YAML, Markdown, TeX and HTML spliced in', () => {
    fc.assert(
      fc.property(fc.constantFrom(...TEXTS), fc.array(fc.record({ at: fc.nat(), snippet: SNIPPETS }), { minLength: 1, maxLength: 3 }), (text, edits) => {
        const result = parseLessonDocument(mutate(text, edits.map((e) => ({ at: e.at, cut: 0, insert: e.snippet }))), 'x.md');
        wellFormed(result);
        // Whatever is accepted carries no HTML into the lesson.
        if (result.ok) for (const b of result.lesson.text) if (b.kind === 'p') expect(b.text).not.toMatch(/<[a-z]/i);
      }),
      { numRuns: RUNS },
    );
  }, 30_000);
});

// ---- generated documents round-trip ----

const word = fc.stringMatching(/^[A-Za-z0-9.,;:!?'"()°−+*=/\\-]{1,10}$/);
const plainWords = fc.array(word, { minLength: 1, maxLength: 12 });
/** Paragraph text: words, some as inline TeX, one space apart (the parser's normal form). */
const paragraph = fc.array(fc.oneof(word, word.map((w) => `$${w.replace(/\\/g, '')}$`)), { minLength: 1, maxLength: 14 }).map((ws) => ws.join(' '));
const safeText = (t: string) => !/<[a-zA-Z!/?]/.test(t) && !/\\(?:href|url|html|includegraphics|def|gdef|edef|xdef|let|newcommand|renewcommand|providecommand)/.test(t) && !t.includes('](lesson:');
const tex = plainWords.map((ws) => ws.join(' ').replace(/\$/g, ''));
const figureNames = [...REGISTRY.figures.keys()].filter((n) => REGISTRY.figures.get(n)!.params.length === 0);

const block: fc.Arbitrary<DocBlock> = fc.oneof(
  paragraph.filter(safeText).map((text): DocBlock => ({ kind: 'p', text })),
  tex.filter(safeText).map((t): DocBlock => ({ kind: 'math', tex: t })),
  fc.array(paragraph.filter(safeText), { minLength: 1, maxLength: 4 }).map((items): DocBlock => ({ kind: 'list', items })),
  fc.constantFrom(...figureNames).map((name): DocBlock => ({ kind: 'figure', name, params: {} })),
  fc.constantFrom('time,euler', 'time,quaternion,matrix').map((columns): DocBlock => ({ kind: 'figure', name: 'scene-table', params: { columns, caption: 'The keys, "all" of them' } })),
);

const base = DOCUMENTS.find((d) => d.id === 'gimbal-lock')!;
const oneLine = paragraph.filter(safeText).map((t) => t.slice(0, 80).trim()).filter((t) => t.length > 0 && (t.split('$').length - 1) % 2 === 0);

const documentArb: fc.Arbitrary<LessonDocument> = fc.record({
  title: oneLine,
  slides: oneLine.map((t) => t.slice(0, 40).trim()).filter((t) => (t.split('$').length - 1) % 2 === 0),
  text: fc.array(block, { minLength: 1, maxLength: 8 }),
  captions: fc.array(oneLine, { minLength: 1, maxLength: 4 }),
}).map(({ title, slides, text, captions }) => ({
  ...base,
  id: 'generated-lesson',
  title,
  slides,
  text,
  steps: captions.map((caption, i) => ({ caption, time: i % 3 })),
  // Every built-in task is a template now: the generated documents carry gimbal-lock's.
  task: base.task,
}));

describe('parse(serialize(d)) is d', () => {
  it('for generated documents', () => {
    fc.assert(
      fc.property(documentArb, (document) => {
        const result = readLessonDocument(serializeLessonDocument(document), 'g.md', names);
        expect(result.ok, JSON.stringify(!result.ok && result.errors)).toBe(true);
        if (result.ok) expect(result.document).toEqual(document);
      }),
      { numRuns: RUNS },
    );
  });

  it('for the built-in documents with a template task', () => {
    for (const document of DOCUMENTS) {
      const result = readLessonDocument(serializeLessonDocument(document), `${document.id}.md`, names);
      expect(result.ok).toBe(true);
      if (result.ok) expect(result.document).toEqual(document);
    }
  });
});
