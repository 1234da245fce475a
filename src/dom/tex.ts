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

/** The formulas waiting for KaTeX, by element; the latest request for an element wins. */
const pending = new WeakMap<HTMLElement, () => void>();

/**
 * Typesets `tex` into `element`, now if KaTeX is loaded, else as soon as it is. With
 * throwOnError a broken formula (a bug in our own text) is logged and shown as source.
 */
export function typeset(element: HTMLElement, tex: string, options: KatexOptions = {}): void {
  const run = () => {
    try {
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
    if (display) this.element.tabIndex = 0;
  }

  set(tex: string): void {
    if (tex === this.tex) return;
    this.tex = tex;
    renderTex(this.element, tex, this.display);
  }
}
