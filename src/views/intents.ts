// What a view may ask of the app. Views read the state and draw; the few things a student
// does inside a view (drag a ring, click a plot to seek, switch the S³ view's mode) go
// through this narrow interface, which main.ts backs with the named commands. A view never
// writes the store, and never sees the rest of the commands.
import type { AppState, GestureId, ViewOptions } from '../model/store';

export interface ViewIntents {
  seek(time: number): void;
  setView(patch: Partial<ViewOptions>): void;
  /** A drag is one gesture: its changes form one undo step. */
  beginGesture(): GestureId;
  endGesture(id: GestureId): void;
  /** Pauses on the key the rig edits and selects it, so the rig shows the pose being edited. */
  focusRigKey(): number;
  /** Sets a rig angle (degrees) on the key the rig edits; returns the value stored. */
  setRigAngle(angleIndex: 0 | 1 | 2, degrees: number): number;
}

/** The current state, for input handlers that run between frames. */
export interface StateSource {
  get(): AppState;
}
