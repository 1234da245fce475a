// Colours used across the app. Axes are x red, y green, z blue everywhere (rings, gizmos,
// readouts); the four methods have hues distinct from the axes. CSS custom properties of
// the same names live in styles.css, so DOM and WebGL agree.
import type { Method } from './math';

export const AXIS_COLORS = { x: 0xf0524f, y: 0x3fc55b, z: 0x4c8dff } as const;
export const AXIS_CSS = { x: '#f0524f', y: '#3fc55b', z: '#4c8dff' } as const;

export const METHOD_COLORS: Readonly<Record<Method, number>> = {
  euler: 0xff9f1c,
  slerp: 0xd070ff,
  nlerp: 0xf2d94e,
  squad: 0x2ed8d8,
};

export const METHOD_CSS: Readonly<Record<Method, string>> = {
  euler: '#ff9f1c',
  slerp: '#d070ff',
  nlerp: '#f2d94e',
  squad: '#2ed8d8',
};

/** The colour used for "locked" highlights on the rig and in the UI. */
export const LOCK_COLOR = 0xffe14d;
export const VIEW_BACKGROUND = 0x14181f;
