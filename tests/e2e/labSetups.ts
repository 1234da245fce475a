// What a student who wants the ✓ without the idea does with a question: puts its numbers into
// the lab (as keys, an order, a playhead), as the old hints told them to, so that every readout,
// figure and description could compute the answer for them. Parsed from the question text with
// the same patterns as the solvers; each setup goes through window.gimbalLab like a test would.
import type { Page } from '@playwright/test';
import { conjugate, fromAxisAngle, fromEuler, multiply, type EulerFrame, type EulerOrder, type Quat } from '../../src/math';
import { AXIS, DEG, match, numbers, q4, tuple } from './lessonSolvers';
import { trapFor } from './trapSolvers';

type Letter = keyof typeof AXIS;
type SceneInput = Parameters<Window['gimbalLab']['setScene']>[0];

const plain = (q: Quat) => ({ w: q.w, x: q.x, y: q.y, z: q.z });
const IDENTITY = { w: 1, x: 0, y: 0, z: 0 };
const turn = (sign: string, degrees: string, axis: string) => fromAxisAngle(AXIS[axis as Letter], (sign === '-' ? -1 : 1) * Number(degrees) * DEG);

/** The scene (or scenes, applied in turn) that puts the question's numbers into the lab. */
export const LAB_SETUPS: Record<string, (question: string) => SceneInput[]> = {
  tweening(question) {
    const [, cycle, at] = match(question, /cycleInterval ([\d.]+) s.*At t = ([\d.]+) s/);
    return [{ time: (Number(at) % Number(cycle)) / Number(cycle) }];
  },
  'euler-order'(question) {
    const [, frame, order, given] = match(question, /given as (intrinsic|extrinsic) ([XYZ]{3}) with \(a, b, c\) = \(([^)]*)\)/);
    const [, which, targetFrame, targetOrder] = match(question, /of (the same pose|the inverse pose).* in (intrinsic|extrinsic) ([XYZ]{3})\./);
    const angles = numbers(given!) as [number, number, number];
    const pose = fromEuler([angles[0] * DEG, angles[1] * DEG, angles[2] * DEG], order as EulerOrder, frame as EulerFrame);
    // The inverse pose is entered as the conjugate quaternion (the lab then computes its angles).
    const key = which === 'the same pose' ? { time: 2, euler: angles } : { time: 2, q: plain(conjugate(pose)) };
    return [
      { order: order as 'XYZ', frame: frame as 'intrinsic', keyframes: [{ time: 0, euler: [0, 0, 0] }, key], time: 2 },
      { order: targetOrder as 'XYZ', frame: targetFrame as 'intrinsic' },
    ];
  },
  'gimbal-lock'() {
    return [{ time: 2 }];
  },
  'axis-angle'(question) {
    const [, s1, a1, x1, s2, a2, x2, about] = match(question, /turns ([+-])(\d+)° about ([xyz]) .*then ([+-])(\d+)° about ([xyz]) \((the body|the fixed)/);
    const q1 = turn(s1!, a1!, x1!);
    const q2 = turn(s2!, a2!, x2!);
    const q = about === 'the body' ? multiply(q1, q2) : multiply(q2, q1);
    return [{ keyframes: [{ time: 0, q: IDENTITY }, { time: 2, q: plain(q) }], time: 2 }];
  },
  'quaternion-algebra'(question) {
    return [{ keyframes: [{ time: 0, q: plain(q4(tuple(question, 'q₁ =', 4))) }, { time: 2, q: plain(q4(tuple(question, 'p =', 4))) }], time: 2 }];
  },
  'quaternion-rotation'(question) {
    return [{ keyframes: [{ time: 0, q: IDENTITY }, { time: 2, q: plain(q4(tuple(question, 'q =', 4))) }], time: 2 }];
  },
  composition(question) {
    const [, s1, a1, x1, s2, a2, x2, about] = match(question, /q₁ is a turn of ([+-])(\d+)° about ([xyz]); q₂ is a turn of ([+-])(\d+)° about ([xyz])\. .* about the (fixed world|body's own)/);
    const q1 = turn(s1!, a1!, x1!);
    const q2 = turn(s2!, a2!, x2!);
    const q = about === 'fixed world' ? multiply(q2, q1) : multiply(q1, q2);
    return [{ keyframes: [{ time: 0, q: IDENTITY }, { time: 1, q: plain(q1) }, { time: 2, q: plain(q) }], time: 2 }];
  },
  'double-cover'(question) {
    const [, letter, rate, at] = match(question, /about ([xyz]) at (\d+)°\/s.*At t = ([\d.]+) s/);
    // Keys every 90° of the body's turn, each quaternion followed on from the last (the direct path).
    const keyframes = Array.from({ length: 9 }, (_, k) => ({ time: (90 * k) / Number(rate), q: plain(fromAxisAngle(AXIS[letter as Letter], 90 * k * DEG)) }));
    return [{ keyframes, compare: ['slerp', 'squad'], slerpPath: 'direct', time: Number(at) }];
  },
  'quaternion-matrix'() {
    return [];
  },
  sphere(question) {
    return [{ keyframes: [{ time: 0, q: IDENTITY }, { time: 2, q: plain(q4(tuple(question, 'q =', 4))) }], time: 2 }];
  },
  'slerp-vs-euler'(question) {
    const q0 = q4(tuple(question, 'q₀ =', 4));
    const q1 = q4(tuple(question, 'q₁ =', 4));
    const [, u] = match(question, /at u = ([\d.]+)/);
    return [{ keyframes: [{ time: 0, q: plain(q0) }, { time: 1, q: plain(q1) }], compare: ['euler', 'slerp'], slerpPath: 'direct', time: Number(u) }];
  },
  nlerp(question) {
    const [, theta, u] = match(question, /Two keys (\d+)° apart .* u = ([\d.]+)/);
    return [{ keyframes: [{ time: 0, q: IDENTITY }, { time: 1, q: plain(fromAxisAngle(AXIS.y, Number(theta) * DEG)) }], compare: ['nlerp', 'slerp'], slerpPath: 'shortest', time: Number(u) }];
  },
  'several-keys'(question) {
    let q: Quat = { w: 1, x: 0, y: 0, z: 0 };
    let time = 0;
    const keyframes = [{ time: 0, q: IDENTITY }];
    for (const [, a, axis, s] of question.matchAll(/(\d+)° about (?:the body's )?([xyz]) in ([\d.]+) s/g)) {
      q = multiply(q, fromAxisAngle(AXIS[axis as Letter], Number(a) * DEG));
      time += Number(s);
      keyframes.push({ time, q: plain(q) });
    }
    // The speeds are the plots' business: the playhead stays at rest.
    return [{ keyframes, compare: ['slerp', 'squad'], slerpPath: 'shortest', time: 0 }];
  },
  'lock-everywhere'() {
    return [];
  },
};

/** The copier's setup for a lesson's question, its trap's when it is one (./trapSolvers.ts). */
export function labSetup(id: string, question: string): SceneInput[] {
  return (trapFor(id, question)?.setup ?? LAB_SETUPS[id]!)(question);
}

/** What the copier read: everything the page says, and the same without the task card (its question and options). */
export interface Read {
  readonly text: string;
  readonly withoutTask: string;
}

/** Everything the page says: its text, accessible names and values, typeset formulas' sources, field contents. */
export async function harvest(page: Page, withoutTask = false): Promise<string> {
  const read = await page.evaluate(readTabsInPage, { tabs: [] });
  return withoutTask ? read.withoutTask : read.text;
}

/**
 * Everything the page says on each of `tabs` in turn (by their names), read in one round trip:
 * each tab is clicked, the key editor gets key 2 selected, the readouts' formulas are typeset,
 * and the page has settled (window.gimbalLab.settled) before it is read.
 */
export async function readTabs(page: Page, tabs: readonly string[]): Promise<Read> {
  return page.evaluate(readTabsInPage, { tabs });
}

/** Runs in the page: self-contained (no imports, no closures over test code). */
async function readTabsInPage({ tabs }: { tabs: readonly string[] }): Promise<Read> {
  const frame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));
  /** Waits (frame by frame, at most 10 s) for `found` to give something. */
  const until = async <T>(what: string, found: () => T | null | undefined | false): Promise<T> => {
    const deadline = performance.now() + 10_000;
    for (;;) {
      const value = found();
      if (value) return value;
      if (performance.now() > deadline) throw new Error(`the copier waited 10 s for ${what}`);
      await frame();
    }
  };
  const harvest = (skipTask: boolean): string => {
    // The header is navigation (lesson numbers, buttons), never a value of the scene; the task
    // card (skipped on request) is the question and its options.
    const header = document.querySelector<HTMLElement>('.app-header');
    const task = document.querySelector<HTMLElement>('[aria-labelledby="lesson-task-title"]');
    let body = document.body.innerText.replace(header?.innerText ?? '', '');
    if (skipTask && task) body = body.replace(task.innerText, '');
    const texts = [body];
    const skipped = skipTask ? '[hidden], .is-held, .app-header, [aria-labelledby="lesson-task-title"]' : '[hidden], .is-held, .app-header';
    const visible = (el: Element) => el.closest(skipped) === null && (el as HTMLElement).offsetParent !== null;
    for (const el of document.querySelectorAll('[aria-label], [aria-valuetext], [title]')) {
      if (!visible(el)) continue;
      texts.push(el.getAttribute('aria-label') ?? '', el.getAttribute('aria-valuetext') ?? '', el.getAttribute('title') ?? '');
    }
    for (const el of document.querySelectorAll('annotation')) if (visible(el.closest('.katex') ?? el)) texts.push(el.textContent ?? '');
    // Field contents; a slider's position is a picture, like the rings it turns (what it says is its aria-valuetext).
    for (const el of document.querySelectorAll('input:not([type="range"])')) if (visible(el)) texts.push((el as HTMLInputElement).value);
    for (const el of document.querySelectorAll('.view-live, .view-alert')) texts.push(el.textContent ?? '');
    // What a closed disclosure holds is one click away (a plot's numbers): the copier opens it.
    for (const el of document.querySelectorAll('details:not([open])')) if (visible(el)) texts.push(el.textContent ?? '');
    return texts.join('\n');
  };
  const text: string[] = [];
  const withoutTask: string[] = [];
  const read = () => {
    text.push(harvest(false));
    withoutTask.push(harvest(true));
  };
  if (tabs.length === 0) read();
  for (const name of tabs) {
    const tab = await until(`the ${name} tab`, () => [...document.querySelectorAll<HTMLElement>('[role="tab"]')].find((t) => t.textContent?.trim() === name));
    tab.click();
    await until(`the ${name} tab to be selected`, () => tab.getAttribute('aria-selected') === 'true');
    if (name === 'Keyframes') (await until('key 2 in the key editor', () => document.querySelector<HTMLElement>('#ke-key-1'))).click();
    // Readouts typeset on the next animation frames (and KaTeX may still be loading).
    if (name === 'Readouts') await until('a typeset readout', () => document.querySelector('.readout-formula')?.textContent);
    // (The words of the state set up, written now rather than after the views' settle time.)
    await window.gimbalLab.settled({ wordsNow: true });
    await frame();
    await frame();
    read();
  }
  return { text: text.join('\n'), withoutTask: withoutTask.join('\n') };
}
