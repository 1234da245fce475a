// The compared methods in words: their names, and their colours named for text alternatives
// (the colours themselves are in src/theme.ts).
import type { Method } from '../math';

export const METHOD_LABELS: Readonly<Record<Method, string>> = {
  euler: 'Euler angles',
  slerp: 'SLERP',
  nlerp: 'NLERP',
  squad: 'SQUAD',
};

const COLOR_NAMES: Readonly<Record<Method, string>> = { euler: 'orange', slerp: 'violet', nlerp: 'yellow', squad: 'cyan' };

/** The method's colour in words, for aria-labels ("the orange path"). */
export function colorName(method: Method): string {
  return COLOR_NAMES[method];
}
