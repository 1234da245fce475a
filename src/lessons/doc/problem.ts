// A lesson file's problems as message codes and values (the catalogues' `lessonFile.*`
// messages), so one problem reads in English where the build and the API say it (the
// DocumentError's `message`, "file:line: field: message") and in the page's language where a
// teacher opens, pastes or writes a lesson. The location (file, line, field path) is data beside
// it; the field names, expressions and text a problem quotes from the file stay as written.
// A problem may hold others as parts (an expression's own problem inside "“x +”: …"), and a
// scene's problem is the model's own (src/model/inputProblem.ts), said by its words.
import { localDecimals, t, tEnglish, type MessageKey, type MessageValues } from '../../i18n';
import { problemOf, problemText, type InputProblem } from '../../model/inputProblem';
import type { DocumentError } from './document';

export interface LessonProblem {
  readonly key: MessageKey;
  /** Written as JavaScript writes them ("1.5", "200000"): the page's language takes its decimal mark. */
  readonly values: Readonly<Record<string, string>>;
  /** Problems said inside this one, as its values of those names. */
  readonly parts?: Readonly<Record<string, ProblemPart>>;
}

/** What a part may be: a lesson file's problem, the model's (a scene's), or, for an error nobody foresaw, its own text. */
export type ProblemPart = LessonProblem | { readonly input: InputProblem; readonly english: string } | { readonly text: string };

/** A problem: its code, its values and its parts. */
export function lessonProblem(key: MessageKey, values: MessageValues = {}, parts?: Readonly<Record<string, ProblemPart>>): LessonProblem {
  const written = Object.fromEntries(Object.entries(values).map(([name, value]) => [name, String(value)]));
  return parts ? { key, values: written, parts } : { key, values: written };
}

const isProblem = (part: ProblemPart): part is LessonProblem => 'key' in part;

/** A part in English: the words of the build's check and of the API's errors. */
export function englishWords(part: ProblemPart): string {
  if (!isProblem(part)) return 'input' in part ? part.english : part.text;
  const parts = Object.entries(part.parts ?? {}).map(([name, p]) => [name, englishWords(p)]);
  return tEnglish(part.key, { ...part.values, ...Object.fromEntries(parts) });
}

/** A part in the page's language; numbers the file or the checker wrote take the page's decimal mark. */
export function problemWords(part: ProblemPart): string {
  if (!isProblem(part)) return 'input' in part ? problemText(part.input) : part.text;
  const parts = Object.entries(part.parts ?? {}).map(([name, p]) => [name, problemWords(p)]);
  return t(part.key, { ...localDecimals(part.values), ...Object.fromEntries(parts) });
}

/** The errors the checker meets as parts: an expression's or template's problem, the model's, or (unforeseen) the error's text. */
export function errorPart(error: unknown): ProblemPart {
  const own = (error as { problem?: unknown } | null)?.problem;
  if (own && typeof own === 'object' && 'key' in own) return own as LessonProblem;
  const input = problemOf(error);
  if (input) return { input, english: (error as Error).message };
  return { text: error instanceof Error ? error.message : String(error) };
}

/** The error's message in the page's language (its English message where it keeps no problem). */
export function documentErrorText(error: DocumentError): string {
  return error.problem ? problemWords(error.problem) : error.message;
}

/** A field as the page's language names it: the parts of a document that are not header fields (header, text, file) are words; a path is as written. */
export function fieldText(field: string): string {
  return t('lessonFile.field', { field });
}

/** "file:line: field: message" in the page's language: how a refused lesson file or link is said beside its control. */
export function documentErrorLine(error: DocumentError): string {
  return t('lessonFile.at', { file: error.file, line: String(error.line), field: fieldText(error.field), message: documentErrorText(error) });
}
