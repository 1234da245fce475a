// Readouts: for both compared methods at the playhead, the Euler angles (in the scene's
// order and frame), the quaternion w + xi + yj + zk, the axis-angle and the 3×3 matrix,
// typeset with KaTeX. Only our own numeric strings go to KaTeX. Typesetting happens at most
// once per animation frame (and at most READOUT_MIN_INTERVAL_MS apart while playing), only
// while the panel is visible, and only for formulas whose text changed. A formula wider than
// the panel is scaled down to fit, down to MIN_FIT; past that it scrolls, with a cue.
import { typeset as typesetTex } from '../dom/tex';
import './readouts.css';
import { listSeparator, t } from '../i18n';
import { toAxisAngle, toMatrix, type Method, type Quat } from '../math';
import { combinationText } from '../text/rigText';
import { texMatrix, texNum, texSigned } from '../text/format';
import { lockMeasure } from '../model/lockGauge';
import { eulerOf, orientationAtPlayhead } from '../model/sampling';
import { DEG, type Scene } from '../model/scene';
import { METHOD_LABELS } from '../text/methods';
import type { AppState, Store } from '../model/store';
import { betweenKeysHeld, isWithheld, WITHHELD_TEXT, type LessonSession } from '../model/lessonSession';
import { methodVar } from '../theme';
import { panelFrames } from './frameScheduler';

/** While playing, readouts refresh about ten times a second: faster is unreadable anyway. */
const READOUT_MIN_INTERVAL_MS = 100;
/** Below this rotation angle (radians) the axis is meaningless and is not shown. */
const NO_ROTATION = 1e-9;
/** A formula is shrunk to fit its box down to this fraction of its size (still ≥ 13 px); below, it scrolls. */
const MIN_FIT = 0.8;

export function eulerTex(angles: readonly [number, number, number]): string {
  return `(a, b, c) = (${angles.map((v) => `${texNum(v, 1)}^\\circ`).join(',\\ ')})`;
}

export function quatTex(q: Quat): string {
  return `q = ${texNum(q.w, 4)} ${texSigned(q.x, 4)}\\,i ${texSigned(q.y, 4)}\\,j ${texSigned(q.z, 4)}\\,k`;
}

export function axisAngleTex(q: Quat): string {
  const { axis, angle } = toAxisAngle(q);
  if (angle < NO_ROTATION) return `\\theta = 0^\\circ\\ \\text{(${t('readouts.noRotation')})}`;
  const sep = `${listSeparator()}\\ `;
  return `\\theta = ${texNum(angle / DEG, 1)}^\\circ${sep}\\mathbf{n} = (${[axis.x, axis.y, axis.z].map((v) => texNum(v, 3)).join(sep)})`;
}

/** What a readout shows in place of a value the open question asks for. */
export const WITHHELD_TEX = `\\text{(${WITHHELD_TEXT})}`;

export function matrixTex(q: Quat): string {
  return `M = ${texMatrix(toMatrix(q), 3, 'bmatrix')}`;
}

interface Formula {
  readonly element: HTMLElement;
  tex: string;
}

interface MethodBlock {
  readonly section: HTMLElement;
  readonly heading: HTMLElement;
  readonly eulerLabel: HTMLElement;
  readonly lockNote: HTMLElement;
  readonly formulas: { euler: Formula; quat: Formula; axis: Formula; matrix: Formula };
  method: Method | null;
}

function makeBlock(slot: 0 | 1, idPrefix: string): MethodBlock {
  const section = document.createElement('section');
  section.className = 'readout-method';
  const heading = document.createElement('h3');
  heading.className = 'readout-heading';
  heading.id = `${idPrefix}-heading-${slot}`;
  section.setAttribute('aria-labelledby', heading.id);
  const list = document.createElement('dl');
  list.className = 'readout-list';
  const row = (term: string): { dt: HTMLElement; dd: HTMLElement } => {
    const dt = document.createElement('dt');
    dt.textContent = term;
    const dd = document.createElement('dd');
    dd.className = 'readout-formula scroll-cue';
    list.append(dt, dd);
    return { dt, dd };
  };
  const euler = row(t('method.euler'));
  const lockNote = document.createElement('span');
  lockNote.className = 'readout-lock';
  euler.dt.append(' ', lockNote);
  const quat = row(t('readouts.quaternion'));
  const axis = row(t('readouts.axisAngle'));
  const matrix = row(t('readouts.matrix'));
  section.append(heading, list);
  return {
    section,
    heading,
    eulerLabel: euler.dt,
    lockNote,
    formulas: {
      euler: { element: euler.dd, tex: '' },
      quat: { element: quat.dd, tex: '' },
      axis: { element: axis.dd, tex: '' },
      matrix: { element: matrix.dd, tex: '' },
    },
    method: null,
  };
}

function typeset(formula: Formula, tex: string): void {
  if (formula.tex === tex) return;
  formula.tex = tex;
  typesetTex(formula.element, tex, { throwOnError: false, displayMode: false });
}

/**
 * Scales each formula that is wider than its box down to fit (the --fit of readouts.css), at
 * most to MIN_FIT; one that still does not fit scrolls and is focusable, so the keyboard can
 * scroll it too. All boxes are measured before any is changed: one layout for all.
 */
function fitFormulas(boxes: readonly HTMLElement[]): void {
  const measured = boxes.map((box) => {
    const content = box.querySelector<HTMLElement>('.katex');
    const fit = Number(box.style.getPropertyValue('--fit') || 1);
    return { box, natural: content ? content.getBoundingClientRect().width / fit : 0, room: box.clientWidth };
  });
  for (const { box, natural, room } of measured) {
    if (natural === 0 || room === 0) continue; // not typeset yet, or hidden
    const fit = natural <= room ? 1 : Math.max(MIN_FIT, Math.floor((room / natural) * 1000) / 1000);
    const value = fit === 1 ? '' : String(fit);
    if (box.style.getPropertyValue('--fit') !== value) {
      if (value) box.style.setProperty('--fit', value);
      else box.style.removeProperty('--fit');
    }
    const scrolls = natural * fit > room + 1;
    if (scrolls !== (box.tabIndex === 0)) {
      if (scrolls) box.tabIndex = 0;
      else box.removeAttribute('tabindex');
    }
  }
}

function renderBlock(block: MethodBlock, slot: 0 | 1, scene: Scene, time: number, session: LessonSession): void {
  const method = scene.compare[slot];
  if (block.method !== method) {
    block.method = method;
    block.heading.textContent = `${slot === 0 ? 'First' : 'Second'} method: ${METHOD_LABELS[method]}`;
    block.section.style.setProperty('--method-color', methodVar(method));
  }
  const q = orientationAtPlayhead(scene, method, time);
  const euler = eulerOf(scene, method, time);
  block.eulerLabel.firstChild!.textContent = t('readouts.eulerOrder', { order: t('order.caption', { frame: scene.frame, order: scene.order }) });
  const combination = lockMeasure([euler.angles[0] * DEG, euler.angles[1] * DEG, euler.angles[2] * DEG], scene.order, scene.frame).combination;
  // While a lesson's question asks for one of these, it is held back until the answer is checked.
  const between = betweenKeysHeld(session, scene, time);
  const held = (fact: Parameters<typeof isWithheld>[1]) => between || isWithheld(session, fact);
  const lockText = held('lock-combination') ? t('readouts.lockHeld', { withheld: WITHHELD_TEXT }) : t('readouts.lock', { combination: combinationText(combination) });
  block.lockNote.textContent = euler.locked ? lockText : '';
  typeset(block.formulas.euler, held('euler-angles') || (euler.locked && held('lock-combination')) ? WITHHELD_TEX : eulerTex(euler.angles));
  typeset(block.formulas.quat, held('quaternion') ? WITHHELD_TEX : quatTex(q));
  typeset(block.formulas.axis, held('quaternion') ? WITHHELD_TEX : axisAngleTex(q));
  typeset(block.formulas.matrix, held('matrix') ? WITHHELD_TEX : matrixTex(q));
}

export interface ReadoutOptions {
  /** Which compared methods to show: both by default; the rig panel shows the first only. */
  readonly slots?: readonly (0 | 1)[];
  /** Prefix of element ids, distinct per mounted copy. */
  readonly idPrefix?: string;
  readonly title?: string;
}

/** Mounts the readouts into `panel`; they are typeset only while their tab panel is shown. */
/** Mounts the readouts into `panel`; returns what takes them down again. */
export function mountReadouts(panel: HTMLElement, store: Store, options: ReadoutOptions = {}): () => void {
  const { slots = [0, 1], idPrefix = 'readout', title: titleText = t('readouts.title') } = options;
  const root = document.createElement('div');
  root.className = 'readouts';
  const title = document.createElement(slots.length > 1 ? 'h2' : 'h3');
  title.className = 'panel-title';
  title.textContent = titleText;
  const note = document.createElement('p');
  note.className = 'field-notice';
  note.textContent = t('readouts.conventions');
  const blocks = slots.map((slot) => ({ slot, block: makeBlock(slot, idPrefix) }));
  root.append(title, note, ...blocks.map((b) => b.block.section));
  panel.append(root);

  const boxes = blocks.flatMap(({ block }) => Object.values(block.formulas).map((f) => f.element));
  const fit = () => fitFormulas(boxes);
  // A formula appears (KaTeX arrives) or the panel changes width: fit again.
  const resized = new ResizeObserver(fit);
  for (const box of boxes) resized.observe(box);

  // Drawn once a frame at most (less often while playing), and only while the panel is shown.
  const unschedule = panelFrames(store).add(
    root,
    (state, drawn) => {
      if (drawn && drawn.scene === state.scene && drawn.time === state.time && drawn.session === state.session) return;
      for (const { slot, block } of blocks) renderBlock(block, slot, state.scene, state.time, state.session);
      fit();
    },
    { playingIntervalMs: READOUT_MIN_INTERVAL_MS },
  );
  return () => {
    unschedule();
    resized.disconnect();
    root.remove();
  };
}
