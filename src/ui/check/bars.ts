// Before/after bars per concept, as a table (a caption, a row per concept, the numbers as
// text) with the bars drawn beside the numbers and hidden from screen readers.
import { formatDecimal, t } from '../../i18n';
import { el, tableShell } from '../../dom/el';
import { CONCEPTS, type ConceptId } from '../../check/concepts';

/** A fraction as a whole percentage, or a dash when that check was not taken. */
export const percentText = (v: number | null): string => (v === null ? '—' : t('checkResults.percent', { value: String(Math.round(v * 100)) }));

/** The normalised gain in words: g with two decimals, or why there is none. */
export function gainText(pre: number | null, post: number | null, gain: number | null): string {
  if (pre === null || post === null) return t('checkResults.gainMissing');
  if (gain === null) return t('checkResults.gainFull');
  return t('checkResults.gain', { gain: formatDecimal(gain, 2) });
}

function barCell(value: number | null, kind: 'pre' | 'post'): HTMLTableCellElement {
  const cell = el('td', 'check-bar-cell');
  const bar = el('span', `check-bar is-${kind}`);
  bar.setAttribute('aria-hidden', 'true');
  const fill = el('span', 'check-bar-fill');
  fill.style.width = `${Math.round((value ?? 0) * 100)}%`;
  bar.append(fill);
  cell.append(bar, el('span', 'check-bar-value', percentText(value)));
  return cell;
}

export function conceptBars(caption: string, perConcept: Readonly<Record<ConceptId, { pre: number | null; post: number | null }>>): HTMLTableElement {
  const { element: table, body } = tableShell(caption, [t('checkResults.columns', { column: 'concept' }), t('checkResults.columns', { column: 'before' }), t('checkResults.columns', { column: 'after' })], 'check-bars');
  for (const concept of CONCEPTS) {
    const row = el('tr');
    const th = el('th', undefined, concept.title);
    th.scope = 'row';
    row.append(th, barCell(perConcept[concept.id].pre, 'pre'), barCell(perConcept[concept.id].post, 'post'));
    body.append(row);
  }
  return table;
}
