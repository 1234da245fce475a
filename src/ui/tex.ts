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
