// Lesson text to DOM: paragraphs with inline $…$ TeX, display formulas, lists, and the
// lesson's own figures in place. Only our own strings reach KaTeX; everything else is set
// with textContent. Display formulas wider than the panel are scaled down (to MIN_SCALE),
// and past that scroll sideways behind a visible shadow (lessonPanel.css).
import { renderTex } from '../dom/tex';
import type { Block, LessonWidget, WidgetContext } from './types';
import type { WithheldFact } from '../model/lessonSession';

/** Smallest scale a wide formula is shrunk to before it scrolls instead: still legible. */
const MIN_SCALE = 0.7;
/** KaTeX's own size for display formulas, relative to the text (katex.css: .katex { font-size: 1.21em }). */
const KATEX_EM = 1.21;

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

/**
 * Fits each box's display formula to the box's width. Every box is measured in the same pass
 * (all writes, then all reads), so a lesson's formulas cost one or two layouts together, not a
 * forced layout each: a lesson is opened with all its formulas observed at once.
 */
function fit(boxes: Iterable<HTMLElement>): void {
  const pending: { box: HTMLElement; formula: HTMLElement; room: number; scale: number }[] = [];
  const formulas: [HTMLElement, HTMLElement][] = [];
  for (const box of boxes) {
    const formula = box.querySelector<HTMLElement>('.katex-display > .katex');
    if (!formula) continue;
    formula.style.fontSize = '';
    formulas.push([box, formula]);
  }
  for (const [box, formula] of formulas) {
    const natural = formula.scrollWidth;
    const room = box.clientWidth;
    if (natural <= room || room === 0) box.classList.remove('is-wide');
    else pending.push({ box, formula, room, scale: Math.max(MIN_SCALE, room / natural) });
  }
  // Type does not shrink exactly with its size (glyphs snap to pixels, some spacing is fixed):
  // measure again and correct, twice at most.
  for (let corrections = 0; pending.length > 0; corrections++) {
    for (const { formula, scale } of pending) formula.style.fontSize = `${(KATEX_EM * scale).toFixed(3)}em`;
    const widths = pending.map(({ formula }) => formula.scrollWidth);
    for (let i = pending.length - 1; i >= 0; i--) {
      const item = pending[i]!;
      const width = widths[i]!;
      if (width <= item.room || item.scale === MIN_SCALE || corrections === 2) {
        item.box.classList.toggle('is-wide', width > item.room + 1);
        pending.splice(i, 1);
      } else {
        item.scale = Math.max(MIN_SCALE, (item.scale * item.room) / width);
      }
    }
  }
}

const observer = typeof ResizeObserver === 'undefined' ? null : new ResizeObserver((entries) => {
  fit(entries.map((entry) => entry.target as HTMLElement));
});

/** The display formulas kept fitted: fitFormulas adds them, forgetFormulas removes them. */
const fitted = new Set<HTMLElement>();

// KaTeX's web fonts load when a formula first uses them, often after it was fitted in a fallback
// font. They change the formula's width but not its box's, which the observer does not see: fit
// every formula again. Added before dom/tex.ts's own listener (which makes a box a tab stop while
// it scrolls), so that one measures the fitted width.
if (observer) document.fonts?.addEventListener('loadingdone', () => fit(fitted));

/** Keeps every display formula inside `root` fitted to its width (after typesetting, on resize and when fonts load). */
export function fitFormulas(root: ParentNode): void {
  for (const box of root.querySelectorAll<HTMLElement>('.lesson-math')) {
    fitted.add(box);
    observer?.observe(box);
  }
}

/** Stops watching the formulas inside `root` (before it is replaced), so they can be collected. */
export function forgetFormulas(root: ParentNode): void {
  for (const box of root.querySelectorAll<HTMLElement>('.lesson-math')) {
    fitted.delete(box);
    observer?.unobserve(box);
  }
}

export function mathBlock(tex: string): HTMLElement {
  const div = document.createElement('div');
  div.className = 'lesson-math';
  // A formula that still does not fit scrolls sideways; a scrolling region must be reachable by keyboard.
  div.tabIndex = 0;
  renderTex(div, tex, true);
  return div;
}

/** Renders blocks; figures are built with `context` and returned so the panel can update them. */
/** A figure in place, with what it holds back while a question asks for it. */
export interface PlacedWidget {
  readonly widget: LessonWidget;
  readonly holds: readonly WithheldFact[];
}

export function renderBlocks(blocks: readonly Block[], context?: WidgetContext): { fragment: DocumentFragment; widgets: PlacedWidget[] } {
  const fragment = document.createDocumentFragment();
  const widgets: PlacedWidget[] = [];
  for (const block of blocks) {
    if (block.kind === 'p') {
      const p = document.createElement('p');
      renderInline(p, block.text);
      fragment.append(p);
    } else if (block.kind === 'math') {
      fragment.append(mathBlock(block.tex));
    } else if (block.kind === 'list') {
      const ul = document.createElement('ul');
      for (const item of block.items) {
        const li = document.createElement('li');
        renderInline(li, item);
        ul.append(li);
      }
      fragment.append(ul);
    } else if (context) {
      const widget = block.make(context);
      widget.element.classList.add('lesson-widget');
      fragment.append(widget.element);
      widgets.push({ widget, holds: block.holds });
    }
  }
  return { fragment, widgets };
}

/** Blocks as plain text (TeX kept between $ signs): the task's question for window.gimbalLab. */
export function blocksToText(blocks: readonly Block[]): string {
  return blocks
    .map((b) => (b.kind === 'p' ? b.text : b.kind === 'math' ? `$${b.tex}$` : b.kind === 'list' ? b.items.join(' ') : ''))
    .filter((t) => t !== '')
    .join(' ');
}
