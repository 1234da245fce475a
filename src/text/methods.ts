// The compared methods in words: their names, and their colours named for text alternatives
// (the colours themselves are in src/theme.ts). In the page's language (src/i18n).
import { t } from '../i18n';
import type { Method } from '../math';

export const METHOD_LABELS: Readonly<Record<Method, string>> = {
  get euler() {
    return t('method.euler');
  },
  slerp: 'SLERP',
  nlerp: 'NLERP',
  squad: 'SQUAD',
};

/** The method's colour in words, for aria-labels ("the orange path"). */
export function colorName(method: Method): string {
  return t('method.color', { method });
}
