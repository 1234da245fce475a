// The text of a lesson document (docs/lesson-format.md): paragraphs with $…$ TeX, $$ display
// formulas, "- " lists and "::: figure name key=value" directives, separated by blank lines;
// [](lesson:id) references resolved when the lesson is compiled. Text in, blocks out, and
// back: serializeBlocks(parseBlocks(t)) reads the same, and parseBlocks(serializeBlocks(b))
// gives b for normalised blocks. Nothing here builds DOM; src/lessons/text.ts renders.
import type { DocBlock } from './document';
import { englishWords, lessonProblem, type LessonProblem } from './problem';

export interface TextProblem {
  /** 0-based line within the text given. */
  readonly line: number;
  /** In English. */
  readonly message: string;
  readonly problem: LessonProblem;
}

const textProblem = (line: number, problem: LessonProblem): TextProblem => ({ line, message: englishWords(problem), problem });

const FIGURE = /^:::\s*figure\b/;
const PARAM_KEY = /^[a-z][a-zA-Z0-9-]{0,30}$/;

/** Normalised text: runs of white space made one space, ends trimmed. */
export const squash = (text: string): string => text.replace(/\s+/g, ' ').trim();

/** Parses "name key=value key="quoted value"" after "::: figure". */
export function parseFigureLine(line: string): { name: string; params: Record<string, string> } | LessonProblem {
  const rest = line.replace(FIGURE, '');
  let i = 0;
  const skip = () => {
    while (i < rest.length && /\s/.test(rest[i]!)) i++;
  };
  skip();
  const name = /^[a-z0-9-]+/.exec(rest.slice(i))?.[0];
  if (!name) return lessonProblem('lessonFile.text.figureName');
  i += name.length;
  const params: Record<string, string> = Object.create(null);
  for (;;) {
    skip();
    if (i >= rest.length) return { name, params };
    const key = /^[^\s=]+/.exec(rest.slice(i))?.[0] ?? '';
    if (!PARAM_KEY.test(key)) return lessonProblem('lessonFile.text.paramName', { key: key.slice(0, 30) || rest[i]! });
    i += key.length;
    if (rest[i] !== '=') return lessonProblem('lessonFile.text.paramValue', { key });
    i++;
    let value = '';
    if (rest[i] === '"') {
      i++;
      for (;;) {
        if (i >= rest.length) return lessonProblem('lessonFile.text.paramOpen', { key });
        const ch = rest[i]!;
        if (ch === '\\' && i + 1 < rest.length) {
          value += rest[i + 1];
          i += 2;
        } else if (ch === '"') {
          i++;
          break;
        } else {
          value += ch;
          i++;
        }
      }
    } else {
      value = /^\S*/.exec(rest.slice(i))![0];
      i += value.length;
    }
    if (Object.hasOwn(params, key)) return lessonProblem('lessonFile.text.paramTwice', { key });
    params[key] = value;
  }
}

function quoteParam(value: string): string {
  return value !== '' && /^[^\s"\\=]+$/.test(value) ? value : `"${value.replace(/[\\"]/g, (c) => `\\${c}`)}"`;
}

export function figureLine(name: string, params: Readonly<Record<string, string>>): string {
  return [`::: figure ${name}`, ...Object.entries(params).map(([k, v]) => `${k}=${quoteParam(v)}`)].join(' ');
}

/** Blocks of `text`, with the problems found (each on a 0-based line). */
export function parseBlocks(text: string, options: { figures?: boolean } = {}): { blocks: DocBlock[]; problems: TextProblem[]; lines: number[] } {
  const lines = text.split(/\r?\n/);
  const blocks: DocBlock[] = [];
  const starts: number[] = [];
  const problems: TextProblem[] = [];
  let i = 0;
  while (i < lines.length) {
    const line = lines[i]!;
    const trimmed = line.trim();
    if (trimmed === '') {
      i++;
      continue;
    }
    const start = i;
    if (trimmed === '$$') {
      const tex: string[] = [];
      i++;
      while (i < lines.length && lines[i]!.trim() !== '$$') tex.push(lines[i++]!);
      if (i >= lines.length) problems.push(textProblem(start, lessonProblem('lessonFile.text.displayOpen')));
      i++;
      blocks.push({ kind: 'math', tex: tex.join('\n').trim() });
    } else if (trimmed.startsWith('$$') && trimmed.endsWith('$$') && trimmed.length > 4) {
      i++;
      blocks.push({ kind: 'math', tex: trimmed.slice(2, -2).trim() });
    } else if (FIGURE.test(trimmed)) {
      i++;
      if (options.figures === false) {
        problems.push(textProblem(start, lessonProblem('lessonFile.text.figureHere')));
        continue;
      }
      const parsed = parseFigureLine(trimmed);
      if ('key' in parsed) problems.push(textProblem(start, parsed));
      else blocks.push({ kind: 'figure', ...parsed });
    } else if (/^- /.test(trimmed) || trimmed === '-') {
      const items: string[] = [];
      while (i < lines.length && lines[i]!.trim() !== '') {
        const l = lines[i]!;
        if (/^\s*- /.test(l) && !/^\s{2,}/.test(l)) items.push(l.trim().slice(2));
        else if (/^\s/.test(l) && items.length > 0) items[items.length - 1] += ' ' + l.trim();
        else problems.push(textProblem(i, lessonProblem('lessonFile.text.listLine')));
        i++;
      }
      blocks.push({ kind: 'list', items: items.map(squash) });
    } else {
      const parts: string[] = [];
      while (i < lines.length && lines[i]!.trim() !== '') parts.push(lines[i++]!.trim());
      let paragraph = squash(parts.join(' '));
      if (paragraph.startsWith('\\')) paragraph = paragraph.slice(1);
      blocks.push({ kind: 'p', text: paragraph });
    }
    starts.push(start);
  }
  return { blocks, problems, lines: starts };
}

/** Wraps a paragraph's text at spaces to lines of about `width` characters (parseBlocks joins them again). */
function wrap(text: string, width = 100, indent = ''): string {
  // A lesson reference is one word: its label may hold spaces.
  const words = text.replace(LESSON_REF, (ref) => ref.replace(/ /g, '\u0000')).split(' ').map((w) => w.replace(/\u0000/g, ' '));
  const out: string[] = [];
  let line = '';
  for (const word of words) {
    if (line !== '' && line.length + 1 + word.length > width) {
      out.push(line);
      line = indent + word;
    } else line = line === '' ? word : `${line} ${word}`;
  }
  out.push(line);
  return out.join('\n');
}

/** A paragraph whose first word would start another block is written with a leading "\". */
const needsEscape = (text: string): boolean => /^(?:- |-$|\$\$|:::|\\)/.test(text);

/** The text of blocks, as parseBlocks reads it. */
export function serializeBlocks(blocks: readonly DocBlock[]): string {
  return blocks
    .map((b) => {
      switch (b.kind) {
        case 'p': {
          // A wrapped line must not begin a block of its own either: wrap() only breaks before words.
          const text = needsEscape(b.text) ? `\\${b.text}` : b.text;
          return wrap(text);
        }
        case 'math':
          return `$$\n${b.tex}\n$$`;
        case 'list':
          return b.items.map((item) => `- ${wrap(item, 100, '  ')}`).join('\n');
        case 'figure':
          return figureLine(b.name, b.params);
      }
    })
    .join('\n\n');
}

/** Lesson references in a text: [label](lesson:id). */
export const LESSON_REF = /\[([^\]\n]{0,80})\]\(lesson:([^)\s]{0,60})\)/g;

/** The text with each [label](lesson:id) replaced by what `name(id, label)` says. */
export function resolveRefs(text: string, name: (id: string, label: string) => string): string {
  return text.replace(LESSON_REF, (_, label: string, id: string) => name(id, label));
}

/** The ids a text refers to. */
export function refsIn(text: string): string[] {
  return [...text.matchAll(LESSON_REF)].map((m) => m[2]!);
}
