// Predict, then see, for q v q̄: a turn about z (the axis out of the page) and a vector v in the
// page. The student turns an open arrow to where they expect the sandwich to send v (dragging
// it, or with the arrow keys on it), then Show draws the true arrow and says how far off the
// guess was. Its examples use angles and vectors no question of the lesson asks, so it answers
// none of them and stays live while a question is open.
import { fromAxisAngle, rotate, conjugate, vec3 } from '../../math';
import { t } from '../../i18n';
import { button, el, setText, svg } from '../../dom/el';
import { TexSlot } from '../../dom/tex';
import { fmt, texNum } from '../../text/format';
import type { LessonWidget } from '../types';

const SIZE = 180;
const C = SIZE / 2;
const R = 56;
const Z = vec3(0, 0, 1);

interface Example {
  /** The turn about z, degrees. */
  readonly theta: number;
  /** v's direction in the page, degrees from x. */
  readonly from: number;
  /** 'active' asks for q v q̄; 'lecture' for the lecture's q̄ v q. */
  readonly form: 'active' | 'lecture';
}

/** Not the lesson's question angles (60°, 90°, 120°, 180°, −90°) nor its integer vectors. */
export const GUESS_EXAMPLES: readonly Example[] = [
  { theta: 135, from: 20, form: 'active' },
  { theta: 75, from: 200, form: 'lecture' },
  { theta: 250, from: 40, form: 'active' },
  { theta: 40, from: 110, form: 'lecture' },
  { theta: 160, from: 300, form: 'active' },
];

/** Where the example's sandwich sends v, as an angle in the page (degrees, 0–360). */
export function sandwichDirection(example: Example): number {
  const q = fromAxisAngle(Z, (example.theta * Math.PI) / 180);
  const v = vec3(Math.cos((example.from * Math.PI) / 180), Math.sin((example.from * Math.PI) / 180), 0);
  const r = example.form === 'active' ? rotate(q, v) : rotate(conjugate(q), v);
  return ((Math.atan2(r.y, r.x) * 180) / Math.PI + 360) % 360;
}

/** The smaller angle between two directions in the page, degrees. */
export const directionGap = (a: number, b: number): number => {
  const d = (((a - b) % 360) + 360) % 360;
  return Math.min(d, 360 - d);
};

const reducedMotion = () => globalThis.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;
const point = (angle: number, r = R) => ({ x: C + r * Math.cos((angle * Math.PI) / 180), y: C - r * Math.sin((angle * Math.PI) / 180) });

export function guessArrowWidget(): LessonWidget {
  const element = el('figure', 'lesson-figure guess-arrow');
  const caption = el('figcaption');
  caption.id = 'guess-arrow-caption';
  const setup = el('p', 'lesson-readout');
  const formula = new TexSlot(true);
  const picture = svg('svg', { viewBox: `0 0 ${SIZE} ${SIZE}`, class: 'lesson-svg guess-arrow-svg', role: 'group', 'aria-labelledby': caption.id });
  const line = (cls: string) => svg('line', { x1: C, y1: C, x2: C, y2: C, class: cls, 'stroke-linecap': 'round' });
  const vArrow = line('svg-vec svg-vec-start');
  const guessArrow = line('svg-vec svg-vec-guess');
  const trueArrow = line('svg-vec svg-vec-full');
  const handle = svg('circle', { r: 9, class: 'guess-handle', tabindex: 0, role: 'slider', 'aria-valuemin': 0, 'aria-valuemax': 359 });
  const label = (cls: string) => {
    const node = svg('text', { class: `svg-label ${cls}` });
    picture.append(node);
    return node;
  };
  picture.append(svg('circle', { cx: C, cy: C, r: R, class: 'svg-axis' }), svg('circle', { cx: C, cy: C, r: 3, class: 'svg-point' }), vArrow, guessArrow, trueArrow);
  const vLabel = label('svg-vec-start');
  const guessLabel = label('svg-vec-guess');
  const trueLabel = label('svg-vec-full');
  picture.append(handle);
  const result = el('p', 'lesson-readout guess-result');
  result.setAttribute('aria-live', 'polite');
  const show = button(t('figure.guess.show'), () => reveal());
  const another = button(t('figure.guess.another'), () => {
    index = (index + 1) % GUESS_EXAMPLES.length;
    start();
  });
  const actions = el('div', 'guess-actions');
  actions.append(show, another);
  element.append(setup, formula.element, picture, actions, result, caption);

  let index = 0;
  let guess = 0;
  let shown = false;
  let frame = 0;
  const example = () => GUESS_EXAMPLES[index]!;
  const name = () => (example().form === 'active' ? 'q v q̄' : 'q̄ v q');

  const place = (arrow: SVGLineElement, text: SVGTextElement, angle: number, words: string) => {
    const tip = point(angle);
    arrow.setAttribute('x2', String(tip.x));
    arrow.setAttribute('y2', String(tip.y));
    // Beyond the handle (r 9) at the tip, so the words never sit on it.
    const at = point(angle, R + 24);
    text.setAttribute('x', String(at.x));
    text.setAttribute('y', String(at.y + 4));
    text.setAttribute('text-anchor', 'middle');
    text.textContent = words;
  };
  const drawGuess = () => {
    // Near v the two words would pile up: the handle on the open arrow says which is the guess.
    place(guessArrow, guessLabel, guess, directionGap(guess, example().from) < 30 ? '' : t('figure.guess.guess'));
    const tip = point(guess);
    handle.setAttribute('cx', String(tip.x));
    handle.setAttribute('cy', String(tip.y));
    handle.setAttribute('aria-valuenow', String(Math.round(guess)));
    handle.setAttribute('aria-valuetext', t('figure.guess.valueText', { angle: Math.round(guess) }));
  };
  const setGuess = (angle: number, force = false) => {
    if (shown && !force) return;
    guess = ((Math.round(angle) % 360) + 360) % 360;
    drawGuess();
  };
  function start(): void {
    cancelAnimationFrame(frame);
    shown = false;
    const e = example();
    const q = fromAxisAngle(Z, (e.theta * Math.PI) / 180);
    setText(setup, t('figure.guess.setup', { theta: e.theta, from: e.from, name: name() }));
    formula.set(`q = [\\cos\\tfrac{\\theta}{2},\\ (0, 0, \\sin\\tfrac{\\theta}{2})] = [${texNum(q.w, 2)},\\ (0, 0, ${texNum(q.z, 2)})]`);
    handle.setAttribute('aria-label', t('figure.guess.handle', { name: name() }));
    place(vArrow, vLabel, e.from, 'v');
    trueArrow.setAttribute('visibility', 'hidden');
    trueLabel.textContent = '';
    setGuess(e.from, true);
    show.disabled = false;
    setText(result, '');
    setText(caption, t('figure.guess.caption', { name: name() }));
  }
  function reveal(): void {
    if (shown) return;
    shown = true;
    show.disabled = true;
    const e = example();
    const target = sandwichDirection(e);
    const gap = directionGap(guess, target);
    trueArrow.setAttribute('visibility', 'visible');
    setText(result, t('figure.guess.result', { name: name(), target: fmt(target, 0), form: e.form, gap: fmt(gap, 0), good: gap <= 10 ? 'yes' : 'no' }));
    const signed = e.form === 'active' ? e.theta : -e.theta;
    if (reducedMotion()) {
      place(trueArrow, trueLabel, target, name());
      return;
    }
    const began = performance.now();
    const sweep = (now: number) => {
      const f = Math.min(1, (now - began) / 700);
      place(trueArrow, trueLabel, e.from + signed * f, f < 1 ? '' : name());
      if (f < 1) frame = requestAnimationFrame(sweep);
    };
    frame = requestAnimationFrame(sweep);
  }

  handle.addEventListener('keydown', (event) => {
    const step = event.shiftKey ? 15 : 1;
    const moves: Record<string, number> = { ArrowRight: -step, ArrowDown: -step, ArrowLeft: step, ArrowUp: step, PageUp: 15, PageDown: -15 };
    if (event.key in moves) setGuess(guess + moves[event.key]!);
    else if (event.key === 'Home') setGuess(0);
    else if (event.key === 'End') setGuess(359);
    else if (event.key === 'Enter') reveal();
    else return;
    event.preventDefault();
  });
  let dragging = false;
  const follow = (event: PointerEvent) => {
    const box = picture.getBoundingClientRect();
    if (box.width === 0) return;
    const x = ((event.clientX - box.left) / box.width) * SIZE - C;
    const y = C - ((event.clientY - box.top) / box.height) * SIZE;
    if (Math.hypot(x, y) < 8) return;
    setGuess((Math.atan2(y, x) * 180) / Math.PI);
  };
  picture.addEventListener('pointerdown', (event) => {
    if (shown) return;
    dragging = true;
    picture.setPointerCapture?.(event.pointerId);
    handle.focus();
    follow(event);
    // No text selected and no mouse events after (a touch during a page's fling cannot be cancelled: left to the browser, no warning).
    if (event.cancelable) event.preventDefault();
  });
  picture.addEventListener('pointermove', (event) => dragging && follow(event));
  const stop = () => (dragging = false);
  picture.addEventListener('pointerup', stop);
  picture.addEventListener('pointercancel', stop);
  start();
  return { element, update() {} };
}
