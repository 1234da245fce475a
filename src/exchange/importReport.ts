// An import's report in words, line by line (term, text), as the Share panel lists it.
import { isProperEuler } from '../math';
import type { AngleJump } from '../model/eulerFilter';
import { NEAR_LOCK_DEG, type LockSpan } from '../model/lockSpans';
import { LONG_TRACK_FRAMES, type ImportReport } from './trackImport';

/** Times listed in one line at most; the rest are counted. */
const MAX_LISTED = 6;

const sec = (t: number) => `${+t.toFixed(3)} s`;
const deg = (d: number, digits = 2) => `${+d.toFixed(digits)}°`;

function listed<T>(items: readonly T[], show: (item: T) => string): string {
  const shown = items.slice(0, MAX_LISTED).map(show).join(', ');
  return items.length > MAX_LISTED ? `${shown} and ${items.length - MAX_LISTED} more` : shown;
}

function spanText(span: LockSpan): string {
  const when = span.start === span.end ? sec(span.start) : `${sec(span.start)}–${sec(span.end)}`;
  return `${when} (closest ${deg(span.closestDeg, 1)} at ${sec(span.at)})`;
}

function jumpText(jumps: readonly AngleJump[], kind: AngleJump['kind']): string | null {
  const some = jumps.filter((j) => j.kind === kind);
  if (some.length === 0) return null;
  const what = kind === 'wrap' ? `${some.length} wrap${some.length === 1 ? '' : 's'} across ±180°` : `${some.length} flip${some.length === 1 ? '' : 's'} to the other solution`;
  return `${what} (at ${listed(some, (j) => sec(j.time))})`;
}

export function describeImport(report: ImportReport): [string, string][] {
  const lines: [string, string][] = [['Read', `${report.label} from ${report.format}`], ['Timing', report.timing]];
  if (report.window) {
    lines.push(['Time window', `${sec(report.window.start)}–${sec(report.window.end)} of the clip's ${sec(report.clip.start)}–${sec(report.clip.end)}`]);
  }
  lines.push(['Rotation', report.spaceText]);
  lines.push([
    'Keys',
    report.reduced
      ? `kept ${report.kept} of ${report.frames} frames; worst error ${deg(report.worstErrorDeg)} (tolerance ${deg(report.toleranceDeg, 3)})`
      : `all ${report.kept}, as in the file (tracks of ${LONG_TRACK_FRAMES} keys or fewer are not reduced)`,
  ]);
  const singular = isProperEuler(report.order) ? '0° or 180°' : '±90°';
  lines.push(['Euler angles', `${report.frame} ${report.order}, ${report.orderReason}; lock when the middle angle is ${singular}`]);
  lines.push([
    'Near lock',
    report.nearLock.length === 0
      ? `never within ${NEAR_LOCK_DEG}° of lock`
      : `within ${NEAR_LOCK_DEG}° of lock ${report.nearLock.length === 1 ? 'once' : `${report.nearLock.length} times`}: ${listed(report.nearLock, spanText)}`,
  ]);
  const jumps = [jumpText(report.jumps, 'wrap'), jumpText(report.jumps, 'flip')].filter((t): t is string => t !== null);
  lines.push([
    'Angle jumps',
    jumps.length === 0
      ? 'none: the angle curves are continuous'
      : `${jumps.join('; ')}${report.eulerFilter ? ' — removed by the Euler filter' : ' — the Euler filter removes them'}`,
  ]);
  if (report.unused.length > 0) lines.push(['Not used', `${report.unused.join('; ')} — the lab animates orientations`]);
  for (const item of report.ignored) lines.push(['Ignored', item]);
  for (const note of report.notes) lines.push(['Note', note]);
  return lines;
}
