// Typesetting with KaTeX, loaded on demand: KaTeX and its CSS are about a third of the
// app's script, and the first frame needs none of it. Until it has loaded, an element
// shows nothing and is marked aria-busy; it is typeset as soon as KaTeX arrives. Only our
// own formula strings are typeset; user text never reaches KaTeX.
import type { KatexOptions } from 'katex';

type Katex = typeof import('katex').default;

let katex: Katex | null = null;
let loading: Promise<Katex> | null = null;

/** Starts loading KaTeX (once) and resolves when it can typeset. */
export function loadTex(): Promise<Katex> {
  loading ??= Promise.all([import('katex'), import('katex/dist/katex.min.css')]).then(([module]) => {
    katex = module.default;
    return katex;
  });
  return loading;
}

/**
 * Formula boxes that scroll sideways when too wide. A formula is no tab stop: its box takes
 * a place in the tab order (tabindex 0, so the keyboard can scroll it) only while it is
 * wider than its room. A box that starts to scroll becomes focusable at once; one that
 * stops is measured again a frame later, after any fitting of its type size, so a box that
 * scrolls is never left out of the tab order.
 */
const scrollBoxes = new Set<HTMLElement>();
let scrollObserver: ResizeObserver | null = null;

const scrolls = (box: HTMLElement) => box.scrollWidth > box.clientWidth;

function settleScrollStop(box: HTMLElement): void {
  if (scrolls(box)) {
    box.tabIndex = 0;
    return;
  }
  requestAnimationFrame(() => {
    if (!scrolls(box) && box.hasAttribute('tabindex')) box.removeAttribute('tabindex');
  });
}

/** Forgets the boxes no longer in the page (a lesson was replaced). */
function forgetRemoved(): void {
  for (const box of scrollBoxes) {
    if (box.isConnected) continue;
    scrollBoxes.delete(box);
    scrollObserver?.unobserve(box);
  }
}

/** Web fonts change a formula's width without changing its box: measure every box again. */
function remeasureAll(): void {
  forgetRemoved();
  for (const box of scrollBoxes) settleScrollStop(box);
}

/** Past this many boxes watched, the removed ones are forgotten. */
const PRUNE_AT = 200;

/** Makes `box` a tab stop only while its formula is too wide and scrolls. */
export function scrollStopWhenWide(box: HTMLElement): void {
  if (!scrollObserver && typeof ResizeObserver !== 'undefined') {
    // Created on first use, after the observers that fit formulas to their boxes, so it measures after them.
    scrollObserver = new ResizeObserver((entries) => {
      for (const entry of entries) settleScrollStop(entry.target as HTMLElement);
    });
    document.fonts?.addEventListener('loadingdone', remeasureAll);
  }
  if (!scrollBoxes.has(box)) {
    if (scrollBoxes.size >= PRUNE_AT) forgetRemoved();
    scrollBoxes.add(box);
    scrollObserver?.observe(box);
  }
  requestAnimationFrame(() => settleScrollStop(box));
}

/** The formulas waiting for KaTeX, by element; the latest request for an element wins. */
const pending = new WeakMap<HTMLElement, () => void>();

/**
 * Typesets `tex` into `element`, now if KaTeX is loaded, else as soon as it is. With
 * throwOnError a broken formula (a bug in our own text) is logged and shown as source.
 */
export function typeset(element: HTMLElement, tex: string, options: KatexOptions = {}): void {
  const run = () => {
    try {
      // A box its owner made focusable to scroll a wide formula: focusable only while it scrolls.
      if (scrollBoxes.has(element) || element.getAttribute('tabindex') === '0') scrollStopWhenWide(element);
      katex!.render(tex, element, { output: 'htmlAndMathml', ...options });
    } catch (error) {
      element.textContent = tex;
      console.error(`KaTeX could not typeset ${JSON.stringify(tex)}:`, error);
    }
    element.removeAttribute('aria-busy');
  };
  if (katex) {
    pending.delete(element);
    run();
    return;
  }
  element.setAttribute('aria-busy', 'true');
  pending.set(element, run);
  loadTex().then(
    () => {
      if (pending.get(element) === run) {
        pending.delete(element);
        run();
      }
    },
    (error: unknown) => {
      element.removeAttribute('aria-busy');
      element.textContent = tex;
      console.warn('KaTeX could not be loaded:', error);
    },
  );
}

/** Our own formula strings, with errors thrown: a broken formula in our text is a bug the unit tests catch. */
export function renderTex(element: HTMLElement, tex: string, displayMode: boolean): void {
  typeset(element, tex, { displayMode, throwOnError: true });
}

/** A place for one formula that is re-typeset only when its TeX source changes. */
export class TexSlot {
  readonly element: HTMLElement;
  private tex = '';

  constructor(
    private readonly display = true,
    className = 'lesson-math',
  ) {
    this.element = document.createElement(display ? 'div' : 'span');
    this.element.className = className;
    // A wide formula scrolls sideways; a scrolling region must be reachable by keyboard.
    if (display) {
      this.element.tabIndex = 0;
      scrollStopWhenWide(this.element);
    }
  }

  set(tex: string): void {
    if (tex === this.tex) return;
    this.tex = tex;
    renderTex(this.element, tex, this.display);
  }
}
