// The answer fields of a lesson's question: a number field (which reads expressions such as
// sqrt(2)/2 or cos(30), parsed by lessons/expression.ts, never evaluated as code), or a choice
// (radio buttons, or a list box when the options are many).
import { el, setText } from '../../dom/el';
import { ExpressionError, evaluate } from '../../lessons/expression';
import type { AnswerField } from '../../lessons/types';
import { t } from '../../i18n';

/** Choices with more options than this are a list box; fewer are radio buttons. */
const MAX_RADIO_OPTIONS = 4;

export interface FieldControl {
  readonly field: AnswerField;
  /** The parsed value, or an error message for the student. */
  read(): { value: number | string } | { error: string };
  setError(message: string): void;
  focus(): void;
  setEnabled(enabled: boolean): void;
  readonly element: HTMLElement;
}

let fieldCounter = 0;

export function numberControl(field: Extract<AnswerField, { kind: 'number' }>): FieldControl {
  const id = `task-field-${++fieldCounter}`;
  const wrap = el('div', 'task-field');
  const label = el('label', 'task-label', field.label);
  label.htmlFor = id;
  const input = el('input', 'task-input');
  input.id = id;
  input.type = 'text';
  input.inputMode = 'decimal';
  input.autocomplete = 'off';
  input.spellcheck = false;
  const error = el('p', 'field-error');
  error.id = `${id}-error`;
  input.setAttribute('aria-describedby', error.id);
  const row = el('span', 'task-input-row');
  row.append(input);
  if (field.unit) row.append(el('span', 'task-unit', field.unit));
  wrap.append(label, row, error);
  const setError = (message: string) => {
    setText(error, message);
    input.setAttribute('aria-invalid', String(message !== ''));
  };
  input.addEventListener('input', () => setError(''));
  return {
    field,
    element: wrap,
    read() {
      try {
        return { value: evaluate(input.value) };
      } catch (e) {
        return { error: e instanceof ExpressionError ? e.message : String(e) };
      }
    },
    setError,
    focus: () => input.focus(),
    setEnabled(enabled) {
      input.readOnly = !enabled;
      input.classList.toggle('is-locked', !enabled);
    },
  };
}

export function choiceControl(field: Extract<AnswerField, { kind: 'choice' }>): FieldControl {
  const id = `task-field-${++fieldCounter}`;
  const error = el('p', 'field-error');
  error.id = `${id}-error`;
  if (field.options.length > MAX_RADIO_OPTIONS) {
    const wrap = el('div', 'task-field');
    const label = el('label', 'task-label', field.label);
    label.htmlFor = id;
    const select = el('select', 'task-select');
    select.id = id;
    select.setAttribute('aria-describedby', error.id);
    const none = el('option', undefined, t('task.choosePlaceholder'));
    none.value = '';
    select.append(none, ...field.options.map((o) => {
      const option = el('option', undefined, o.label);
      option.value = o.value;
      return option;
    }));
    const setError = (message: string) => {
      setText(error, message);
      select.setAttribute('aria-invalid', String(message !== ''));
    };
    select.addEventListener('change', () => setError(''));
    wrap.append(label, select, error);
    return {
      field,
      element: wrap,
      read: () => (select.value === '' ? { error: 'choose one' } : { value: select.value }),
      setError,
      focus: () => select.focus(),
      setEnabled: (enabled) => (select.disabled = !enabled),
    };
  }
  const set = el('fieldset', 'task-choice');
  set.setAttribute('aria-describedby', error.id);
  set.append(el('legend', 'task-label', field.label));
  const radios = field.options.map((o) => {
    const label = el('label', 'task-option');
    const input = el('input');
    input.type = 'radio';
    input.name = id;
    input.value = o.value;
    input.addEventListener('change', () => setText(error, ''));
    label.append(input, document.createTextNode(` ${o.label}`));
    set.append(label);
    return input;
  });
  set.append(error);
  return {
    field,
    element: set,
    read() {
      const chosen = radios.find((r) => r.checked);
      return chosen ? { value: chosen.value } : { error: t('task.chooseOne') };
    },
    setError: (message) => setText(error, message),
    focus: () => (radios.find((r) => r.checked) ?? radios[0])?.focus(),
    setEnabled: (enabled) => radios.forEach((r) => (r.disabled = !enabled)),
  };
}

export function answerControl(field: AnswerField): FieldControl {
  return field.kind === 'number' ? numberControl(field) : choiceControl(field);
}
