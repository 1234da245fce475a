// Taking the concept check, as data: which form a check uses, the attempt in progress (one
// item at a time; nothing here judges an answer until the attempt is finished), the state
// kept in local storage, and the snapshot window.gimbalLab.getState().check reports. Pure.
import { CONCEPT_IDS, type ConceptId } from './concepts';
import { ITEM_COUNT, type Form } from './items';
import { parseAttempt, parseName } from './record';
import { EMPTY_RECORD, summarise, type Attempt, type ResultRecord } from './scoring';

export type CheckPhase = 'before' | 'after';

export interface InProgress {
  readonly phase: CheckPhase;
  readonly form: Form;
  /** Seeds the option order, so a reload shows the same order. */
  readonly seed: number;
  readonly answers: readonly (string | null)[];
  /** The item on screen (0-based). */
  readonly index: number;
}

/** What local storage keeps: the results so far and an attempt in progress. */
export interface CheckState {
  readonly record: ResultRecord;
  readonly current: InProgress | null;
  /** The student chose to skip the before-check. */
  readonly skippedBefore: boolean;
}

export const INITIAL_CHECK: CheckState = Object.freeze({ record: EMPTY_RECORD, current: null, skippedBefore: false });
export const STATE_VERSION = 1;
/** The stored state is about 1 KB; far more is not ours. */
const MAX_STATE_CHARS = 20_000;

/**
 * The form of a new check: the after-check takes the form the before-check did not, so no
 * student sees the same items twice; a first check takes A or B by the seed's lowest bit.
 */
export function formFor(phase: CheckPhase, record: ResultRecord, seed: number): Form {
  if (phase === 'after' && record.before) return record.before.form === 'A' ? 'B' : 'A';
  if (phase === 'before' && record.after) return record.after.form === 'A' ? 'B' : 'A';
  return (seed & 1) === 0 ? 'A' : 'B';
}

export function start(state: CheckState, phase: CheckPhase, seed: number): CheckState {
  const form = formFor(phase, state.record, seed);
  return { ...state, current: { phase, form, seed: seed >>> 0, answers: Array<string | null>(ITEM_COUNT).fill(null), index: 0 } };
}

export function answer(state: CheckState, option: string | null): CheckState {
  const c = state.current;
  if (!c) return state;
  const answers = c.answers.map((a, i) => (i === c.index ? option : a));
  return { ...state, current: { ...c, answers } };
}

export function goTo(state: CheckState, index: number): CheckState {
  const c = state.current;
  if (!c) return state;
  return { ...state, current: { ...c, index: Math.max(0, Math.min(ITEM_COUNT - 1, Math.trunc(index))) } };
}

/** Ends the attempt in progress and files it as the before- or after-check (a retake replaces it). */
export function finish(state: CheckState): CheckState {
  const c = state.current;
  if (!c) return state;
  const attempt: Attempt = { form: c.form, answers: [...c.answers] };
  const record = c.phase === 'before' ? { ...state.record, before: attempt } : { ...state.record, after: attempt };
  return { ...state, record, current: null };
}

export const cancel = (state: CheckState): CheckState => ({ ...state, current: null });
export const skipBefore = (state: CheckState): CheckState => ({ ...state, current: null, skippedBefore: true });
export const setName = (state: CheckState, name: string): CheckState => ({ ...state, record: { ...state.record, name } });

export function stateJson(state: CheckState): string {
  return JSON.stringify({ v: STATE_VERSION, record: state.record, current: state.current, skippedBefore: state.skippedBefore });
}

function parseCurrent(value: unknown): InProgress | null | undefined {
  if (value === null || value === undefined) return null;
  if (typeof value !== 'object') return undefined;
  const { phase, form, seed, answers, index } = value as Record<string, unknown>;
  if (phase !== 'before' && phase !== 'after') return undefined;
  const attempt = parseAttempt({ form, answers }, 'current');
  if (!attempt.ok || attempt.value === null) return undefined;
  if (typeof seed !== 'number' || !Number.isInteger(seed) || seed < 0 || seed > 0xffffffff) return undefined;
  if (typeof index !== 'number' || !Number.isInteger(index) || index < 0 || index >= ITEM_COUNT) return undefined;
  return { phase, form: attempt.value.form, seed, answers: attempt.value.answers, index };
}

/** The stored results: a name and two attempts, each validated as an imported record's are. */
function parseStoredRecord(value: unknown): ResultRecord | undefined {
  if (value === undefined) return EMPTY_RECORD;
  if (typeof value !== 'object' || value === null) return undefined;
  const { name, before, after } = value as Record<string, unknown>;
  const n = parseName(name), b = parseAttempt(before, 'before'), a = parseAttempt(after, 'after');
  return n.ok && b.ok && a.ok ? { name: n.value, before: b.value, after: a.value } : undefined;
}

/** The stored state, or the initial one for anything unreadable or of another version. Never throws. */
export function parseState(text: string | null): CheckState {
  if (text === null || text.length > MAX_STATE_CHARS) return INITIAL_CHECK;
  try {
    const value: unknown = JSON.parse(text);
    if (typeof value !== 'object' || value === null || (value as { v?: unknown }).v !== STATE_VERSION) return INITIAL_CHECK;
    const v = value as Record<string, unknown>;
    const record = parseStoredRecord(v.record);
    const current = parseCurrent(v.current);
    if (record === undefined || current === undefined) return INITIAL_CHECK;
    return { record, current, skippedBefore: v.skippedBefore === true };
  } catch {
    return INITIAL_CHECK;
  }
}

export interface CheckSnapshot {
  form: Form | null;
  phase: 'idle' | 'before' | 'after' | 'done';
  /** The item on screen (0-based) while a check runs, else 0. */
  item: number;
  total: number;
  answered: number;
  /** Fractions in [0, 1]; null when that check was not taken. */
  pre: number | null;
  post: number | null;
  gain: number | null;
  perConcept: Record<ConceptId, { pre: number | null; post: number | null }>;
}

export function snapshot(state: CheckState): CheckSnapshot {
  const { current, record } = state;
  const s = summarise(record);
  const perConcept = Object.fromEntries(CONCEPT_IDS.map((id) => [id, { ...s.perConcept[id] }])) as CheckSnapshot['perConcept'];
  return {
    form: current?.form ?? record.after?.form ?? record.before?.form ?? null,
    phase: current ? current.phase : record.after ? 'done' : 'idle',
    item: current?.index ?? 0,
    total: ITEM_COUNT,
    answered: current ? current.answers.filter((a) => a !== null).length : 0,
    pre: s.pre,
    post: s.post,
    gain: s.gain,
    perConcept,
  };
}
