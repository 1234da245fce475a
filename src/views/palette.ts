// The 3D views' colours for the page's colour scheme: the dark views of a projector room, or
// light views that match the panels of a light page. The DOM uses the same colours through
// the CSS custom properties generated from the same table (src/colors.css). A faint colour ("30% of the wire colour") is
// mixed with the flat background once, instead of blended every frame: the views' background
// is a single colour, so an opaque mixed colour looks the same and keeps to one shader.
import * as THREE from 'three';
import type { Method } from '../math';
import { hexColor, type Scheme } from '../theme';

export type { Scheme } from '../theme';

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

/** A scheme's view colours, from the colour table (src/colors.json). */
function palette(scheme: Scheme): ViewPalette {
  const c = (name: Parameters<typeof hexColor>[1]) => hexColor(scheme, name);
  return {
    scheme,
    background: c('view-bg'),
    wire: c('gl-wire'),
    key: c('gl-key'),
    antipodeKey: c('gl-antipode-key'),
    shell: c('gl-shell'),
    body: c('gl-body'),
    lock: c('lock'),
    axes: { x: c('axis-x'), y: c('axis-y'), z: c('axis-z') },
    methods: { euler: c('m-euler'), slerp: c('m-slerp'), nlerp: c('m-nlerp'), squad: c('m-squad') },
  };
}

const DARK = palette('dark');
const LIGHT = palette('light');

export function paletteFor(scheme: Scheme): ViewPalette {
  return scheme === 'light' ? LIGHT : DARK;
}

/** The page's scheme now (the browser's preference). */
export function currentScheme(): Scheme {
  return lightQuery()?.matches ? 'light' : 'dark';
}

/**
 * One media query list for the scheme, kept: its `matches` follows the preference, and a new
 * list per call (the plots ask every frame) cost a third of a millisecond each, in a drag step.
 */
let query: MediaQueryList | null | undefined;
function lightQuery(): MediaQueryList | null {
  return (query ??= typeof matchMedia === 'function' ? matchMedia('(prefers-color-scheme: light)') : null);
}

/** Calls `listener` whenever the page's scheme changes. */
export function onSchemeChange(listener: (scheme: Scheme) => void): void {
  lightQuery()?.addEventListener('change', () => listener(currentScheme()));
}

const faintBase = new THREE.Color();
const faintColor = new THREE.Color();

/** `color` at `amount` (0…1) over the palette's background, as one opaque colour. */
export function faint(palette: ViewPalette, color: number, amount: number): number {
  return faintBase.setHex(palette.background).lerp(faintColor.setHex(color), amount).getHex();
}
