// The rig panel: Euler order and frame, the three angle controls (slider + typed degrees),
// the lock gauge, the lock message and the "try to turn about the lost axis" action.
// Changes go through commands only (commands.setRigAngle picks the keyframe being edited).
import './rig.css';
import { t } from '../i18n';
import { EULER_ORDERS, isProperEuler, type EulerFrame, type EulerOrder } from '../math';
import type { Commands } from '../model/commands';
import { angleRange, fitAngle } from '../model/angleRange';
import { LOST_AXIS_TURN_DEG } from '../model/lockGauge';
import { rigEditTarget, rigOnTarget } from '../model/rigEditing';
import { ANGLE_NAMES, AXIS_NAMES, RING_NAMES } from '../model/rigRings';
import { lostAxisTurn, orderChange, ringOfAngle, rigState, type RigState } from '../model/rigState';
import type { Degrees3 } from '../model/scene';
import type { AppState, GestureId, Store } from '../model/store';
import { isWithheld, rigAnglesHeld, WITHHELD_TEXT } from '../model/lessonSession';
import { el } from '../dom/el';
import { parseNumber, refusal } from '../dom/numberField';
import { fieldNumber, fmt } from '../text/format';
import { formatSpan, lockedRingsText, lockMessage, lostAxisTurnText, orderChangeText, ringRoles, singularText } from '../text/rigText';
import { axisVar } from '../theme';
import { panelFrames } from './frameScheduler';
import { mountReadouts } from './readouts';

const KEY_STEP_DEG = 1;
const PAGE_STEP_DEG = 15;

export interface RigControlsOptions {
  /** Plays a body turn (degree triples, start first) on the 3D rig; absent without WebGL. */
  playTurn?: (path: readonly Degrees3[]) => void;
}

/** A step key's meaning for an angle control: degrees to add, or the range's end. */
function stepOf(event: KeyboardEvent, inField: boolean): number | 'min' | 'max' | null {
  switch (event.key) {
    case 'ArrowUp': return KEY_STEP_DEG;
    case 'ArrowDown': return -KEY_STEP_DEG;
    // In a text field ←/→ move the caret.
    case 'ArrowRight': return inField ? null : KEY_STEP_DEG;
    case 'ArrowLeft': return inField ? null : -KEY_STEP_DEG;
    case 'PageUp': return PAGE_STEP_DEG;
    case 'PageDown': return -PAGE_STEP_DEG;
    case 'Home': return inField ? null : 'min';
    case 'End': return inField ? null : 'max';
    default: return null;
  }
}

/** One angle: caption, the ring's role, a slider and a typed field, with message and note. */
class AngleControl {
  readonly row = el('div', 'rig-angle');
  readonly caption = el('label', 'rig-angle-caption');
  readonly role = el('p', 'rig-role');
  readonly slider = el('input');
  readonly field = el('input', 'rig-angle-field');
  readonly error = el('p', 'field-error');
  readonly note = el('p', 'field-notice');
  private shown = NaN;
  private held = false;
  /** The student has typed into the field since it last showed the store's value. */
  private dirty = false;
  private gesture: GestureId | null = null;

  constructor(
    private readonly i: 0 | 1 | 2,
    private readonly store: Store,
    private readonly commands: Commands,
  ) {
    this.build();
    this.listen();
  }

  private build(): void {
    const name = ANGLE_NAMES[this.i];
    this.slider.type = 'range';
    this.slider.step = 'any';
    this.slider.id = `rig-angle-${name}`;
    this.caption.htmlFor = this.slider.id;
    this.field.type = 'text';
    this.field.inputMode = 'decimal';
    this.field.autocomplete = 'off';
    this.field.spellcheck = false;
    this.field.id = `rig-angle-${name}-deg`;
    const unit = el('span', 'rig-unit', '°');
    unit.setAttribute('aria-hidden', 'true');
    this.error.id = `${this.field.id}-error`;
    this.note.id = `${this.field.id}-note`;
    this.field.setAttribute('aria-describedby', `${this.error.id} ${this.note.id} rig-editing`);
    this.slider.setAttribute('aria-describedby', 'rig-editing');
    const inputs = el('div', 'rig-angle-inputs');
    inputs.append(this.slider, this.field, unit);
    this.row.append(this.caption, this.role, inputs, this.error, this.note);
  }

  private listen(): void {
    // A slider drag is one gesture (one undo step), from the press to the change event.
    this.slider.addEventListener('pointerdown', () => this.begin());
    this.slider.addEventListener('input', () => {
      if (this.gesture === null) this.begin();
      this.commit(Number(this.slider.value));
    });
    this.slider.addEventListener('change', () => this.end());
    // A held step key is one gesture, from its first press to its release.
    for (const target of [this.slider, this.field]) target.addEventListener('keyup', () => this.end());
    this.slider.addEventListener('keydown', (event) => this.onStepKey(event, false));
    this.field.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') {
        event.preventDefault();
        this.commitField();
      } else if (event.key === 'Escape') {
        this.reset();
        this.show(rigState(this.store.get().scene, this.store.get().time), true);
      } else {
        this.onStepKey(event, true);
      }
    });
    this.field.addEventListener('input', () => (this.dirty = true));
    // Enter commits from keydown; a change event (blur) commits only what was typed since.
    this.field.addEventListener('change', () => {
      if (this.dirty) this.commitField();
    });
  }

  private begin(): void {
    this.end();
    this.gesture = this.commands.beginGesture();
  }

  private end(): void {
    if (this.gesture !== null) this.commands.endGesture(this.gesture);
    this.gesture = null;
  }

  private onStepKey(event: KeyboardEvent, inField: boolean): void {
    const step = stepOf(event, inField);
    if (step === null) return;
    event.preventDefault();
    if (!event.repeat || this.gesture === null) this.begin();
    const { scene, time } = this.store.get();
    const range = angleRange(scene.order, this.i);
    const current = rigState(scene, time).angles[this.i];
    // Stepping past the middle angle's end stops there; the outer angles wrap around.
    this.reset();
    this.commit(step === 'min' ? range.min : step === 'max' ? range.max : current + step);
  }

  private reset(): void {
    this.dirty = false;
    this.shown = NaN;
    this.error.textContent = '';
    this.field.removeAttribute('aria-invalid');
  }

  private commitField(): void {
    const parsed = parseNumber(this.field.value, { unit: '°', empty: t('rig.enterAngle') });
    if (!parsed.ok) {
      this.error.textContent = parsed.error;
      this.field.setAttribute('aria-invalid', 'true');
      return;
    }
    // A typed angle outside its range is fitted into it (wrapped or clamped), with a note.
    const fitted = fitAngle(parsed.value, angleRange(this.store.get().scene.order, this.i));
    this.note.textContent = fitted.note ?? '';
    if (this.commit(fitted.value)) {
      // The field shows what was stored, also when that equals what it showed before.
      this.reset();
      this.show(rigState(this.store.get().scene, this.store.get().time), true);
    }
  }

  /** Applies the angle to the edited keyframe; false (with the message shown) if refused. */
  private commit(degrees: number): boolean {
    try {
      this.commands.setRigAngle(this.i, degrees);
      return true;
    } catch (problem) {
      this.error.textContent = refusal(problem);
      this.field.setAttribute('aria-invalid', 'true');
      return false;
    }
  }

  /** The caption, role and range for the order. */
  showOrder(rig: RigState, roles: ReturnType<typeof ringRoles>): void {
    const ringIndex = ringOfAngle(rig.rings, this.i);
    const axis = AXIS_NAMES[rig.rings[ringIndex].axis];
    const name = t('rig.ringCaption', { angle: ANGLE_NAMES[this.i], axis, ring: String(ringIndex) });
    this.caption.textContent = name;
    this.field.setAttribute('aria-label', t('rig.fieldLabel', { name }));
    this.row.style.setProperty('--ring-color', axisVar(axis));
    const range = angleRange(rig.order, this.i);
    this.slider.min = String(range.min);
    this.slider.max = String(range.max);
    this.role.textContent = roles.rings[ringIndex] + (this.i === 1 ? ` ${t('rig.lockAt', { singular: singularText(rig.order) })}` : '');
  }

  /** `held`: a lesson's open question asks for this value; the field and slider do not say it. */
  show(rig: RigState, force = false, held = false): void {
    const value = rig.angles[this.i];
    this.row.classList.toggle('is-locked', rig.locked && ringOfAngle(rig.rings, this.i) !== 1);
    if (value === this.shown && held === this.held && !force) return;
    this.shown = value;
    this.held = held;
    this.slider.value = String(value);
    this.slider.setAttribute('aria-valuetext', held ? WITHHELD_TEXT : t('rig.degrees', { value: fmt(value, 1) }));
    this.field.placeholder = held ? WITHHELD_TEXT : '';
    if (!this.dirty) this.field.value = held ? '' : fieldNumber(value, 2);
  }
}

/** Order and frame: two selects, the formula, and what a change did to the lock. */
class OrderPicker {
  readonly row = el('div', 'rig-order-row');
  readonly formula = el('p', 'rig-formula');
  readonly notice = el('p', 'field-notice rig-order-notice');
  private readonly order = el('select');
  private readonly frame = el('select');

  constructor(private readonly store: Store, private readonly commands: Commands) {
    const orderLabel = el('label', 'rig-select');
    orderLabel.append(`${t('rig.order')} `, this.order);
    this.order.id = 'rig-order';
    for (const [group, proper] of [[t('rig.taitBryan'), false], [t('rig.properEuler'), true]] as const) {
      const optgroup = el('optgroup');
      optgroup.label = group;
      for (const order of EULER_ORDERS.filter((o) => isProperEuler(o) === proper)) {
        const option = el('option', undefined, order);
        option.value = order;
        optgroup.append(option);
      }
      this.order.append(optgroup);
    }
    const frameLabel = el('label', 'rig-select');
    frameLabel.append(`${t('rig.frame')} `, this.frame);
    this.frame.id = 'rig-frame';
    for (const frame of ['intrinsic', 'extrinsic'] as const) {
      const option = el('option', undefined, t('rig.frameOption', { frame }));
      option.value = frame;
      this.frame.append(option);
    }
    this.row.append(orderLabel, frameLabel);
    this.notice.id = 'rig-order-notice';
    for (const select of [this.order, this.frame]) {
      select.setAttribute('aria-describedby', this.notice.id);
      select.addEventListener('change', () => this.change(this.order.value as EulerOrder, this.frame.value as EulerFrame));
    }
  }

  private change(order: EulerOrder, frame: EulerFrame): void {
    const before = this.store.get();
    try {
      this.commands.setOrder(order, frame);
    } catch (problem) {
      this.notice.textContent = refusal(problem);
      return;
    }
    const after = this.store.get();
    const { text, crossesLock } = orderChangeText(frame, order, orderChange(before, after), isWithheld(after.session, 'lock-combination'));
    this.notice.textContent = text;
    if (crossesLock) this.commands.notify(text);
  }

  show(state: AppState): void {
    this.order.value = state.scene.order;
    this.frame.value = state.scene.frame;
  }
}

/** The lock gauge, the lock message, and "try to turn about the lost axis". */
class LockBox {
  readonly element = el('div', 'rig-lock');
  private readonly meter = el('meter', 'rig-gauge');
  private readonly gaugeValue = el('span', 'rig-gauge-value');
  private readonly gaugeNote = el('p', 'rig-gauge-note');
  private readonly message = el('p', 'rig-lock-message');
  private readonly lockedRings = el('p', 'rig-locked-rings');
  private readonly turnResult = el('p', 'rig-turn-result');

  constructor(private readonly store: Store, private readonly options: RigControlsOptions) {
    const gaugeLabel = el('label', 'rig-gauge-label', t('rig.gaugeLabel'));
    this.meter.id = 'rig-gauge';
    gaugeLabel.htmlFor = this.meter.id;
    Object.assign(this.meter, { min: 0, max: 1, low: 0.15, high: 0.5, optimum: 1 });
    const gaugeRow = el('div', 'rig-gauge-row');
    gaugeRow.append(this.meter, this.gaugeValue);
    this.message.setAttribute('role', 'status');
    const turnButton = el('button', 'rig-turn', t('rig.turn'));
    turnButton.type = 'button';
    turnButton.setAttribute('aria-describedby', 'rig-turn-hint');
    this.turnResult.setAttribute('aria-live', 'polite');
    const turnHint = el(
      'p', 'field-notice',
      t('rig.turnTitle', { degrees: LOST_AXIS_TURN_DEG }),
    );
    turnHint.id = 'rig-turn-hint';
    turnButton.addEventListener('click', () => this.turn());
    this.element.append(gaugeLabel, gaugeRow, this.gaugeNote, this.message, this.lockedRings, turnButton, turnHint, this.turnResult);
  }

  private turn(): void {
    const { scene, time } = this.store.get();
    const rig = rigState(scene, time);
    const turn = lostAxisTurn(rig);
    this.turnResult.textContent = lostAxisTurnText(turn, rig.locked);
    this.options.playTurn?.(turn.path);
  }

  show(rig: RigState, held = false): void {
    const m = rig.measure;
    this.meter.value = m.span;
    this.gaugeValue.textContent = formatSpan(m.span);
    this.meter.setAttribute('aria-valuetext', rig.locked ? t('rig.meterLocked', { span: formatSpan(m.span) }) : formatSpan(m.span));
    this.gaugeNote.textContent = rig.locked
      ? t('rig.noSpeed')
      : t('rig.rate', { rate: m.rateGain < 10 ? fmt(m.rateGain, 1) : String(Math.round(m.rateGain)) });
    this.message.textContent = lockMessage(rig, held) ?? '';
    this.lockedRings.hidden = !rig.locked;
    this.lockedRings.textContent = rig.locked ? lockedRingsText(rig) : '';
    this.element.classList.toggle('is-locked', rig.locked);
  }
}

/** Builds the rig's controls into `panel`; returns what takes them down again. */
export function mountRigControls(panel: HTMLElement, store: Store, commands: Commands, options: RigControlsOptions = {}): () => void {
  const root = el('section', 'rig-panel');
  root.setAttribute('aria-labelledby', 'rig-panel-title');
  const title = el('h2', 'panel-title', t('view.rig.title'));
  title.id = 'rig-panel-title';
  const picker = new OrderPicker(store, commands);
  const editing = el('p', 'rig-editing');
  editing.id = 'rig-editing';
  const angles = el('fieldset', 'rig-angles');
  angles.append(el('legend', undefined, t('rig.anglesLegend')));
  const controls = ([0, 1, 2] as const).map((i) => new AngleControl(i, store, commands));
  for (const control of controls) angles.append(control.row);
  const lock = new LockBox(store, options);
  // The rig's pose in the other notations, beside the rig.
  const readouts = el('div', 'rig-readouts');
  root.append(title, picker.row, picker.formula, picker.notice, editing, angles, lock.element, readouts);
  panel.append(root);
  const unmountReadouts = mountReadouts(readouts, store, { slots: [0], idPrefix: 'rig-readout', title: t('rig.otherNotations') });

  let last: { scene: AppState['scene']; time: number; selected: number | null; held: boolean } | null = null;
  const render = (state: AppState) => {
    const held = isWithheld(state.session, 'lock-combination') || isWithheld(state.session, 'euler-angles');
    if (last && state.scene === last.scene && state.time === last.time && state.selected === last.selected && held === last.held) return;
    const orderChanged = !last || state.scene.order !== last.scene.order || state.scene.frame !== last.scene.frame;
    last = { scene: state.scene, time: state.time, selected: state.selected, held };
    const rig = rigState(state.scene, state.time);
    if (orderChanged) {
      const roles = ringRoles(rig.order, rig.frame);
      picker.formula.textContent = roles.formula;
      for (const control of controls) control.showOrder(rig, roles);
    }
    const why = state.selected !== null
      ? 'selected'
      : rigOnTarget(state) ? 'playhead' : 'nearest';
    editing.textContent = t('rig.editing', { n: rigEditTarget(state) + 1, why });
    const anglesHeld = rigAnglesHeld(state.session, state.scene, rig.locked, state.time);
    for (const control of controls) control.show(rig, false, anglesHeld);
    lock.show(rig, isWithheld(state.session, 'lock-combination'));
    picker.show(state);
  };
  const unschedule = panelFrames(store).add(root, (state) => render(state));
  return () => {
    unschedule();
    unmountReadouts();
    root.remove();
  };
}
