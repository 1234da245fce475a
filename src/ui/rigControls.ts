// The rig panel: Euler order and frame, the three angle controls (slider + typed degrees),
// the lock gauge, the lock message and the "try to turn about the lost axis" action.
// Changes go through commands only (ui/rigEditing.ts picks the keyframe being edited).
import './rig.css';
import { EULER_ORDERS, isProperEuler, type EulerFrame, type EulerOrder } from '../math';
import { keyIsLocked, type Commands } from '../model/commands';
import { LOST_AXIS_TURN_DEG, turnPath } from '../model/lockGauge';
import { ANGLE_NAMES, AXIS_NAMES, RING_NAMES } from '../model/rigRings';
import { ringOfAngle, rigState, type RigState } from '../model/rigState';
import { el } from '../dom/el';
import { fmt } from '../text/format';
import { combinationText, formatSpan, lockedRingsText, lockMessage, ringRoles, singularText } from '../text/rigText';
import { DEG, type Degrees3 } from '../model/scene';
import type { AppState, Store } from '../model/store';
import { AXIS_CSS } from '../theme';
import { angleRange, fitAngle, parseDegrees } from './rigAngleInput';
import { mountReadouts } from './readouts';
import { newRigGesture, rigEditTarget, rigOnTarget, setRigAngle } from './rigEditing';

/** Steps of the "turn about the lost axis" path: enough for a smooth 1.6 s animation. */
const TURN_STEPS = 60;
const KEY_STEP_DEG = 1;
const PAGE_STEP_DEG = 15;

export interface RigControlsOptions {
  /** Plays a body turn (degree triples, start first) on the 3D rig; absent without WebGL. */
  playTurn?: (path: readonly Degrees3[]) => void;
}

interface AngleControl {
  readonly row: HTMLElement;
  readonly caption: HTMLLabelElement;
  /** Which rotation the angle's ring performs, in words. */
  readonly role: HTMLElement;
  readonly slider: HTMLInputElement;
  readonly field: HTMLInputElement;
  readonly error: HTMLElement;
  readonly note: HTMLElement;
  shown: number;
  /** The student has typed into the field since it last showed the store's value. */
  dirty: boolean;
}

export function mountRigControls(panel: HTMLElement, store: Store, commands: Commands, options: RigControlsOptions = {}): void {
  const root = el('section', 'rig-panel');
  root.setAttribute('aria-labelledby', 'rig-panel-title');
  const title = el('h2', 'panel-title', 'Gimbal rig');
  title.id = 'rig-panel-title';

  // Order and frame.
  const orderRow = el('div', 'rig-order-row');
  const orderLabel = el('label', 'rig-select');
  orderLabel.append('Euler order ');
  const orderSelect = el('select');
  orderSelect.id = 'rig-order';
  for (const [group, proper] of [['Tait–Bryan (lock at b = ±90°)', false], ['Proper Euler (lock at b = 0° or 180°)', true]] as const) {
    const optgroup = el('optgroup');
    optgroup.label = group;
    for (const order of EULER_ORDERS.filter((o) => isProperEuler(o) === proper)) {
      const option = el('option', undefined, order);
      option.value = order;
      optgroup.append(option);
    }
    orderSelect.append(optgroup);
  }
  orderLabel.append(orderSelect);
  const frameLabel = el('label', 'rig-select');
  frameLabel.append('Frame ');
  const frameSelect = el('select');
  frameSelect.id = 'rig-frame';
  for (const frame of ['intrinsic', 'extrinsic'] as const) {
    const option = el('option', undefined, frame === 'intrinsic' ? 'intrinsic (moved axes)' : 'extrinsic (world axes)');
    option.value = frame;
    frameSelect.append(option);
  }
  frameLabel.append(frameSelect);
  orderRow.append(orderLabel, frameLabel);
  const formula = el('p', 'rig-formula');
  const orderNotice = el('p', 'field-notice rig-order-notice');
  orderNotice.id = 'rig-order-notice';
  orderSelect.setAttribute('aria-describedby', orderNotice.id);
  frameSelect.setAttribute('aria-describedby', orderNotice.id);

  // The three angles.
  const editing = el('p', 'rig-editing');
  editing.id = 'rig-editing';
  const angles = el('fieldset', 'rig-angles');
  const legend = el('legend', undefined, 'Angles, in degrees');
  angles.append(legend);
  const controls: AngleControl[] = ([0, 1, 2] as const).map((i) => makeAngleControl(i));
  for (const control of controls) angles.append(control.row);

  // Lock gauge and lock message.
  const lockBox = el('div', 'rig-lock');
  const gaugeLabel = el('label', 'rig-gauge-label', 'How well the rings still reach every direction');
  const meter = el('meter', 'rig-gauge');
  meter.id = 'rig-gauge';
  gaugeLabel.htmlFor = meter.id;
  meter.min = 0;
  meter.max = 1;
  meter.low = 0.15;
  meter.high = 0.5;
  meter.optimum = 1;
  const gaugeValue = el('span', 'rig-gauge-value');
  const gaugeRow = el('div', 'rig-gauge-row');
  gaugeRow.append(meter, gaugeValue);
  const gaugeNote = el('p', 'rig-gauge-note');
  const message = el('p', 'rig-lock-message');
  message.setAttribute('role', 'status');
  const lockedRings = el('p', 'rig-locked-rings');
  const turnButton = el('button', 'rig-turn', 'Try to turn about the lost axis');
  turnButton.type = 'button';
  const turnResult = el('p', 'rig-turn-result');
  turnResult.setAttribute('aria-live', 'polite');
  turnButton.setAttribute('aria-describedby', 'rig-turn-hint');
  const turnHint = el('p', 'field-notice', `Turns the body ${LOST_AXIS_TURN_DEG}° about the white arrow, the direction no single ring turns it about well, and shows what the rings must do.`);
  turnHint.id = 'rig-turn-hint';
  lockBox.append(gaugeLabel, gaugeRow, gaugeNote, message, lockedRings, turnButton, turnHint, turnResult);

  root.append(title, orderRow, formula, orderNotice, editing, angles, lockBox);
  panel.append(root);
  // The rig's pose in the other notations, beside the rig.
  const readouts = el('div', 'rig-readouts');
  root.append(readouts);
  mountReadouts(readouts, store, { slots: [0], idPrefix: 'rig-readout', title: 'The rig\'s pose in other notations' });

  function makeAngleControl(i: 0 | 1 | 2): AngleControl {
    const row = el('div', 'rig-angle');
    const slider = el('input');
    slider.type = 'range';
    slider.step = 'any';
    slider.id = `rig-angle-${ANGLE_NAMES[i]}`;
    const caption = el('label', 'rig-angle-caption');
    caption.htmlFor = slider.id;
    const field = el('input', 'rig-angle-field');
    field.type = 'text';
    field.inputMode = 'decimal';
    field.autocomplete = 'off';
    field.spellcheck = false;
    field.id = `rig-angle-${ANGLE_NAMES[i]}-deg`;
    const unit = el('span', 'rig-unit', '°');
    unit.setAttribute('aria-hidden', 'true');
    const error = el('p', 'field-error');
    error.id = `${field.id}-error`;
    const note = el('p', 'field-notice');
    note.id = `${field.id}-note`;
    field.setAttribute('aria-describedby', `${error.id} ${note.id} rig-editing`);
    slider.setAttribute('aria-describedby', 'rig-editing');
    const role = el('p', 'rig-role');
    const inputs = el('div', 'rig-angle-inputs');
    inputs.append(slider, field, unit);
    row.append(caption, role, inputs, error, note);
    const control: AngleControl = { row, caption, role, slider, field, error, note, shown: NaN, dirty: false };

    let sliderGesture: string | null = null;
    let keyGesture = newRigGesture();
    slider.addEventListener('pointerdown', () => (sliderGesture = newRigGesture()));
    slider.addEventListener('input', () => {
      sliderGesture ??= newRigGesture();
      commit(i, Number(slider.value), sliderGesture);
    });
    slider.addEventListener('change', () => (sliderGesture = null));
    const stepKeys = (event: KeyboardEvent, allowHomeEnd: boolean): number | 'min' | 'max' | null => {
      switch (event.key) {
        case 'ArrowUp':
        case 'ArrowRight':
          return event.target === field && event.key === 'ArrowRight' ? null : KEY_STEP_DEG;
        case 'ArrowDown':
        case 'ArrowLeft':
          return event.target === field && event.key === 'ArrowLeft' ? null : -KEY_STEP_DEG;
        case 'PageUp':
          return PAGE_STEP_DEG;
        case 'PageDown':
          return -PAGE_STEP_DEG;
        case 'Home':
          return allowHomeEnd ? 'min' : null;
        case 'End':
          return allowHomeEnd ? 'max' : null;
        default:
          return null;
      }
    };
    const onStepKey = (event: KeyboardEvent, allowHomeEnd: boolean) => {
      const step = stepKeys(event, allowHomeEnd);
      if (step === null) return;
      event.preventDefault();
      if (!event.repeat) keyGesture = newRigGesture();
      const range = angleRange(store.get().scene.order, i);
      const current = rigState(store.get().scene, store.get().time).angles[i];
      const target = step === 'min' ? range.min : step === 'max' ? range.max : current + step;
      // Stepping past the middle angle's end stops there; the outer angles wrap around.
      control.dirty = false;
      control.shown = NaN;
      clearError();
      commit(i, target, keyGesture);
    };
    slider.addEventListener('keydown', (event) => onStepKey(event, true));
    field.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') {
        event.preventDefault();
        commitField();
      } else if (event.key === 'Escape') {
        control.dirty = false;
        control.shown = NaN;
        clearError();
        render(store.get(), true);
      } else {
        onStepKey(event, false);
      }
    });
    field.addEventListener('input', () => (control.dirty = true));
    // Enter commits from keydown; a change event (blur) commits only what was typed since.
    field.addEventListener('change', () => {
      if (control.dirty) commitField();
    });

    function clearError(): void {
      error.textContent = '';
      field.removeAttribute('aria-invalid');
    }

    function commitField(): void {
      const parsed = parseDegrees(field.value);
      if (!parsed.ok) {
        error.textContent = parsed.error;
        field.setAttribute('aria-invalid', 'true');
        return;
      }
      clearError();
      const range = angleRange(store.get().scene.order, i);
      const fitted = fitAngle(parsed.value, range);
      note.textContent = fitted.note ?? '';
      if (commit(i, fitted.value, newRigGesture())) {
        // The field shows what was stored, also when that equals what it showed before.
        control.dirty = false;
        control.shown = NaN;
        render(store.get(), true);
      }
    }
    return control;
  }

  /** Applies one angle to the edited keyframe; false (with the message shown) if refused. */
  function commit(i: 0 | 1 | 2, degrees: number, mergeKey: string): boolean {
    const control = controls[i]!;
    const fitted = fitAngle(degrees, angleRange(store.get().scene.order, i)).value;
    try {
      setRigAngle(store, commands, i, fitted, mergeKey);
      return true;
    } catch (problem) {
      control.error.textContent = problem instanceof Error ? problem.message : String(problem);
      control.field.setAttribute('aria-invalid', 'true');
      return false;
    }
  }

  orderSelect.addEventListener('change', () => changeOrder(orderSelect.value as EulerOrder, frameSelect.value as EulerFrame));
  frameSelect.addEventListener('change', () => changeOrder(orderSelect.value as EulerOrder, frameSelect.value as EulerFrame));

  function changeOrder(order: EulerOrder, frame: EulerFrame): void {
    const before = store.get();
    const rigBefore = rigState(before.scene, before.time);
    try {
      commands.setOrder(order, frame);
    } catch (problem) {
      orderNotice.textContent = problem instanceof Error ? problem.message : String(problem);
      return;
    }
    const after = store.get();
    const rigAfter = rigState(after.scene, after.time);
    const crossed: string[] = [];
    after.scene.keyframes.forEach((key, index) => {
      const was = before.scene.keyframes[index];
      const now = keyIsLocked(after.scene, key);
      if (was && now !== keyIsLocked(before.scene, was)) {
        crossed.push(now ? `keyframe ${index + 1} is at gimbal lock in this order (its third angle is set to 0)` : `keyframe ${index + 1} is no longer at gimbal lock`);
      }
    });
    if (rigAfter.locked !== rigBefore.locked) {
      crossed.unshift(rigAfter.locked
        ? `the rig is now locked: only ${combinationText(rigAfter.measure.combination)} is determined`
        : 'the rig is out of gimbal lock: all three angles are determined again');
    }
    const text = `Same orientations, angles recomputed for ${frame} ${order}.` + (crossed.length ? ` This crosses a lock: ${crossed.join('; ')}.` : '');
    orderNotice.textContent = text;
    if (crossed.length) commands.notify(text);
  }

  turnButton.addEventListener('click', () => {
    const { scene, time } = store.get();
    const rig = rigState(scene, time);
    const start = [rig.angles[0] * DEG, rig.angles[1] * DEG, rig.angles[2] * DEG] as const;
    const turnRad = LOST_AXIS_TURN_DEG * DEG;
    const path = turnPath(start, scene.order, scene.frame, rig.measure.weakAxis, turnRad, TURN_STEPS);
    const degrees = path.map((p) => [p[0] / DEG, p[1] / DEG, p[2] / DEG] as const);
    const first = degrees[0]!;
    const last = degrees[degrees.length - 1]!;
    let fastest = 0;
    for (let k = 1; k < degrees.length; k++) {
      for (const i of [0, 1, 2] as const) fastest = Math.max(fastest, Math.abs(degrees[k]![i] - degrees[k - 1]![i]));
    }
    const ratio = fastest / (LOST_AXIS_TURN_DEG / TURN_STEPS);
    const swings = ([0, 1, 2] as const).map((i) => {
      const change = last[i] - first[i];
      return `${ANGLE_NAMES[i]} ${change >= 0.05 ? '+' : ''}${fmt(change, 1)}°`;
    });
    turnResult.textContent =
      `Turning the body ${LOST_AXIS_TURN_DEG}° about the ${rig.locked ? 'lost axis' : 'weakest direction'} moved the angles by ${swings.join(', ')}. ` +
      `At the fastest moment a ring turned ${ratio < 10 ? ratio.toFixed(1) : Math.round(ratio)} times as fast as the body` +
      (ratio > 20 ? ': the Euler rates blow up, the rings jump.' : '.');
    options.playTurn?.(degrees);
  });

  let lastScene: AppState['scene'] | null = null;
  let lastTime = NaN;
  let lastSelected: number | null | undefined;

  function render(state: AppState, force = false): void {
    if (!force && state.scene === lastScene && state.time === lastTime && state.selected === lastSelected) return;
    const orderChanged = lastScene === null || state.scene.order !== lastScene.order || state.scene.frame !== lastScene.frame;
    lastScene = state.scene;
    lastTime = state.time;
    lastSelected = state.selected;
    const rig = rigState(state.scene, state.time);
    const { order, frame } = state.scene;
    if (orderChanged || force) renderOrder(rig);
    renderEditing(state);
    renderAngles(rig);
    renderLock(rig);
    orderSelect.value = order;
    frameSelect.value = frame;
  }

  function renderOrder(rig: RigState): void {
    const roles = ringRoles(rig.order, rig.frame);
    formula.textContent = roles.formula;
    controls.forEach((control, i) => {
      const ringIndex = ringOfAngle(rig.rings, i as 0 | 1 | 2);
      const ring = rig.rings[ringIndex];
      const axis = AXIS_NAMES[ring.axis];
      control.caption.textContent = `${ANGLE_NAMES[i]} about ${axis} (${RING_NAMES[ringIndex]} ring)`;
      control.field.setAttribute('aria-label', `${ANGLE_NAMES[i]} about ${axis} (${RING_NAMES[ringIndex]} ring), degrees`);
      control.row.style.setProperty('--ring-color', `var(--axis-${axis}, ${AXIS_CSS[axis]})`);
      const range = angleRange(rig.order, i as 0 | 1 | 2);
      control.slider.min = String(range.min);
      control.slider.max = String(range.max);
      control.role.textContent = roles.rings[ringIndex] + (i === 1 ? ` Lock at ${singularText(rig.order)}.` : '');
    });
  }

  function renderEditing(state: AppState): void {
    const index = rigEditTarget(state);
    const why = state.selected !== null
      ? 'the selected one'
      : rigOnTarget(state) ? 'the one at the playhead' : 'the one nearest the playhead; changing an angle moves the playhead onto it';
    editing.textContent = `Editing keyframe ${index + 1} (${why}).`;
  }

  function renderAngles(rig: RigState): void {
    controls.forEach((control, i) => {
      const value = rig.angles[i]!;
      const lit = rig.locked && ringOfAngle(rig.rings, i as 0 | 1 | 2) !== 1;
      control.row.classList.toggle('is-locked', lit);
      if (value === control.shown) return;
      control.shown = value;
      control.slider.value = String(value);
      control.slider.setAttribute('aria-valuetext', `${fmt(value, 1)} degrees`);
      if (!control.dirty) control.field.value = String(Number(value.toFixed(2)));
    });
  }

  function renderLock(rig: RigState): void {
    const m = rig.measure;
    meter.value = m.span;
    gaugeValue.textContent = formatSpan(m.span);
    meter.setAttribute('aria-valuetext', `${formatSpan(m.span)}${rig.locked ? ', gimbal locked' : ''}`);
    gaugeNote.textContent = rig.locked
      ? 'No speed of the rings turns the body about the lost axis.'
      : `To turn the body at 1°/s about its weakest direction, the rings must turn at ${m.rateGain < 10 ? m.rateGain.toFixed(1) : Math.round(m.rateGain)}°/s.`;
    const text = lockMessage(rig);
    message.textContent = text ?? '';
    lockedRings.hidden = !rig.locked;
    lockedRings.textContent = rig.locked ? lockedRingsText(rig) : '';
    lockBox.classList.toggle('is-locked', rig.locked);
  }

  render(store.get(), true);
  store.subscribe((state) => render(state));
}
