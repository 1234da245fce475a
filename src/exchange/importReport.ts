// An import's report in words, line by line (term, text), as the Share panel lists it.
import { decimalMark, t } from '../i18n';
import { isProperEuler } from '../math';
import type { AngleJump } from '../model/eulerFilter';
import { NEAR_LOCK_DEG, type LockSpan } from '../model/lockSpans';
import { LONG_TRACK_FRAMES, type ImportReport } from './trackImport';

/** Times listed in one line at most; the rest are counted. */
const MAX_LISTED = 6;

/** A value as JavaScript writes it with at most `digits` decimals, the locale's decimal mark. */
const num = (value: number, digits: number): string => {
  const text = String(+value.toFixed(digits));
  return decimalMark() === ',' ? text.replace('.', ',') : text;
};
const sec = (t: number) => `${num(t, 3)} s`;
const deg = (d: number, digits = 2) => `${num(d, digits)}°`;

function listed<T>(items: readonly T[], show: (item: T) => string): string {
  const shown = items.slice(0, MAX_LISTED).map(show).join(', ');
  return items.length > MAX_LISTED ? t('import.report.more', { shown, count: items.length - MAX_LISTED }) : shown;
}

function spanText(span: LockSpan): string {
  const when = span.start === span.end ? sec(span.start) : `${sec(span.start)}–${sec(span.end)}`;
  return t('import.report.span', { when, closest: deg(span.closestDeg, 1), at: sec(span.at) });
}

function jumpText(jumps: readonly AngleJump[], kind: AngleJump['kind']): string | null {
  const some = jumps.filter((j) => j.kind === kind);
  if (some.length === 0) return null;
  return t(kind === 'wrap' ? 'import.report.wraps' : 'import.report.flips', { count: some.length, times: listed(some, (j) => sec(j.time)) });
}

type Term = 'read' | 'timing' | 'window' | 'rotation' | 'keys' | 'euler' | 'nearLock' | 'jumps' | 'unused' | 'ignored' | 'note';

/**
 * The report's lines, each a term and its text, in the page's language. (What a file's own
 * parts are called, the timing, the rotation space and the notes come from the readers, in English.)
 */
export function describeImport(report: ImportReport): [string, string][] {
  const lines: [string, string][] = [];
  const line = (term: Term, text: string) => lines.push([t('import.report.term', { term }), text]);
  line('read', t('import.report.read', { label: report.label, format: report.format }));
  line('timing', report.timing);
  if (report.window) {
    line('window', t('import.report.window', { start: sec(report.window.start), end: sec(report.window.end), clipStart: sec(report.clip.start), clipEnd: sec(report.clip.end) }));
  }
  line('rotation', report.spaceText);
  line('keys', report.reduced
    ? t('import.report.reduced', { kept: report.kept, frames: report.frames, worst: deg(report.worstErrorDeg), tolerance: deg(report.toleranceDeg, 3) })
    : t('import.report.all', { kept: report.kept, long: LONG_TRACK_FRAMES }));
  line('euler', t('import.report.euler', { frameOrder: t('order.caption', { frame: report.frame, order: report.order }), reason: report.orderReason, proper: isProperEuler(report.order) ? 'yes' : 'no' }));
  line('nearLock', report.nearLock.length === 0
    ? t('import.report.neverNear', { degrees: NEAR_LOCK_DEG })
    : t('import.report.near', { degrees: NEAR_LOCK_DEG, count: report.nearLock.length, spans: listed(report.nearLock, spanText) }));
  const jumps = [jumpText(report.jumps, 'wrap'), jumpText(report.jumps, 'flip')].filter((j): j is string => j !== null);
  line('jumps', jumps.length === 0 ? t('import.report.noJumps') : t('import.report.jumps', { jumps: jumps.join('; '), filtered: report.eulerFilter ? 'yes' : 'no' }));
  if (report.unused.length > 0) line('unused', t('import.report.unused', { items: report.unused.join('; ') }));
  for (const item of report.ignored) line('ignored', item);
  for (const note of report.notes) line('note', note);
  return lines;
}
