// The one colour table: both schemes name the same colours, the generated CSS carries every one of
// them, and the WebGL palettes and the exporters read the same values.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import table from '../../src/colors.json';
import { cssColor, EXPORT_METHOD_COLORS, hexColor, type ColorName } from '../../src/theme';
import { paletteFor } from '../../src/views/palette';

const names = Object.keys(table.schemes.dark) as ColorName[];
const css = readFileSync(resolve(__dirname, '../../src/colors.css'), 'utf8');

/** WCAG relative luminance of "#rrggbb". */
function luminance(hex: string): number {
  const [r, g, b] = [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16) / 255).map((c) => (c <= 0.03928 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4));
  return 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;
}
const contrast = (a: string, b: string) => {
  const [hi, lo] = [luminance(a), luminance(b)].sort((x, y) => y - x);
  return (hi! + 0.05) / (lo! + 0.05);
};

describe('the colour table', () => {
  it('names the same colours in both schemes', () => {
    expect(Object.keys(table.schemes.light).sort()).toEqual([...names].sort());
  });

  it('is written out whole in the generated CSS, dark on :root and light under prefers-color-scheme', () => {
    const light = css.slice(css.indexOf('@media (prefers-color-scheme: light)'));
    const dark = css.slice(css.indexOf(':root {'), css.indexOf('@media'));
    for (const name of names) {
      expect(dark).toContain(`--${name}: ${cssColor('dark', name)};`);
      expect(light).toContain(`--${name}: ${cssColor('light', name)};`);
    }
  });

  it('gives the views the same colours as the page, in each scheme', () => {
    for (const scheme of ['dark', 'light'] as const) {
      const palette = paletteFor(scheme);
      expect(palette.background).toBe(hexColor(scheme, 'view-bg'));
      expect(palette.axes.x).toBe(hexColor(scheme, 'axis-x'));
      expect(palette.methods.slerp).toBe(hexColor(scheme, 'm-slerp'));
      expect(palette.lock).toBe(hexColor(scheme, 'lock'));
    }
    expect(EXPORT_METHOD_COLORS.euler).toBe(hexColor('dark', 'm-euler'));
  });

  it('refuses a WebGL number for a translucent colour', () => {
    expect(() => hexColor('dark', 'view-halo')).toThrow(TypeError);
  });

  it('keeps the method, axis and key colours apart from the view background (3:1 at least)', () => {
    for (const scheme of ['dark', 'light'] as const) {
      for (const name of ['m-euler', 'm-slerp', 'm-nlerp', 'm-squad', 'axis-x', 'axis-y', 'axis-z', 'gl-key', 'view-ink'] as const) {
        expect(contrast(cssColor(scheme, name), cssColor(scheme, 'view-bg')), `${scheme} ${name}`).toBeGreaterThanOrEqual(3);
      }
    }
  });
});
