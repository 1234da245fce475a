// The keyframe editor (side panel, "Keyframes" tab): the list of keys, add and delete, and
// for the selected key its time and its orientation as Euler angles (in the scene's order
// and frame, kept as entered), as axis-angle, or as a quaternion (normalised on entry).
// Every edit goes through a command; the fields only parse text, and a command's refusal is
// shown beside the field that caused it while the scene keeps its last good state. Fields
// follow the store, except one the user is editing.
import { lockedCombination, norm, quat, toAxisAngle, toEuler, vec3 } from '../math';
import { keyIsLocked, type Commands } from '../model/commands';
import { isUnitLength, MAX_KEYS, MIN_KEYS, type Keyframe, type Scene } from '../model/scene';
import type { AppState, Store } from '../model/store';
import { isWithheld, WITHHELD_TEXT, type LessonSession } from '../model/lessonSession';
import { ANGLE_NAMES } from '../model/rigRings';
import { el } from '../dom/el';
import { NumberField, refusal } from '../dom/numberField';
import { combinationText } from '../text/rigText';
import { fieldNumber, fmtSeconds } from '../text/format';
import { decimalMark, listSeparator, t } from '../i18n';
import './keyframeEditor.css';
import { panelFrames } from './frameScheduler';

type Mode = 'euler' | 'axis' | 'quat';

const MODE_LABELS: Readonly<Record<Mode, string>> = {
  get euler() {
    return t('method.euler');
  },
  get axis() {
    return t('editor.mode.axis');
  },
  get quat() {
    return t('editor.mode.quat');
  },
};

/**
 * Decimals shown in the fields; the exact stored value is kept while a field's text is
 * untouched. Entered numbers (time, Euler) drop trailing zeros; derived ones keep a fixed width.
 */
const DIGITS = { time: 3, euler: 4, axis: 4, angle: 3, quat: 4 } as const;

function span(className: string, text: string): HTMLSpanElement {
  return el('span', className, text);
}

function axisClass(letter: string): string {
  return `ke-axis ke-axis-${letter.toLowerCase()}`;
}

/** Reads every field of a group; shows each parse problem beside its field. */
function readGroup(fields: readonly NumberField[]): number[] | null {
  const values: number[] = [];
  let ok = true;
  for (const field of fields) {
    const parsed = field.read();
    if (parsed.ok) {
      values.push(parsed.value);
      field.clearError();
    } else {
      field.setError(parsed.error);
      ok = false;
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

function fieldSet(id: string, legend: HTMLLegendElement, fields: readonly NumberField[], extra: HTMLElement[]): HTMLFieldSetElement {
  const set = el('fieldset', 'ke-set');
  set.id = id;
  const grid = el('div', `ke-grid ke-grid-${fields.length}`);
  grid.append(...fields.map((f) => f.wrapper));
  set.append(legend, grid, errorBox(fields), ...extra);
  return set;
}

/** The messages of a row of fields, under the row, each tied to its field by id. */
function errorBox(fields: readonly NumberField[]): HTMLElement {
  const box = el('div', 'ke-errors');
  box.setAttribute('aria-live', 'polite');
  box.append(...fields.map((f) => f.error));
  return box;
}

function formatNorm(size: number): string {
  const short = size.toFixed(3);
  const text = short === '1.000' ? size.toPrecision(10) : short;
  return decimalMark() === ',' ? text.replace('.', ',') : text;
}

function lockText(scene: Scene, key: Keyframe, held: boolean): string {
  const middle = toEuler(key.q, scene.order, scene.frame).angles[1];
  const combination = lockedCombination(scene.order, middle, scene.frame) ?? 'a+c';
  return held ? t('editor.lockHeld', { withheld: WITHHELD_TEXT }) : t('editor.lock', { combination: combinationText(combination) });
}

/** The fields that edit the selected key: time, and the orientation in three notations. */
class KeyDetail {
  readonly element = el('section', 'ke-detail');
  readonly title = el('h2', 'ke-title');
  readonly hint = el('p', 'ke-hint', t('editor.hint'));
  readonly body = el('div', 'ke-body');
  readonly timeLabel = span('', '');
  readonly timeField: NumberField;
  readonly eulerLegend = el('legend');
  readonly eulerLabels = ANGLE_NAMES.map(() => span('ke-axis', ''));
  readonly eulerFields: NumberField[];
  readonly axisFields: NumberField[];
  readonly quatFields: NumberField[];
  readonly lockNote = el('p', 'ke-lock');
  readonly axisNote = el('p', 'field-notice ke-notice');
  readonly quatNote = el('p', 'field-notice ke-notice');
  readonly eulerModeText = span('ke-mode-text', MODE_LABELS.euler);
  private readonly sets = new Map<Mode, HTMLFieldSetElement>();

  constructor(private readonly editor: KeyframeEditor) {
    this.element.setAttribute('aria-labelledby', 'ke-detail-title');
    this.title.id = 'ke-detail-title';
    this.timeField = new NumberField({
      id: 'ke-time', label: [this.timeLabel], unit: 's', digits: DIGITS.time, trim: true, onCommit: () => editor.commitTime(),
    });
    this.eulerFields = ANGLE_NAMES.map((name, i) => new NumberField({
      id: `ke-euler-${i}`, label: [span('ke-greek', name), span('ke-about', ` ${t('editor.about')} `), this.eulerLabels[i]!],
      unit: '°', digits: DIGITS.euler, trim: true, onCommit: (f) => editor.commitEuler(f),
    }));
    this.axisFields = [
      ...(['x', 'y', 'z'] as const).map((c) => new NumberField({
        id: `ke-axis-${c}`, label: [span('ke-about', `${t('editor.axis')} `), span(axisClass(c), c)],
        unit: '', digits: DIGITS.axis, trim: false, onCommit: (f) => editor.commitAxis(f),
      })),
      new NumberField({
        id: 'ke-angle', label: [span('ke-about', `${t('editor.angle')} `), span('ke-greek', 'θ')],
        unit: '°', digits: DIGITS.angle, trim: false, onCommit: (f) => editor.commitAxis(f),
      }),
    ];
    this.quatFields = (['w', 'x', 'y', 'z'] as const).map((c) => new NumberField({
      id: `ke-quat-${c}`, label: [span('visually-hidden', `${t('editor.quaternionWord')} `), span(c === 'w' ? 'ke-greek' : axisClass(c), c)],
      unit: '', digits: DIGITS.quat, trim: false, onCommit: (f) => editor.commitQuat(f),
    }));
    this.build();
  }

  get allFields(): NumberField[] {
    return [this.timeField, ...this.eulerFields, ...this.axisFields, ...this.quatFields];
  }

  private build(): void {
    const timeRow = el('div', 'ke-time-row');
    timeRow.append(this.timeField.wrapper);
    const axisLegend = el('legend', undefined, t('editor.axisLegend'));
    const quatLegend = el('legend', undefined, t('editor.quatLegend'));
    this.axisNote.setAttribute('aria-live', 'polite');
    this.quatNote.setAttribute('aria-live', 'polite');
    this.sets.set('euler', fieldSet('ke-set-euler', this.eulerLegend, this.eulerFields, [this.lockNote]));
    this.sets.set('axis', fieldSet('ke-set-axis', axisLegend, this.axisFields, [this.axisNote]));
    this.sets.set('quat', fieldSet('ke-set-quat', quatLegend, this.quatFields, [this.quatNote]));
    this.showMode('euler');
    this.body.append(timeRow, errorBox([this.timeField]), this.modeSwitch(), ...this.sets.values());
    this.element.append(this.title, this.hint, this.body);
    commitOnLeave(timeRow, [this.timeField], () => this.editor.commitTime());
    commitOnLeave(this.sets.get('euler')!, this.eulerFields, (f) => this.editor.commitEuler(f));
    commitOnLeave(this.sets.get('axis')!, this.axisFields, (f) => this.editor.commitAxis(f));
    commitOnLeave(this.sets.get('quat')!, this.quatFields, (f) => this.editor.commitQuat(f));
  }

  /** Native radios, styled as a segmented control. */
  private modeSwitch(): HTMLFieldSetElement {
    const group = el('fieldset', 'ke-modes');
    group.append(el('legend', 'visually-hidden', t('editor.modes')));
    for (const m of ['euler', 'axis', 'quat'] as const) {
      const label = el('label', 'ke-mode');
      const radio = el('input');
      radio.type = 'radio';
      radio.name = 'ke-mode';
      radio.value = m;
      radio.checked = m === 'euler';
      radio.addEventListener('change', () => {
        if (radio.checked) this.showMode(m);
      });
      label.append(radio, m === 'euler' ? this.eulerModeText : span('ke-mode-text', MODE_LABELS[m]));
      group.append(label);
    }
    return group;
  }

  private showMode(mode: Mode): void {
    for (const [m, set] of this.sets) set.hidden = m !== mode;
  }

  render(scene: Scene, selected: number | null, selectionChanged: boolean, session: LessonSession): void {
    const key = selected === null ? undefined : scene.keyframes[selected];
    if (selectionChanged) {
      for (const field of this.allFields) field.revert();
      this.axisNote.textContent = '';
      this.quatNote.textContent = '';
    }
    this.hint.hidden = key !== undefined;
    this.body.hidden = key === undefined;
    if (!key || selected === null) {
      this.title.textContent = t('editor.editKey');
      return;
    }
    this.title.textContent = t('editor.title', { n: selected + 1, time: fieldNumber(key.time, 3) });
    this.timeLabel.textContent = t('editor.timeOf', { n: selected + 1 });
    this.timeField.show(key.time);
    const order = scene.order;
    this.eulerLegend.textContent = t('editor.eulerLegend', { order: t('order.caption', { frame: scene.frame, order }) });
    this.eulerModeText.textContent = t('editor.eulerMode', { order });
    this.eulerLabels.forEach((label, i) => {
      label.className = axisClass(order[i]!);
      label.textContent = order[i]!;
    });
    // A lesson's open question may ask for what these fields would compute: they hold it back.
    const heldAngles = key.derived === true && isWithheld(session, 'euler-angles');
    const heldQuat = isWithheld(session, 'quaternion');
    this.eulerFields.forEach((field, i) => (heldAngles ? field.hold(WITHHELD_TEXT) : field.show(key.euler[i]!)));
    this.lockNote.textContent = keyIsLocked(scene, key) ? lockText(scene, key, isWithheld(session, 'lock-combination')) : '';
    const { axis, angle } = toAxisAngle(key.q);
    [axis.x, axis.y, axis.z, (angle * 180) / Math.PI].forEach((v, i) => (heldQuat ? this.axisFields[i]!.hold(WITHHELD_TEXT) : this.axisFields[i]!.show(v)));
    [key.q.w, key.q.x, key.q.y, key.q.z].forEach((v, i) => (heldQuat ? this.quatFields[i]!.hold(WITHHELD_TEXT) : this.quatFields[i]!.show(v)));
  }
}

class KeyframeEditor {
  private readonly caption = el('p', 'ke-caption');
  private readonly columns = el('div', 'ke-row ke-columns');
  private readonly list = el('ul', 'ke-list');
  private readonly addButton = el('button', 'ke-add');
  private readonly addTime = span('ke-add-time', '');
  private readonly deleteButton = el('button', 'ke-delete');
  private readonly actionNote = el('p', 'ke-note');
  private readonly detail: KeyDetail;
  /** An error from the last add/delete, shown until the scene or selection changes from the one it was refused in. */
  private actionError = '';
  /** The scene and selection the error was refused in: a render of a change made before it (rendered later) keeps it. */
  private actionErrorIn: { scene: Scene; selected: number | null } | null = null;
  private shownScene: Scene | null = null;
  /** The lesson session last rendered: what an open question withholds changes what the fields show. */
  private shownSession: LessonSession | null = null;
  private shownSelected: number | null | undefined;

  constructor(
    panel: HTMLElement,
    private readonly store: Store,
    private readonly commands: Commands,
  ) {
    this.detail = new KeyDetail(this);
    const root = el('div', 'ke');
    // The column heads and the keys share one grid (CSS subgrid), so each column is as wide as its
    // widest entry, head or value, in every language.
    const table = el('div', 'ke-table');
    table.append(this.columns, this.list);
    root.append(this.caption, table, this.buildActions(), this.actionNote, this.detail.element);
    panel.append(root);
    this.buildList();
    this.unsubscribe = panelFrames(store).add(root, (state, drawn) => {
      if (!drawn || state.scene !== drawn.scene || state.selected !== drawn.selected || state.time !== drawn.time || state.session !== drawn.session) this.render(state);
    });
    this.root = root;
  }

  private readonly unsubscribe: () => void;
  private readonly root: HTMLElement;

  /** Takes the editor out of its panel and out of the panels' frames. */
  unmount(): void {
    this.unsubscribe();
    this.root.remove();
  }

  private buildList(): void {
    this.caption.id = 'ke-list-caption';
    this.columns.setAttribute('aria-hidden', 'true');
    const list = this.list;
    list.id = 'ke-list';
    list.setAttribute('role', 'listbox');
    list.setAttribute('aria-label', t('tabs.keys'));
    list.setAttribute('aria-describedby', this.caption.id);
    list.tabIndex = 0;
    list.addEventListener('click', (event) => {
      const option = (event.target as Element).closest<HTMLElement>('[role="option"]');
      if (option?.dataset.index !== undefined) {
        this.selectKey(Number(option.dataset.index));
        list.focus();
      }
    });
    list.addEventListener('keydown', (event) => this.onListKey(event));
  }

  private onListKey(event: KeyboardEvent): void {
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    const { selected, scene } = this.store.get();
    const last = scene.keyframes.length - 1;
    const targets: Record<string, number> = {
      ArrowDown: selected === null ? 0 : Math.min(last, selected + 1),
      ArrowUp: selected === null ? 0 : Math.max(0, selected - 1),
      Home: 0,
      End: last,
      Enter: selected ?? 0,
      ' ': selected ?? 0,
    };
    if (event.key === 'Delete' || event.key === 'Backspace') {
      event.preventDefault();
      this.deleteSelected();
      return;
    }
    const target = targets[event.key];
    if (target === undefined) return;
    event.preventDefault();
    this.selectKey(target);
  }

  private buildActions(): HTMLElement {
    const actions = el('div', 'ke-actions');
    this.addButton.type = 'button';
    const icon = span('ke-icon', '+');
    icon.setAttribute('aria-hidden', 'true');
    this.addButton.append(icon, `${t('editor.add')} `, this.addTime);
    this.deleteButton.type = 'button';
    this.actionNote.id = 'ke-action-note';
    this.actionNote.setAttribute('aria-live', 'polite');
    this.addButton.setAttribute('aria-describedby', this.actionNote.id);
    this.deleteButton.setAttribute('aria-describedby', this.actionNote.id);
    this.addButton.addEventListener('click', () => this.runAction(() => this.commands.addKeyframe()));
    this.deleteButton.addEventListener('click', () => this.deleteSelected());
    actions.append(this.addButton, this.deleteButton);
    return actions;
  }

  // ---- commits ---------------------------------------------------------------------------

  commitTime(): void {
    const field = this.detail.timeField;
    this.commitGroup([field], field, (index, [time]) => this.commands.setKeyTime(index, time!));
  }

  commitEuler(changed: NumberField): void {
    this.commitGroup(this.detail.eulerFields, changed, (index, [a, b, c]) => this.commands.setKeyEuler(index, [a!, b!, c!]));
  }

  commitAxis(changed: NumberField): void {
    let entered: number[] = [];
    const ok = this.commitGroup(this.detail.axisFields, changed, (index, [x, y, z, angle]) => {
      entered = [x!, y!, z!, angle!];
      this.commands.setKeyAxisAngle(index, vec3(x!, y!, z!), angle!);
    });
    if (ok) this.detail.axisNote.textContent = this.axisNotice(entered);
  }

  commitQuat(changed: NumberField): void {
    let size = 1;
    let unit = true;
    const ok = this.commitGroup(this.detail.quatFields, changed, (index, [w, x, y, z]) => {
      const q = quat(w!, x!, y!, z!);
      size = norm(q);
      unit = isUnitLength(q);
      this.commands.setKeyQuat(index, q);
    });
    // The notice describes the stored key, so a refused attempt leaves it as it was.
    if (ok) this.detail.quatNote.textContent = unit ? '' : t('editor.normalised', { size: formatNorm(size) });
  }

  /** Runs `edit` for the selected key; a refusal goes beside the field just changed. */
  private commitGroup(fields: readonly NumberField[], changed: NumberField, edit: (index: number, values: number[]) => void): boolean {
    const index = this.store.get().selected;
    if (index === null) return false;
    const values = readGroup(fields);
    if (!values) return false;
    try {
      edit(index, values);
    } catch (error) {
      changed.setError(refusal(error));
      return false;
    }
    for (const field of fields) field.accept();
    // Text typed into the other orientation modes described the old orientation: drop it.
    const { eulerFields, axisFields, quatFields } = this.detail;
    const modes = [eulerFields, axisFields, quatFields];
    if (modes.includes(fields as NumberField[])) {
      for (const group of modes) if (group !== fields) for (const field of group) field.revert();
    }
    this.detail.render(this.store.get().scene, index, false, this.store.get().session);
    return true;
  }

  /** Says how the stored rotation is shown when it differs from what was typed. */
  private axisNotice(entered: readonly number[]): string {
    const { scene, selected } = this.store.get();
    const key = selected === null ? undefined : scene.keyframes[selected];
    if (!key) return '';
    const { axis, angle } = toAxisAngle(key.q);
    const shown = [axis.x, axis.y, axis.z, (angle * 180) / Math.PI].map((v) => fieldNumber(v, DIGITS.axis));
    const typed = entered.map((v) => fieldNumber(v, DIGITS.axis));
    return shown.every((s, i) => s === typed[i]) ? '' : t('editor.axisShown');
  }

  // ---- list and actions --------------------------------------------------------------------

  private selectKey(index: number): void {
    const key = this.store.get().scene.keyframes[index];
    if (!key) return;
    this.commands.select(index);
    this.commands.seek(key.time);
  }

  private runAction(action: () => void): void {
    try {
      action();
      this.actionError = '';
    } catch (error) {
      this.actionError = refusal(error);
      const { scene, selected } = this.store.get();
      this.actionErrorIn = { scene, selected };
    }
    this.renderActions(this.store.get());
  }

  private deleteSelected(): void {
    this.runAction(() => {
      const { selected } = this.store.get();
      if (selected === null) throw new RangeError(t('editor.selectFirst'));
      this.commands.deleteKeyframe(selected);
      this.selectKey(Math.min(selected, this.store.get().scene.keyframes.length - 1));
    });
  }

  // ---- rendering ---------------------------------------------------------------------------

  private renderList(state: AppState): void {
    const { scene, selected } = state;
    const order = scene.order;
    this.caption.textContent = t('editor.caption', { count: scene.keyframes.length, min: MIN_KEYS, max: MAX_KEYS, order: t('order.caption', { frame: scene.frame, order }) });
    this.columns.replaceChildren(
      span('ke-k', t('editor.key')),
      span('ke-t', t('editor.time')),
      ...ANGLE_NAMES.map((name, i) => {
        const head = span('ke-a', '');
        head.append(span('ke-greek', name), ' ', span(axisClass(order[i]!), order[i]!));
        return head;
      }),
    );
    const held = isWithheld(state.session, 'euler-angles');
    this.list.replaceChildren(...scene.keyframes.map((key, i) => this.keyOption(scene, key, i, i === selected, held)));
    if (selected === null) this.list.removeAttribute('aria-activedescendant');
    else this.list.setAttribute('aria-activedescendant', `ke-key-${selected}`);
  }

  private keyOption(scene: Scene, key: Keyframe, i: number, selected: boolean, held: boolean): HTMLLIElement {
    const option = el('li', 'ke-row ke-option');
    option.id = `ke-key-${i}`;
    option.dataset.index = String(i);
    option.setAttribute('role', 'option');
    option.setAttribute('aria-selected', String(selected));
    const locked = keyIsLocked(scene, key);
    const angles = key.euler.map((v) => (held && key.derived ? '?' : fieldNumber(v, 1, false)));
    option.setAttribute(
      'aria-label',
      t('editor.option', { n: i + 1, time: fieldNumber(key.time, 2, false), angles: angles.map((v, j) => `${ANGLE_NAMES[j]} ${v}°`).join(`${listSeparator()} `), locked: locked ? 'yes' : 'no' }),
    );
    option.append(span('ke-k', `K${i + 1}`), span('ke-t', fieldNumber(key.time, 2, false)), ...angles.map((v) => span('ke-a', v)));
    if (locked) {
      const badge = span('ke-badge', t('editor.badge'));
      badge.title = t('editor.badgeTitle');
      option.append(badge);
    }
    return option;
  }

  private renderActions(state: AppState): void {
    const count = state.scene.keyframes.length;
    this.addTime.textContent = `(${fmtSeconds(state.time)})`;
    const addBlocked = count >= MAX_KEYS;
    this.addButton.setAttribute('aria-disabled', String(addBlocked));
    const deleteReason =
      count <= MIN_KEYS ? t('editor.cannotDelete', { min: MIN_KEYS }) : state.selected === null ? t('editor.selectToDelete') : '';
    this.deleteButton.setAttribute('aria-disabled', String(deleteReason !== ''));
    this.deleteButton.textContent = state.selected === null ? t('editor.deleteKey') : t('editor.deleteK', { n: state.selected + 1 });
    const reasons = [addBlocked ? t('editor.tooMany', { max: MAX_KEYS }) : '', count <= MIN_KEYS ? deleteReason : ''].filter(Boolean);
    this.actionNote.classList.toggle('field-error', this.actionError !== '');
    this.actionNote.textContent = this.actionError || reasons.join(' ');
  }

  private render(state: AppState): void {
    const sceneChanged = state.scene !== this.shownScene || state.session !== this.shownSession;
    const countChanged = !this.shownScene || this.shownScene.keyframes.length !== state.scene.keyframes.length;
    const selectionChanged = state.selected !== this.shownSelected || countChanged;
    if (sceneChanged || selectionChanged) {
      const refusedHere = this.actionErrorIn?.scene === state.scene && this.actionErrorIn.selected === state.selected;
      if (!refusedHere) this.actionError = '';
      this.renderList(state);
      this.detail.render(state.scene, state.selected, selectionChanged, state.session);
    }
    this.renderActions(state);
    this.shownScene = state.scene;
    this.shownSession = state.session;
    this.shownSelected = state.selected;
  }
}

/** Builds the editor into `panel`; returns what takes it down again. */
export function mountKeyframeEditor(panel: HTMLElement, store: Store, commands: Commands): () => void {
  const editor = new KeyframeEditor(panel, store, commands);
  return () => editor.unmount();
}
