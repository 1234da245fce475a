// The 3D views' colours for the page's colour scheme: the dark views of a projector room, or
// light views that match the panels of a light page. The DOM uses the same colours through
// the CSS custom properties of src/styles.css. A faint colour ("30% of the wire colour") is
// mixed with the flat background once, instead of blended every frame: the views' background
// is a single colour, so an opaque mixed colour looks the same and keeps to one shader.
import * as THREE from 'three';
import type { Method } from '../math';
import { AXIS_COLORS, LOCK_COLOR, METHOD_COLORS, VIEW_BACKGROUND } from '../theme';

export type Scheme = 'dark' | 'light';

export interface ViewPalette {
  readonly scheme: Scheme;
  readonly background: number;
  /** Wire spheres, the ring axes' dashes: quiet lines. */
  readonly wire: number;
  /** Keyframe dots and the identity marker. */
  readonly key: number;
  readonly antipodeKey: number;
  /** A sphere's faint fill. */
  readonly shell: number;
  /** The rig's body (on the stage the body takes its method's colour). */
  readonly body: number;
  readonly lock: number;
  readonly axes: Readonly<Record<'x' | 'y' | 'z', number>>;
  readonly methods: Readonly<Record<Method, number>>;
}

const DARK: ViewPalette = {
  scheme: 'dark',
  background: VIEW_BACKGROUND,
  wire: 0x8b98a8,
  key: 0xffffff,
  antipodeKey: 0xa8b3bf,
  shell: 0x9fb4cc,
  body: 0xe8ecf1,
  lock: LOCK_COLOR,
  axes: AXIS_COLORS,
  methods: METHOD_COLORS,
};

/** The light scheme's colours are the page's light-scheme CSS colours (src/styles.css): dark enough on white. */
const LIGHT: ViewPalette = {
  scheme: 'light',
  background: 0xf3f5f8,
  wire: 0x6e7781,
  key: 0x1f2328,
  antipodeKey: 0x6e7781,
  shell: 0x0550ae,
  body: 0x8c96a3,
  lock: LOCK_COLOR,
  axes: { x: 0xc2221f, y: 0x1a7f37, z: 0x0b57d0 },
  methods: { euler: 0xa85400, slerp: 0x8a2fc4, nlerp: 0x7d6500, squad: 0x0a7474 },
};

export function paletteFor(scheme: Scheme): ViewPalette {
  return scheme === 'light' ? LIGHT : DARK;
}

/** The page's scheme now (the browser's preference). */
export function currentScheme(): Scheme {
  return typeof matchMedia === 'function' && matchMedia('(prefers-color-scheme: light)').matches ? 'light' : 'dark';
}

/** Calls `listener` whenever the page's scheme changes. */
export function onSchemeChange(listener: (scheme: Scheme) => void): void {
  if (typeof matchMedia !== 'function') return;
  matchMedia('(prefers-color-scheme: light)').addEventListener('change', () => listener(currentScheme()));
}

/** `color` at `amount` (0…1) over the palette's background, as one opaque colour. */
export function faint(palette: ViewPalette, color: number, amount: number): number {
  return new THREE.Color(palette.background).lerp(new THREE.Color(color), amount).getHex();
}
