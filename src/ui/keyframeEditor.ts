// The keyframe editor (side panel, "Keyframes" tab): the list of keys, add and delete, and
// for the selected key its time and its orientation as Euler angles (in the scene's order
// and frame, kept as entered), as axis-angle, or as a quaternion (normalised on entry).
// Every edit goes through a command; a bad value is named beside its field and the scene
// keeps its last good state. Fields follow the store, except one the user is editing.
import { lockedCombination, norm, quat, toAxisAngle, toEuler, vec3, type Quat } from '../math';
import { keyIsLocked, type Commands } from '../model/commands';
import { MAX_ABS_DEGREES, MAX_ABS_TIME, MAX_KEYS, MIN_KEYS, type Keyframe, type Scene } from '../model/scene';
import type { AppState, Store } from '../model/store';
import { fieldNumber } from '../text/format';
import './keyframeEditor.css';

type Mode = 'euler' | 'axis' | 'quat';

const MODE_LABELS: Readonly<Record<Mode, string>> = {
  euler: 'Euler angles',
  axis: 'Axis-angle',
  quat: 'Quaternion',
};

const GREEK = ['α', 'β', 'γ'] as const;

/**
 * Decimals shown in the fields; the exact stored value is kept while a field's text is
 * untouched. Entered numbers (time, Euler) drop trailing zeros; derived ones keep a fixed width.
 */
const DIGITS = { time: 3, euler: 4, axis: 4, angle: 3, quat: 4 } as const;
/** Largest axis or quaternion component typed in; the model's own limit (its squares stay finite). */
const MAX_ABS_COMPONENT = 1e150;
/** |q| this close to 1 counts as already unit (no normalisation notice). */
const UNIT_NORM_TOLERANCE = 1e-9;

/** Reads a typed number. Returns the number, or a message saying what is wrong with the text. */
function parseNumber(text: string, maxAbs = Infinity): number | string {
  const t = text.trim();
  if (t === '') return 'Enter a number.';
  const value = Number(t);
  if (Number.isNaN(value)) return `“${t.length > 24 ? t.slice(0, 24) + '…' : t}” is not a number.`;
  if (!Number.isFinite(value)) return `${t} is not a finite number.`;
  if (Math.abs(value) > maxAbs) return `${t} is too large: keep it within ±${maxAbs}.`;
  return value;
}

function sentence(message: string): string {
  return message.charAt(0).toUpperCase() + message.slice(1) + (/[.!?]$/.test(message) ? '' : '.');
}

function errorMessage(error: unknown): string {
  if (error instanceof RangeError || error instanceof TypeError) return sentence(error.message);
  throw error;
}

interface FieldSpec {
  readonly id: string;
  /** The visible label's content; it is also the field's accessible name. */
  readonly label: Node[];
  readonly unit: string;
  readonly digits: number;
  /** Drop trailing zeros (entered numbers) or keep a fixed width (derived ones). */
  readonly trim: boolean;
  readonly maxAbs: number;
  /** Enter: apply the field's group (see commitOnLeave for the other way). */
  readonly onCommit: (field: NumberField) => void;
}

/** One numeric text field with its label, unit and message element. */
class NumberField {
  readonly input: HTMLInputElement;
  readonly wrapper: HTMLElement;
  readonly error: HTMLElement;
  /** The value last written from the state, and the text it was shown as. */
  private shown = 0;
  private shownText = '';
  /** The user has typed since the field was last filled from the state. */
  dirty = false;
  private readonly spec: FieldSpec;

  constructor(spec: FieldSpec) {
    this.spec = spec;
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
    // A changed field is checked at once; its group is applied on Enter or on leaving the group,
    // so that typing an axis (0, 0, 1) over (1, 0, 0) never passes through a refused zero axis.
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

  /** Shows `value` unless the user is editing this field. */
  show(value: number): void {
    if (this.dirty) return;
    this.shown = value;
    this.shownText = fieldNumber(value, this.spec.digits, this.spec.trim);
    // Rewriting an unchanged text would move the caret of a field the user has just entered.
    if (this.input.value !== this.shownText) this.input.value = this.shownText;
  }

  validate(): void {
    const value = this.read();
    if (typeof value === 'string') this.setError(value);
    else this.clearError();
  }

  /** The field's number: the exact stored value while the text is as shown. */
  read(): number | string {
    const text = this.input.value.trim();
    if (text === this.shownText) return this.shown;
    return parseNumber(text, this.spec.maxAbs);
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

/** Reads every field of a group; shows each parse problem beside its field. */
function readGroup(fields: readonly NumberField[]): number[] | null {
  const values: number[] = [];
  let ok = true;
  for (const field of fields) {
    const value = field.read();
    if (typeof value === 'string') {
      field.setError(value);
      ok = false;
    } else {
      values.push(value);
      field.clearError();
    }
  }
  return ok ? values : null;
}

/** Applies a group of fields when focus leaves it with something typed, blaming the field left. */
function commitOnLeave(container: HTMLElement, fields: readonly NumberField[], commit: (changed: NumberField) => void): void {
  container.addEventListener('focusout', (event) => {
    if (event.relatedTarget instanceof Node && container.contains(event.relatedTarget)) return;
    const left = fields.find((f) => f.input === event.target);
    const changed = left?.dirty ? left : fields.find((f) => f.dirty);
    if (changed) commit(changed);
  });
}

function span(className: string, text: string): HTMLSpanElement {
  const s = document.createElement('span');
  s.className = className;
  s.textContent = text;
  return s;
}

function hidden(text: string): HTMLSpanElement {
  return span('visually-hidden', text);
}

function axisClass(letter: string): string {
  return `ke-axis ke-axis-${letter.toLowerCase()}`;
}

export function mountKeyframeEditor(panel: HTMLElement, store: Store, commands: Commands): void {
  const root = document.createElement('div');
  root.className = 'ke';

  // ---- the list of keys ----------------------------------------------------------------
  const caption = document.createElement('p');
  caption.className = 'ke-caption';
  caption.id = 'ke-list-caption';

  const columns = document.createElement('div');
  columns.className = 'ke-row ke-columns';
  columns.setAttribute('aria-hidden', 'true');

  const list = document.createElement('ul');
  list.className = 'ke-list';
  list.id = 'ke-list';
  list.setAttribute('role', 'listbox');
  list.setAttribute('aria-label', 'Keyframes');
  list.setAttribute('aria-describedby', caption.id);
  list.tabIndex = 0;

  // ---- add / delete ----------------------------------------------------------------------
  const actions = document.createElement('div');
  actions.className = 'ke-actions';
  const addButton = document.createElement('button');
  addButton.type = 'button';
  addButton.className = 'ke-add';
  const addTime = span('ke-add-time', '');
  addButton.append(span('ke-icon', '+'), 'Add at playhead ', addTime);
  addButton.querySelector('.ke-icon')!.setAttribute('aria-hidden', 'true');
  const deleteButton = document.createElement('button');
  deleteButton.type = 'button';
  deleteButton.className = 'ke-delete';
  const actionNote = document.createElement('p');
  actionNote.id = 'ke-action-note';
  actionNote.className = 'ke-note';
  actionNote.setAttribute('aria-live', 'polite');
  addButton.setAttribute('aria-describedby', actionNote.id);
  deleteButton.setAttribute('aria-describedby', actionNote.id);
  actions.append(addButton, deleteButton);
  /** An error from the last add/delete, shown until the scene or selection changes. */
  let actionError = '';

  // ---- the selected key's editor ---------------------------------------------------------
  const detail = document.createElement('section');
  detail.className = 'ke-detail';
  detail.setAttribute('aria-labelledby', 'ke-detail-title');
  const title = document.createElement('h2');
  title.id = 'ke-detail-title';
  title.className = 'ke-title';
  const hint = document.createElement('p');
  hint.className = 'ke-hint';
  hint.textContent = 'Select a key in the list (click it, or focus the list and use ↑/↓) to edit its time and orientation.';
  const body = document.createElement('div');
  body.className = 'ke-body';

  const commitTime = (field: NumberField) => {
    const index = store.get().selected;
    if (index === null) return;
    const value = field.read();
    if (typeof value === 'string') return field.setError(value);
    const message = timeProblem(store.get().scene, index, value);
    if (message) return field.setError(message);
    try {
      commands.setKeyTime(index, value, null);
      field.accept();
      render(store.get(), true);
    } catch (error) {
      field.setError(errorMessage(error));
    }
  };
  const timeLabel = span('', '');
  const timeField = new NumberField({
    id: 'ke-time', label: [timeLabel], unit: 's', digits: DIGITS.time, trim: true, maxAbs: MAX_ABS_TIME, onCommit: commitTime,
  });
  const timeRow = document.createElement('div');
  timeRow.className = 'ke-time-row';
  timeRow.append(timeField.wrapper);
  const timeErrors = errorBox([timeField]);

  // Mode switch: native radios, styled as a segmented control.
  const modeGroup = document.createElement('fieldset');
  modeGroup.className = 'ke-modes';
  const modeLegend = document.createElement('legend');
  modeLegend.className = 'visually-hidden';
  modeLegend.textContent = 'Edit the orientation as';
  modeGroup.append(modeLegend);
  const modeRadios = new Map<Mode, HTMLInputElement>();
  let mode: Mode = 'euler';
  for (const m of ['euler', 'axis', 'quat'] as const) {
    const label = document.createElement('label');
    label.className = 'ke-mode';
    const radio = document.createElement('input');
    radio.type = 'radio';
    radio.name = 'ke-mode';
    radio.value = m;
    radio.checked = m === mode;
    radio.addEventListener('change', () => {
      if (!radio.checked) return;
      mode = m;
      for (const [k, set] of modeSets) set.hidden = k !== mode;
    });
    modeRadios.set(m, radio);
    label.append(radio, span('ke-mode-text', MODE_LABELS[m]));
    modeGroup.append(label);
  }

  // Euler angles.
  const eulerLegend = document.createElement('legend');
  const eulerLabels = GREEK.map(() => span('ke-axis', ''));
  const eulerFields = GREEK.map(
    (g, i) =>
      new NumberField({
        id: `ke-euler-${i}`,
        label: [span('ke-greek', g), span('ke-about', ' about '), eulerLabels[i]!],
        unit: '°', digits: DIGITS.euler, trim: true, maxAbs: MAX_ABS_DEGREES,
        onCommit: (f) => commitEuler(f),
      }),
  );
  const lockNote = document.createElement('p');
  lockNote.className = 'ke-lock';
  const eulerSet = fieldSet('ke-set-euler', eulerLegend, eulerFields, [lockNote]);

  // Axis-angle.
  const axisLegend = document.createElement('legend');
  axisLegend.textContent = 'Axis (any length) and angle θ';
  const axisFields = [
    ...(['x', 'y', 'z'] as const).map(
      (c) =>
        new NumberField({
          id: `ke-axis-${c}`, label: [span('ke-about', 'axis '), span(axisClass(c), c)],
          unit: '', digits: DIGITS.axis, trim: false, maxAbs: MAX_ABS_COMPONENT, onCommit: (f) => commitAxis(f),
        }),
    ),
    new NumberField({
      id: 'ke-angle', label: [span('ke-about', 'angle '), span('ke-greek', 'θ')],
      unit: '°', digits: DIGITS.angle, trim: false, maxAbs: MAX_ABS_DEGREES, onCommit: (f) => commitAxis(f),
    }),
  ];
  const axisNote = document.createElement('p');
  axisNote.className = 'field-notice ke-notice';
  axisNote.setAttribute('aria-live', 'polite');
  const axisSet = fieldSet('ke-set-axis', axisLegend, axisFields, [axisNote]);

  // Quaternion.
  const quatLegend = document.createElement('legend');
  quatLegend.textContent = 'Quaternion w + xi + yj + zk (normalised on entry)';
  const quatFields = (['w', 'x', 'y', 'z'] as const).map(
    (c) =>
      new NumberField({
        id: `ke-quat-${c}`, label: [hidden('quaternion '), span(c === 'w' ? 'ke-greek' : axisClass(c), c)],
        unit: '', digits: DIGITS.quat, trim: false, maxAbs: MAX_ABS_COMPONENT, onCommit: (f) => commitQuat(f),
      }),
  );
  const quatNote = document.createElement('p');
  quatNote.className = 'field-notice ke-notice';
  quatNote.setAttribute('aria-live', 'polite');
  const quatSet = fieldSet('ke-set-quat', quatLegend, quatFields, [quatNote]);

  const modeSets = new Map<Mode, HTMLFieldSetElement>([
    ['euler', eulerSet],
    ['axis', axisSet],
    ['quat', quatSet],
  ]);
  axisSet.hidden = true;
  quatSet.hidden = true;

  body.append(timeRow, timeErrors, modeGroup, eulerSet, axisSet, quatSet);
  detail.append(title, hint, body);
  root.append(caption, columns, list, actions, actionNote, detail);
  panel.append(root);

  const allFields = [timeField, ...eulerFields, ...axisFields, ...quatFields];
  commitOnLeave(timeRow, [timeField], commitTime);
  commitOnLeave(eulerSet, eulerFields, (f) => commitEuler(f));
  commitOnLeave(axisSet, axisFields, (f) => commitAxis(f));
  commitOnLeave(quatSet, quatFields, (f) => commitQuat(f));

  // ---- commits ---------------------------------------------------------------------------
  /** Runs `edit` for the selected key; a thrown message goes beside the field just changed. */
  const commitGroup = (
    fields: readonly NumberField[],
    changed: NumberField,
    edit: (index: number, values: number[]) => void,
  ): boolean => {
    const index = store.get().selected;
    if (index === null) return false;
    const values = readGroup(fields);
    if (!values) return false;
    try {
      edit(index, values);
    } catch (error) {
      changed.setError(errorMessage(error));
      return false;
    }
    for (const field of fields) field.accept();
    // Text typed into the other orientation modes described the old orientation: drop it.
    for (const group of [eulerFields, axisFields, quatFields]) {
      if (group !== fields) for (const field of group) field.revert();
    }
    render(store.get(), true);
    return true;
  };

  const commitEuler = (changed: NumberField) => {
    commitGroup(eulerFields, changed, (index, [a, b, c]) => commands.setKeyEuler(index, [a!, b!, c!], null));
  };

  const commitAxis = (changed: NumberField) => {
    let entered: { axis: [number, number, number]; angle: number } | null = null;
    const ok = commitGroup(axisFields, changed, (index, [x, y, z, angle]) => {
      if (x === 0 && y === 0 && z === 0) throw new RangeError('The zero vector has no direction: give the axis a non-zero component.');
      entered = { axis: [x!, y!, z!], angle: angle! };
      commands.setKeyAxisAngle(index, vec3(x!, y!, z!), angle!, null);
    });
    if (ok && entered) axisNote.textContent = axisNotice(entered, store.get());
  };

  const commitQuat = (changed: NumberField) => {
    let size = 1;
    const ok = commitGroup(quatFields, changed, (index, [w, x, y, z]) => {
      const q = quat(w!, x!, y!, z!);
      if (w === 0 && x === 0 && y === 0 && z === 0) {
        throw new RangeError('The zero quaternion is no rotation: give it a non-zero component.');
      }
      size = norm(q);
      commands.setKeyQuat(index, q, null);
    });
    // The notice describes the stored key, so a refused attempt leaves it as it was.
    if (ok) quatNote.textContent = Math.abs(size - 1) > UNIT_NORM_TOLERANCE ? `Normalised: |q| was ${formatNorm(size)}` : '';
  };

  // ---- list and actions --------------------------------------------------------------------
  const selectKey = (index: number) => {
    const key = store.get().scene.keyframes[index];
    if (!key) return;
    commands.select(index);
    commands.seek(key.time);
  };

  const runAction = (action: () => void) => {
    try {
      action();
      actionError = '';
    } catch (error) {
      actionError = errorMessage(error);
    }
    renderActions(store.get());
  };

  addButton.addEventListener('click', () => runAction(() => commands.addKeyframe()));
  const deleteSelected = () =>
    runAction(() => {
      const { selected } = store.get();
      if (selected === null) throw new RangeError('Select a key first, then delete it.');
      commands.deleteKeyframe(selected);
      const count = store.get().scene.keyframes.length;
      selectKey(Math.min(selected, count - 1));
    });
  deleteButton.addEventListener('click', deleteSelected);

  list.addEventListener('click', (event) => {
    const option = (event.target as Element).closest<HTMLElement>('[role="option"]');
    if (option?.dataset.index !== undefined) {
      selectKey(Number(option.dataset.index));
      list.focus();
    }
  });
  list.addEventListener('keydown', (event) => {
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    const { selected, scene } = store.get();
    const last = scene.keyframes.length - 1;
    let target: number | null = null;
    if (event.key === 'ArrowDown') target = selected === null ? 0 : Math.min(last, selected + 1);
    else if (event.key === 'ArrowUp') target = selected === null ? 0 : Math.max(0, selected - 1);
    else if (event.key === 'Home') target = 0;
    else if (event.key === 'End') target = last;
    else if (event.key === 'Enter' || event.key === ' ') target = selected ?? 0;
    else if (event.key === 'Delete' || event.key === 'Backspace') {
      event.preventDefault();
      deleteSelected();
      return;
    } else return;
    event.preventDefault();
    selectKey(target);
  });

  // ---- rendering ---------------------------------------------------------------------------
  let shownScene: Scene | null = null;
  let shownSelected: number | null | undefined;

  const renderList = (state: AppState) => {
    const { scene, selected } = state;
    const order = scene.order;
    caption.textContent = `${scene.keyframes.length} keys (${MIN_KEYS}–${MAX_KEYS}). Euler angles in degrees, as entered, ${scene.frame} ${order}.`;
    columns.replaceChildren(
      span('ke-k', 'Key'),
      span('ke-t', 'Time (s)'),
      ...[0, 1, 2].map((i) => {
        const head = span('ke-a', '');
        head.append(span('ke-greek', GREEK[i]!), ' ', span(axisClass(order[i]!), order[i]!));
        return head;
      }),
    );
    list.replaceChildren(
      ...scene.keyframes.map((key, i) => {
        const option = document.createElement('li');
        option.id = `ke-key-${i}`;
        option.className = 'ke-row ke-option';
        option.dataset.index = String(i);
        option.setAttribute('role', 'option');
        option.setAttribute('aria-selected', String(i === selected));
        const locked = keyIsLocked(scene, key);
        const angles = key.euler.map((v) => fieldNumber(v, 1, false));
        option.setAttribute(
          'aria-label',
          `K${i + 1}, ${fieldNumber(key.time, 2, false)} s, ` +
            angles.map((v, j) => `${GREEK[j]} ${v}°`).join(', ') +
            (locked ? ', gimbal lock' : ''),
        );
        option.append(
          span('ke-k', `K${i + 1}`),
          span('ke-t', fieldNumber(key.time, 2, false)),
          ...angles.map((v) => span('ke-a', v)),
        );
        if (locked) {
          const badge = span('ke-badge', 'lock');
          badge.title = 'Gimbal lock: one degree of freedom lost';
          option.append(badge);
        }
        return option;
      }),
    );
    if (selected === null) list.removeAttribute('aria-activedescendant');
    else list.setAttribute('aria-activedescendant', `ke-key-${selected}`);
  };

  const renderActions = (state: AppState) => {
    const count = state.scene.keyframes.length;
    addTime.textContent = `(${state.time.toFixed(2)} s)`;
    const addBlocked = count >= MAX_KEYS;
    addButton.setAttribute('aria-disabled', String(addBlocked));
    const deleteReason =
      count <= MIN_KEYS ? `A scene needs at least ${MIN_KEYS} keys, so none can be deleted.` : state.selected === null ? 'Select a key to delete it.' : '';
    deleteButton.setAttribute('aria-disabled', String(deleteReason !== ''));
    deleteButton.textContent = state.selected === null ? 'Delete key' : `Delete K${state.selected + 1}`;
    const reasons = [addBlocked ? `A scene holds at most ${MAX_KEYS} keys.` : '', count <= MIN_KEYS ? deleteReason : ''].filter(Boolean);
    actionNote.classList.toggle('field-error', actionError !== '');
    actionNote.textContent = actionError || reasons.join(' ');
  };

  const renderDetail = (state: AppState, selectionChanged: boolean) => {
    const { scene, selected } = state;
    const key: Keyframe | undefined = selected === null ? undefined : scene.keyframes[selected];
    if (selectionChanged) {
      for (const field of allFields) field.revert();
      axisNote.textContent = '';
      quatNote.textContent = '';
    }
    if (!key || selected === null) {
      title.textContent = 'Edit a key';
      hint.hidden = false;
      body.hidden = true;
      return;
    }
    hint.hidden = true;
    body.hidden = false;
    const locked = keyIsLocked(scene, key);
    title.textContent = `K${selected + 1} at ${fieldNumber(key.time, 3)} s`;
    timeLabel.textContent = `Time of K${selected + 1}`;
    timeField.show(key.time);

    const order = scene.order;
    eulerLegend.textContent = `Degrees, ${scene.frame} ${order}, kept as entered`;
    const radio = modeRadios.get('euler')!.nextElementSibling as HTMLElement;
    radio.textContent = `Euler ${order}`;
    eulerLabels.forEach((label, i) => {
      label.className = axisClass(order[i]!);
      label.textContent = order[i]!;
    });
    eulerFields.forEach((field, i) => field.show(key.euler[i]!));
    lockNote.textContent = locked ? lockText(scene, key) : '';

    const { axis, angle } = toAxisAngle(key.q);
    [axis.x, axis.y, axis.z, (angle * 180) / Math.PI].forEach((v, i) => axisFields[i]!.show(v));
    [key.q.w, key.q.x, key.q.y, key.q.z].forEach((v, i) => quatFields[i]!.show(v));
  };

  /** `force`: after a commit of our own, refresh even if only the edited key changed. */
  const render = (state: AppState, force = false) => {
    const sceneChanged = state.scene !== shownScene;
    const countChanged = !shownScene || shownScene.keyframes.length !== state.scene.keyframes.length;
    const selectionChanged = state.selected !== shownSelected || countChanged;
    if (sceneChanged || selectionChanged) {
      if (actionError && (sceneChanged || selectionChanged)) actionError = '';
      renderList(state);
      renderDetail(state, selectionChanged);
    } else if (force) {
      renderDetail(state, false);
    }
    renderActions(state);
    shownScene = state.scene;
    shownSelected = state.selected;
  };

  store.subscribe((state, previous) => {
    if (state.scene !== previous.scene || state.selected !== previous.selected || state.time !== previous.time) render(state);
  });
  render(store.get());
}

function fieldSet(id: string, legend: HTMLLegendElement, fields: readonly NumberField[], extra: HTMLElement[]): HTMLFieldSetElement {
  const set = document.createElement('fieldset');
  set.id = id;
  set.className = 'ke-set';
  const grid = document.createElement('div');
  grid.className = `ke-grid ke-grid-${fields.length}`;
  grid.append(...fields.map((f) => f.wrapper));
  set.append(legend, grid, errorBox(fields), ...extra);
  return set;
}

/** The messages of a row of fields, under the row, each tied to its field by id. */
function errorBox(fields: readonly NumberField[]): HTMLElement {
  const box = document.createElement('div');
  box.className = 'ke-errors';
  box.setAttribute('aria-live', 'polite');
  box.append(...fields.map((f) => f.error));
  return box;
}

/** Why `time` cannot be key `index`'s time, in the list's own names (K1…), or ''. */
function timeProblem(scene: Scene, index: number, time: number): string {
  const before = scene.keyframes[index - 1];
  const after = scene.keyframes[index + 1];
  const name = `K${index + 1}`;
  if (before && !(time > before.time)) {
    return `${name} must come after K${index} (${fieldNumber(before.time, 3)} s): key times increase strictly.`;
  }
  if (after && !(time < after.time)) {
    return `${name} must come before K${index + 2} (${fieldNumber(after.time, 3)} s): key times increase strictly.`;
  }
  return '';
}

function formatNorm(size: number): string {
  const short = size.toFixed(3);
  return short === '1.000' ? size.toPrecision(10) : short;
}

function lockText(scene: Scene, key: Keyframe): string {
  const middle = toEuler(key.q, scene.order, scene.frame).angles[1];
  const combination = lockedCombination(scene.order, middle, scene.frame);
  const which = combination === 'a-c' ? 'α − γ' : 'α + γ';
  return `Gimbal lock: at this β only ${which} matters; the rig has lost a degree of freedom.`;
}

/** Says how the stored rotation is shown when it differs from what was typed. */
function axisNotice(entered: { axis: [number, number, number]; angle: number }, state: AppState): string {
  const key = state.selected === null ? undefined : state.scene.keyframes[state.selected];
  if (!key) return '';
  const { axis, angle } = toAxisAngle(key.q);
  const shown = [axis.x, axis.y, axis.z, (angle * 180) / Math.PI].map((v) => fieldNumber(v, DIGITS.axis));
  const typed = [...entered.axis, entered.angle].map((v) => fieldNumber(v, DIGITS.axis));
  if (shown.every((s, i) => s === typed[i])) return '';
  return 'Shown as the same rotation with a unit axis and θ between 0° and 180°.';
}
