// Which keyframe the rig edits, and the one way rig edits (sliders, fields, ring drags) reach
// the store. The rig edits the selected keyframe; with none selected, the keyframe nearest the
// playhead. Before the first change the playhead moves onto that key (and it becomes the
// selection), so the pose the student is editing is the pose the rig shows.
import type { Commands } from '../model/commands';
import { gimbalAt } from '../model/sampling';
import type { AppState, Store } from '../model/store';

export function rigEditTarget(state: AppState): number {
  if (state.selected !== null) return state.selected;
  const keys = state.scene.keyframes;
  let best = 0;
  for (let i = 1; i < keys.length; i++) {
    if (Math.abs(keys[i]!.time - state.time) < Math.abs(keys[best]!.time - state.time)) best = i;
  }
  return best;
}

/** True when the rig shows the target key's own pose (the playhead is on it). */
export function rigOnTarget(state: AppState): boolean {
  return state.scene.keyframes[rigEditTarget(state)]!.time === state.time;
}

/** Moves the playhead onto the edited key (pausing playback) and selects it. */
export function goToRigTarget(store: Store, commands: Commands): number {
  const state = store.get();
  const index = rigEditTarget(state);
  const key = state.scene.keyframes[index]!;
  if (state.playing) commands.pause();
  if (state.selected !== index) commands.select(index);
  if (state.time !== key.time) commands.seek(key.time);
  return index;
}

/**
 * Sets one of the rig's angles (degrees, index into [a, b, c]) on the edited key, keeping the
 * other two as the rig shows them. Edits sharing `mergeKey` form one undo step (a drag).
 * Throws the command's RangeError/TypeError on a bad value, changing nothing.
 */
export function setRigAngle(store: Store, commands: Commands, angleIndex: 0 | 1 | 2, degrees: number, mergeKey: string): void {
  const index = goToRigTarget(store, commands);
  const { scene, time } = store.get();
  const angles = [...gimbalAt(scene, time).angles] as [number, number, number];
  angles[angleIndex] = degrees;
  commands.setKeyEuler(index, angles, mergeKey);
}

let gesture = 0;
/** A fresh merge key: one per drag or per key press, so each gesture is one undo step. */
export function newRigGesture(): string {
  gesture += 1;
  return `rig-${gesture}`;
}
