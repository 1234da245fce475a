// Turning the rig's rings from the keyboard: each line of the rig's legend (one per angle) is
// a focusable slider; the arrow keys turn its ring 1°, Shift with an arrow 15° (PageUp and
// PageDown too), and Home/End take the middle angle to its ends. Like a ring drag, the change
// goes through ViewIntents.setRigAngle on the key the rig edits, and a held key is one
// gesture (one undo step).
import { setAttr } from '../../dom/el';
import { WITHHELD_TEXT } from '../../model/lessonSession';
import { angleRange } from '../../model/angleRange';
import { rigState, ringOfAngle, type RigState } from '../../model/rigState';
import type { GestureId } from '../../model/store';
import { fmt } from '../../text/format';
import { ringSliderName, RING_KEYS_HINT } from '../../text/viewText';
import type { StateSource, ViewIntents } from '../intents';

export const RING_STEP_DEG = 1;
export const RING_BIG_STEP_DEG = 15;

/** The change a key asks for: a step in degrees, an end of the range, or null for other keys. */
export function ringKeyStep(key: string, shift: boolean): number | 'min' | 'max' | null {
  const step = shift ? RING_BIG_STEP_DEG : RING_STEP_DEG;
  switch (key) {
    case 'ArrowRight':
    case 'ArrowUp':
      return step;
    case 'ArrowLeft':
    case 'ArrowDown':
      return -step;
    case 'PageUp':
      return RING_BIG_STEP_DEG;
    case 'PageDown':
      return -RING_BIG_STEP_DEG;
    case 'Home':
      return 'min';
    case 'End':
      return 'max';
    default:
      return null;
  }
}

export class RingKeys {
  private gesture: GestureId | null = null;

  constructor(
    private readonly sliders: readonly HTMLElement[],
    /** A hidden element that holds the keys' hint; the sliders are described by it. */
    hint: HTMLElement,
    private readonly state: StateSource,
    private readonly intents: ViewIntents,
    /** False while something else (the lost-axis animation) owns the rig. */
    private readonly enabled: () => boolean,
    /** Draws the frame asked for at once (RenderHost.drawNow): a key is handled as it comes, so its picture is drawn within the wait for the next frame. */
    private readonly drawNow: () => void = () => undefined,
  ) {
    hint.id ||= 'rig-keys-hint';
    hint.textContent = RING_KEYS_HINT;
    sliders.forEach((slider, angle) => {
      slider.tabIndex = 0;
      slider.setAttribute('role', 'slider');
      slider.setAttribute('aria-describedby', hint.id);
      slider.addEventListener('keydown', (event) => this.onKey(event, angle as 0 | 1 | 2));
      slider.addEventListener('keyup', () => this.end());
      slider.addEventListener('blur', () => this.end());
    });
  }

  /** Keeps each slider's name, range and value in step with the rig drawn. */
  show(rig: RigState, held = false): void {
    this.sliders.forEach((slider, i) => {
      const angle = i as 0 | 1 | 2;
      const range = angleRange(rig.order, angle);
      // Written only when changed: a drag or a held key shows a new rig every frame.
      setAttr(slider, 'aria-label', ringSliderName(rig, ringOfAngle(rig.rings, angle)));
      setAttr(slider, 'aria-valuemin', String(range.min));
      setAttr(slider, 'aria-valuemax', String(range.max));
      // A plain decimal: a value such as 1.2e-14 (rounding near zero) is not a valid aria-valuenow.
      setAttr(slider, 'aria-valuenow', String(Number(rig.angles[angle].toFixed(6))));
      // A lesson's open question may ask for these angles: then the slider does not say them.
      setAttr(slider, 'aria-valuetext', held ? WITHHELD_TEXT : `${fmt(rig.angles[angle], 1)}°`);
    });
  }

  private onKey(event: KeyboardEvent, angle: 0 | 1 | 2): void {
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    const step = ringKeyStep(event.key, event.shiftKey);
    if (step === null || !this.enabled()) return;
    const range = angleRange(this.state.get().scene.order, angle);
    if (typeof step === 'string' && range.mode === 'wrap') return;
    event.preventDefault();
    if (!event.repeat || this.gesture === null) {
      this.end();
      // The turn starts from the edited key's own pose, as a drag does.
      this.intents.focusRigKey();
      this.gesture = this.intents.beginGesture();
    }
    const { scene, time } = this.state.get();
    const current = rigState(scene, time).angles[angle];
    this.intents.setRigAngle(angle, step === 'min' ? range.min : step === 'max' ? range.max : current + step);
    this.drawNow();
  }

  private end(): void {
    if (this.gesture !== null) this.intents.endGesture(this.gesture);
    this.gesture = null;
  }
}
