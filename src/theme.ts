// Colours, from the one table of src/colors.json: each scheme's colours by name. The CSS custom
// properties (--name, generated into src/colors.css) and the WebGL colours both come from it,
// so DOM, views and exports agree. Axes are x red, y green, z blue everywhere; the four methods
// have hues distinct from the axes; the lock yellow is the same in both schemes.
import table from './colors.json' with { type: 'json' };
import type { Method } from './math';

export type Scheme = 'dark' | 'light';
export type ColorName = keyof typeof table.schemes.dark;

const SCHEMES: Readonly<Record<Scheme, Readonly<Record<ColorName, string>>>> = table.schemes;

/** The colour `name` of `scheme` as CSS text ("#rrggbb" or "rgb(… / a)"). */
export function cssColor(scheme: Scheme, name: ColorName): string {
  return SCHEMES[scheme][name];
}

/** The colour `name` of `scheme` as a number for three.js; only opaque "#rrggbb" colours have one. */
export function hexColor(scheme: Scheme, name: ColorName): number {
  const css = SCHEMES[scheme][name];
  if (!/^#[0-9a-f]{6}$/i.test(css)) throw new TypeError(`colour ${name} (${css}) is not an opaque #rrggbb colour`);
  return parseInt(css.slice(1), 16);
}

/** The page's value of colour `name`: its custom property, for DOM styles (follows the scheme). */
export const cssVar = (name: ColorName): string => `var(--${name})`;

export const methodVar = (method: Method): string => cssVar(`m-${method}`);
export const axisVar = (axis: 'x' | 'y' | 'z'): string => cssVar(`axis-${axis}`);

/** Files the lab writes carry the projector (dark) scheme's method colours, whatever the page shows. */
export const EXPORT_METHOD_COLORS: Readonly<Record<Method, number>> = {
  euler: hexColor('dark', 'm-euler'),
  slerp: hexColor('dark', 'm-slerp'),
  nlerp: hexColor('dark', 'm-nlerp'),
  squad: hexColor('dark', 'm-squad'),
};
