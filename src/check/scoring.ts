// Scoring the concept check: per-concept scores of an attempt, pre and post, the normalised
// gain g = (post − pre)/(100 % − pre) of physics education research, lessons to revisit,
// and a class's summary and CSV. Scores are fractions in [0, 1] and always recomputed from
// the answers, so a record cannot claim a score its answers do not earn. Pure.
import { CONCEPTS, CONCEPT_IDS, type ConceptId } from './concepts';
import { ITEMS, isCorrect, type CheckItem, type Form } from './items';

/** One taken check: the form and, per slot, the chosen option id (null when skipped). */
export interface Attempt {
  readonly form: Form;
  readonly answers: readonly (string | null)[];
}

/** A student's results: the before-check and the after-check, each possibly not taken. */
export interface ResultRecord {
  /** Optional, plain text (validated by ./record.ts). */
  readonly name: string;
  readonly before: Attempt | null;
  readonly after: Attempt | null;
}

export const EMPTY_RECORD: ResultRecord = Object.freeze({ name: '', before: null, after: null });

export interface AttemptScore {
  /** Fraction of items right. */
  readonly total: number;
  readonly correct: number;
  readonly perConcept: Readonly<Record<ConceptId, number>>;
  /** Ids of the items missed (wrong or skipped). */
  readonly missed: readonly string[];
}

export function scoreAttempt(attempt: Attempt): AttemptScore {
  const items = ITEMS[attempt.form];
  const right = new Map<ConceptId, number>(), count = new Map<ConceptId, number>();
  const missed: string[] = [];
  items.forEach((item, slot) => {
    const ok = isCorrect(item, attempt.answers[slot] ?? null);
    count.set(item.concept, (count.get(item.concept) ?? 0) + 1);
    right.set(item.concept, (right.get(item.concept) ?? 0) + (ok ? 1 : 0));
    if (!ok) missed.push(item.id);
  });
  const perConcept = Object.fromEntries(CONCEPT_IDS.map((id) => [id, (right.get(id) ?? 0) / (count.get(id) ?? 1)])) as Record<ConceptId, number>;
  const correct = items.length - missed.length;
  return { total: correct / items.length, correct, perConcept, missed };
}

/**
 * Hake's normalised gain: the fraction of the possible improvement achieved. Null when either
 * score is missing, or when pre is already 100 % (no improvement is possible, so g is undefined).
 */
export function normalisedGain(pre: number | null, post: number | null): number | null {
  if (pre === null || post === null || pre >= 1) return null;
  return (post - pre) / (1 - pre);
}

const itemById = (id: string): CheckItem | undefined => ITEMS[id[0] as Form]?.find((item) => item.id === id);

/** The lessons of the items missed in `attempt`, first-missed first, each once. */
export function lessonsToRevisit(attempt: Attempt): string[] {
  const lessons = scoreAttempt(attempt).missed.flatMap((id) => itemById(id)?.lessons ?? []);
  return [...new Set(lessons)];
}

export interface StudentSummary {
  readonly pre: number | null;
  readonly post: number | null;
  readonly gain: number | null;
  readonly perConcept: Readonly<Record<ConceptId, { pre: number | null; post: number | null }>>;
}

export function summarise(record: ResultRecord): StudentSummary {
  const pre = record.before ? scoreAttempt(record.before) : null;
  const post = record.after ? scoreAttempt(record.after) : null;
  const perConcept = Object.fromEntries(
    CONCEPT_IDS.map((id) => [id, { pre: pre?.perConcept[id] ?? null, post: post?.perConcept[id] ?? null }]),
  ) as Record<ConceptId, { pre: number | null; post: number | null }>;
  const preTotal = pre?.total ?? null, postTotal = post?.total ?? null;
  return { pre: preTotal, post: postTotal, gain: normalisedGain(preTotal, postTotal), perConcept };
}

const mean = (values: readonly number[]): number | null => (values.length ? values.reduce((s, v) => s + v, 0) / values.length : null);

export interface MissedItem {
  readonly id: string;
  readonly concept: ConceptId;
  readonly missed: number;
  readonly taken: number;
}

export interface ClassSummary {
  readonly students: number;
  /** Students who took both checks: the class gain uses only them. */
  readonly matched: number;
  readonly pre: number | null;
  readonly post: number | null;
  /** ⟨g⟩ from the class means of the matched students (Hake's definition). */
  readonly gain: number | null;
  readonly perConcept: Readonly<Record<ConceptId, { pre: number | null; post: number | null }>>;
  /** Items by how often they were missed, most first (items nobody took are left out). */
  readonly missed: readonly MissedItem[];
}

/** Missed and taken counts per item over every attempt of the class. */
function missedItems(records: readonly ResultRecord[]): MissedItem[] {
  const tally = new Map<string, { missed: number; taken: number; concept: ConceptId }>();
  for (const attempt of records.flatMap((r) => [r.before, r.after]).filter((a): a is Attempt => a !== null)) {
    const missed = new Set(scoreAttempt(attempt).missed);
    for (const item of ITEMS[attempt.form]) {
      const t = tally.get(item.id) ?? { missed: 0, taken: 0, concept: item.concept };
      tally.set(item.id, { ...t, taken: t.taken + 1, missed: t.missed + (missed.has(item.id) ? 1 : 0) });
    }
  }
  return [...tally.entries()]
    .map(([id, t]) => ({ id, ...t }))
    .sort((a, b) => b.missed / b.taken - a.missed / a.taken || b.missed - a.missed || a.id.localeCompare(b.id));
}

export function summariseClass(records: readonly ResultRecord[]): ClassSummary {
  const summaries = records.map(summarise);
  const values = (pick: (s: StudentSummary) => number | null) => summaries.map(pick).filter((v): v is number => v !== null);
  const matched = summaries.filter((s) => s.pre !== null && s.post !== null);
  const matchedPre = mean(matched.map((s) => s.pre!)), matchedPost = mean(matched.map((s) => s.post!));
  const perConcept = Object.fromEntries(
    CONCEPT_IDS.map((id) => [id, { pre: mean(values((s) => s.perConcept[id].pre)), post: mean(values((s) => s.perConcept[id].post)) }]),
  ) as Record<ConceptId, { pre: number | null; post: number | null }>;
  return {
    students: records.length,
    matched: matched.length,
    pre: mean(values((s) => s.pre)),
    post: mean(values((s) => s.post)),
    gain: normalisedGain(matchedPre, matchedPost),
    perConcept,
    missed: missedItems(records),
  };
}

/** A percentage with one decimal, or empty for a missing score. */
const percent = (v: number | null): string => (v === null ? '' : (Math.round(v * 1000) / 10).toString());
const fixed = (v: number | null): string => (v === null ? '' : v.toFixed(2));

/** One CSV field: quoted, quotes doubled, and a leading = + − @ defused so a spreadsheet never runs it as a formula. */
export function csvField(text: string): string {
  const safe = /^[=+\-@\t\r]/.test(text) ? `'${text}` : text;
  return `"${safe.replace(/"/g, '""')}"`;
}

/** The class as CSV: one row per student, scores in percent, then each concept's pre and post. */
export function classCsv(records: readonly ResultRecord[]): string {
  const header = ['name', 'before_form', 'after_form', 'pre_percent', 'post_percent', 'gain', ...CONCEPTS.flatMap((c) => [`${c.id}_pre`, `${c.id}_post`])];
  const rows = records.map((record) => {
    const s = summarise(record);
    return [
      record.name, record.before?.form ?? '', record.after?.form ?? '', percent(s.pre), percent(s.post), fixed(s.gain),
      ...CONCEPT_IDS.flatMap((id) => [percent(s.perConcept[id].pre), percent(s.perConcept[id].post)]),
    ];
  });
  return [header, ...rows].map((row) => row.map(csvField).join(',')).join('\r\n') + '\r\n';
}
