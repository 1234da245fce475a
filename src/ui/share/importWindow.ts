// The time window of a long clip (a 63 s dance is more than the lab's 256 keys at a fine
// tolerance): from and to in seconds, over a strip of the whole clip with the window marked.
import { button, el, setText } from '../../dom/el';
import type { TimeWindow } from '../../exchange/trackImport';
import { decimalMark, t } from '../../i18n';

/** Digits the window's fields show: milliseconds are finer than any capture's frame. */
const DIGITS = 3;

const fmt = (t: number) => String(+t.toFixed(DIGITS));
/** For the words (the fields keep JavaScript's digits, as number inputs do): the locale's decimal mark. */
const said = (t: number) => (decimalMark() === ',' ? fmt(t).replace('.', ',') : fmt(t));

export class ImportWindow {
  readonly element = el('fieldset', 'share-window');
  private readonly from = el('input', 'share-window-time');
  private readonly to = el('input', 'share-window-time');
  private readonly strip = el('div', 'share-window-strip');
  private readonly span = el('div', 'share-window-span');
  private readonly error = el('p', 'field-error');
  private clip: TimeWindow = { start: 0, end: 0 };

  /** `onChange` hears the window chosen (null: the whole clip). */
  constructor(private readonly onChange: (chosen: TimeWindow | null) => void) {
    const legend = el('legend', 'share-label', t('import.window.legend'));
    const fromLabel = el('label', 'share-inline', `${t('import.window.start')} `);
    const toLabel = el('label', 'share-inline', `${t('import.window.end')} `);
    for (const [input, id, label] of [[this.from, 'share-window-from', fromLabel], [this.to, 'share-window-to', toLabel]] as const) {
      Object.assign(input, { type: 'number', step: 'any', id });
      input.setAttribute('aria-describedby', 'share-window-error');
      label.htmlFor = id;
      label.append(input);
      input.addEventListener('change', () => this.changed());
    }
    this.error.id = 'share-window-error';
    this.error.setAttribute('aria-live', 'polite');
    this.strip.setAttribute('role', 'img');
    this.strip.append(this.span);
    const whole = button(t('import.window.whole'), () => {
      this.set(null);
      this.onChange(null);
    });
    const row = el('div', 'share-row share-options');
    row.append(fromLabel, toLabel, whole);
    this.element.append(legend, row, this.error, this.strip);
  }

  /** Shows `clip` with `window` marked (null: all of it). */
  show(clip: TimeWindow, window: TimeWindow | null): void {
    this.clip = clip;
    for (const input of [this.from, this.to]) {
      input.min = fmt(clip.start);
      input.max = fmt(clip.end);
    }
    this.set(window);
  }

  private set(window: TimeWindow | null): void {
    const w = window ?? this.clip;
    this.from.value = fmt(w.start);
    this.to.value = fmt(w.end);
    const length = this.clip.end - this.clip.start;
    const left = length > 0 ? ((w.start - this.clip.start) / length) * 100 : 0;
    const width = length > 0 ? ((w.end - w.start) / length) * 100 : 100;
    this.span.style.left = `${Math.max(0, Math.min(100, left))}%`;
    this.span.style.width = `${Math.max(0.5, Math.min(100, width))}%`;
    this.strip.setAttribute('aria-label', t('import.window.strip', {
      start: said(this.clip.start), end: said(this.clip.end), window: window ? 'part' : 'all', from: said(w.start), to: said(w.end),
    }));
    this.setError('');
  }

  private setError(message: string): void {
    setText(this.error, message);
    for (const input of [this.from, this.to]) input.setAttribute('aria-invalid', String(message !== ''));
  }

  private changed(): void {
    const start = Number(this.from.value);
    const end = Number(this.to.value);
    if (this.from.value.trim() === '' || this.to.value.trim() === '' || !Number.isFinite(start) || !Number.isFinite(end) || !(start < end)) {
      this.setError(t('import.window.error', { start: said(this.clip.start), end: said(this.clip.end) }));
      return;
    }
    this.setError('');
    const whole = start <= this.clip.start && end >= this.clip.end;
    this.onChange(whole ? null : { start, end });
  }
}
