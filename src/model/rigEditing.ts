// Which keyframe the rig edits. The rig edits the selected keyframe; with none selected, the
// keyframe nearest the playhead. Before the first change the playhead moves onto that key
// (and it becomes the selection), so the pose the student edits is the pose the rig shows
// (commands.setRigAngle does that). Pure.
import type { AppState } from './store';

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
