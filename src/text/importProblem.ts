// A failed import in two languages: the result's `error` is English (window.gimbalLab.importText
// returns it, a contract), and the problem's code and values are kept beside it so the Share
// panel says it in the page's language. A parser's own detail (a VRML token, a glTF field) is a
// problem too, kept inside the frame's ("line 3: …") and said in the same language; the names
// and tokens it quotes from the file stay as the file writes them.
import { localDecimals, t, tEnglish, type MessageKey, type MessageValues } from '../i18n';

export interface ImportProblem {
  readonly key: MessageKey;
  readonly values: MessageValues;
  /** Problems said inside this one, as its values of those names (a parser's `detail`, what it `expected`). */
  readonly parts?: Readonly<Record<string, ImportProblem>>;
}

/**
 * A parser's problem: its code and values, numbers kept as JavaScript writes them ("1500",
 * "0.25": no grouping), as the file writes them.
 */
export function problem(key: MessageKey, values: MessageValues = {}, parts?: Readonly<Record<string, ImportProblem>>): ImportProblem {
  const written = Object.fromEntries(Object.entries(values).map(([name, value]) => [name, String(value)]));
  return parts ? { key, values: written, parts } : { key, values: written };
}

/** A problem in English, its parts too: the words of the API's errors. */
export function englishText(problem: ImportProblem): string {
  const parts = Object.entries(problem.parts ?? {}).map(([name, part]) => [name, englishText(part)]);
  return tEnglish(problem.key, { ...problem.values, ...Object.fromEntries(parts) });
}

/**
 * A problem in the page's language, its parts too. The importer's own numbers take the page's
 * decimal mark; a parser's parts quote the file (a version "1.0", a key "0.25") as it is written.
 */
export function problemWords(problem: ImportProblem, quoted = false): string {
  const parts = Object.entries(problem.parts ?? {}).map(([name, part]) => [name, problemWords(part, true)]);
  return t(problem.key, { ...(quoted ? problem.values : localDecimals(problem.values)), ...Object.fromEntries(parts) });
}

type Failure = { readonly ok: false; readonly error: string; readonly line: number; readonly where?: string };

const PROBLEMS = new WeakMap<object, ImportProblem>();

/**
 * A failed result whose English error is the catalogue's `key` with `values`; `detail`, a
 * parser's problem, fills the value `detail` (in English here, in the page's language on show).
 */
export function importFailure(key: MessageKey, values: MessageValues, line: number, where?: string, detail?: ImportProblem): Failure {
  const kept: ImportProblem = detail ? { key, values, parts: { detail } } : { key, values };
  const error = englishText(kept);
  const result: Failure = where === undefined ? { ok: false, error, line } : { ok: false, error, line, where };
  PROBLEMS.set(result, kept);
  return result;
}

/** `to` says the same problem as `from` (a copy of a failed result). */
export function sameProblem<T extends object>(from: object, to: T): T {
  const problem = PROBLEMS.get(from);
  if (problem) PROBLEMS.set(to, problem);
  return to;
}

/** A failed result's error in the page's language (as written where no problem was kept). */
export function importErrorText(result: { readonly error: string }): string {
  const problem = PROBLEMS.get(result);
  return problem ? problemWords(problem) : result.error;
}
