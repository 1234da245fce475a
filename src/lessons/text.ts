// Lesson text to DOM: paragraphs with inline $…$ TeX, display formulas, lists. Only our own
// strings reach KaTeX; everything else is set with textContent.
import { renderTex } from '../dom/tex';
import type { Block } from './types';

/** Splits "text $tex$ text" into alternating plain and TeX parts (even indices are plain). */
export function splitInlineMath(text: string): string[] {
  return text.split('$');
}

export function renderInline(container: HTMLElement, text: string): void {
  splitInlineMath(text).forEach((part, i) => {
    if (i % 2 === 0) {
      container.append(document.createTextNode(part));
    } else {
      const span = document.createElement('span');
      renderTex(span, part, false);
      container.append(span);
    }
  });
}

export function renderBlocks(blocks: readonly Block[]): DocumentFragment {
  const fragment = document.createDocumentFragment();
  for (const block of blocks) {
    if (block.kind === 'p') {
      const p = document.createElement('p');
      renderInline(p, block.text);
      fragment.append(p);
    } else if (block.kind === 'math') {
      const div = document.createElement('div');
      div.className = 'lesson-math';
      // A wide formula scrolls sideways; a scrolling region must be reachable by keyboard.
      div.tabIndex = 0;
      renderTex(div, block.tex, true);
      fragment.append(div);
    } else {
      const ul = document.createElement('ul');
      for (const item of block.items) {
        const li = document.createElement('li');
        renderInline(li, item);
        ul.append(li);
      }
      fragment.append(ul);
    }
  }
  return fragment;
}
