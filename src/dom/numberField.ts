// Reading numbers people type, and a labelled numeric field. These only parse text into a
// number: whether the number is acceptable (a range, a key order) is for the command it is
// given to, whose RangeError/TypeError message the field then shows (see showError).
import { normalizeNumerals, t } from '../i18n';
import { fieldNumber } from '../text/format';
import { errorText } from '../text/problems';

/** A decimal number, optionally signed (ASCII or Unicode minus), optional exponent, optional unit. */
const NUMBER = /^[+\-−]?(\d+(\.\d*)?|\.\d+)(e[+\-−]?\d+)?$/i;

/** What people type for an infinite value: refused with its own message, it is a number, just not a finite one. */
const INFINITY = /^[+\-−]?(infinity|∞)$/i;

export type Parsed = { readonly ok: true; readonly value: number } | { readonly ok: false; readonly error: string };

/**
 * Reads a typed number, written the page locale's way (a decimal comma in Spanish; grouping is
 * refused, never guessed: src/i18n normalizeNumerals); `unit` (e.g. "°") may follow it. `empty`
 * is what to ask for when nothing was typed ("Enter a number.").
 */
export function parseNumber(text: string, options: { unit?: string; empty?: string } = {}): Parsed {
  let typed = text.trim();
  if (options.unit && typed.endsWith(options.unit)) typed = typed.slice(0, -options.unit.length).trim();
  if (typed === '') return { ok: false, error: options.empty ?? t('number.empty') };
  const shown = typed.length > 24 ? `${typed.slice(0, 24)}…` : typed;
  if (INFINITY.test(typed)) return { ok: false, error: t('number.notFinite', { text: shown }) };
  const numeral = normalizeNumerals(typed);
  if (!numeral.ok) return { ok: false, error: numeral.error };
  if (!NUMBER.test(numeral.text)) return { ok: false, error: t('number.notNumber', { text: shown }) };
  const value = Number(numeral.text.replace(/−/g, '-'));
  if (!Number.isFinite(value)) return { ok: false, error: t('number.tooLarge', { text: shown }) };
  return { ok: true, value };
}

/** A command's refusal as a sentence for beside a field; anything but a RangeError/TypeError is a bug and is rethrown. */
export function refusal(error: unknown): string {
  if (!(error instanceof RangeError || error instanceof TypeError)) throw error;
  const message = errorText(error);
  return message.charAt(0).toUpperCase() + message.slice(1) + (/[.!?]$/.test(message) ? '' : '.');
}

export interface NumberFieldSpec {
  readonly id: string;
  /** The visible label's content; it is also the field's accessible name. */
  readonly label: Node[];
  readonly unit: string;
  readonly digits: number;
  /** Drop trailing zeros (entered numbers) or keep a fixed width (derived ones). */
  readonly trim: boolean;
  /** Enter with something typed: apply the field (and its group). */
  readonly onCommit: (field: NumberField) => void;
}

/** One numeric text field with its label, unit and message element. */
export class NumberField {
  readonly input: HTMLInputElement;
  readonly wrapper: HTMLElement;
  readonly error: HTMLElement;
  /** The value last written from the state, and the text it was shown as. */
  private shown = 0;
  private shownText = '';
  /** The value is held back (see hold). */
  private held = false;
  /** The user has typed since the field was last filled from the state. */
  dirty = false;

  constructor(private readonly spec: NumberFieldSpec) {
    const { id, label, unit, onCommit } = spec;
    this.wrapper = document.createElement('div');
    this.wrapper.className = 'ke-field';
    const labelEl = document.createElement('label');
    labelEl.htmlFor = id;
    labelEl.className = 'ke-label';
    labelEl.append(...label);
    this.input = document.createElement('input');
    this.input.id = id;
    this.input.type = 'text';
    this.input.className = 'ke-input';
    this.input.autocomplete = 'off';
    this.input.spellcheck = false;
    this.input.setAttribute('aria-describedby', `${id}-error`);
    const box = document.createElement('div');
    box.className = 'ke-input-box';
    box.append(this.input);
    if (unit) {
      const u = document.createElement('span');
      u.className = 'ke-unit';
      u.setAttribute('aria-hidden', 'true');
      u.textContent = unit;
      box.append(u);
    }
    this.wrapper.append(labelEl, box);
    this.error = document.createElement('p');
    this.error.id = `${id}-error`;
    this.error.className = 'field-error ke-error';

    this.input.addEventListener('input', () => {
      this.dirty = true;
    });
    // A changed field is checked at once; applying it is the owner's business (Enter, or
    // leaving its group), so that typing an axis (0, 0, 1) over (1, 0, 0) never passes
    // through a refused zero axis.
    this.input.addEventListener('change', () => {
      if (this.dirty) this.validate();
    });
    this.input.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') {
        event.preventDefault();
        if (this.dirty) onCommit(this);
      } else if (event.key === 'Escape' && (this.dirty || this.invalid)) {
        event.preventDefault();
        this.revert();
      }
    });
  }

  get invalid(): boolean {
    return this.input.getAttribute('aria-invalid') === 'true';
  }

  /**
   * Shows no value, only `placeholder` (a lesson's open question asks for it), unless the user
   * is editing this field; a held field must be typed in before its group can be applied.
   */
  hold(placeholder: string): void {
    if (this.dirty) return;
    this.held = true;
    this.shownText = '';
    this.input.placeholder = placeholder;
    if (this.input.value !== '') this.input.value = '';
  }

  /** Shows `value` unless the user is editing this field. */
  show(value: number): void {
    if (this.dirty) return;
    this.held = false;
    this.input.placeholder = '';
    this.shown = value;
    this.shownText = fieldNumber(value, this.spec.digits, this.spec.trim);
    // Rewriting an unchanged text would move the caret of a field the user has just entered.
    if (this.input.value !== this.shownText) this.input.value = this.shownText;
  }

  validate(): void {
    const parsed = this.read();
    if (parsed.ok) this.clearError();
    else this.setError(parsed.error);
  }

  /** The field's number: the exact stored value while the text is as shown. */
  read(): Parsed {
    const text = this.input.value.trim();
    if (this.held && text === '') return { ok: false, error: t('number.held') };
    if (text === this.shownText) return { ok: true, value: this.shown };
    return parseNumber(text, { unit: this.spec.unit || undefined });
  }

  setError(message: string): void {
    this.error.textContent = message;
    this.input.setAttribute('aria-invalid', 'true');
  }

  clearError(): void {
    this.error.textContent = '';
    this.input.removeAttribute('aria-invalid');
  }

  /** Back to the last value from the state: Escape, a new selection, a good commit. */
  revert(): void {
    this.dirty = false;
    this.clearError();
    this.input.value = this.shownText;
  }

  accept(): void {
    this.dirty = false;
    this.clearError();
  }
}
