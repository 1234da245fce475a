// Result records of the concept check: the versioned JSON a student exports (and the class
// view reads back), and a short code to send a teacher (base64url of a compact encoding with
// a checksum). Both come back as untrusted input, so parsing is strict: bounded sizes, known
// fields only, answers that are option ids of the item, a name of plain characters (no markup
// survives). Parsers never throw. Pure.
import { t } from '../i18n';
import { ITEMS, ITEM_COUNT, FORMS, type Form } from './items';
import type { Attempt, ResultRecord } from './scoring';

export const RECORD_APP = 'gimbal-lab-check';
/** Bump when the record's shape changes; other versions are refused, not misread. */
export const RECORD_VERSION = 1;
/** A full record is well under 1 KB; anything much larger is not ours. */
export const MAX_RECORD_CHARS = 8_000;
export const MAX_NAME_CHARS = 40;
/** Letters, digits, spaces and a little punctuation: a name can carry no markup or formula. */
const NAME = /^[\p{L}\p{M}\p{N} .,'_-]*$/u;
export const CODE_PREFIX = 'GLC1.';
/** A code holds at most two attempts of 8 bytes, a name and a few header bytes. */
const MAX_CODE_CHARS = 200;

export type Parsed<T> = { ok: true; value: T } | { ok: false; error: string };
const fail = (error: string): { ok: false; error: string } => ({ ok: false, error });

const isObject = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);

/** Refuses fields other than `allowed` (a record with extra fields was not written by us). */
function onlyFields(value: Record<string, unknown>, allowed: readonly string[], what: string): string | null {
  const extra = Object.keys(value).find((k) => !allowed.includes(k));
  return extra === undefined ? null : t('record.unknownField', { what, field: extra.slice(0, 20) });
}

export function parseName(value: unknown): Parsed<string> {
  if (value === undefined) return { ok: true, value: '' };
  if (typeof value !== 'string') return fail(t('record.nameText'));
  const name = value.trim();
  if (name.length > MAX_NAME_CHARS) return fail(t('record.nameLong', { max: MAX_NAME_CHARS }));
  if (!NAME.test(name)) return fail(t('record.nameChars'));
  return { ok: true, value: name };
}

export function parseAttempt(value: unknown, what: string): Parsed<Attempt | null> {
  if (value === null || value === undefined) return { ok: true, value: null };
  if (!isObject(value)) return fail(t('record.attemptObject', { what }));
  const extra = onlyFields(value, ['form', 'answers'], what);
  if (extra) return fail(extra);
  const form = value.form;
  if (form !== 'A' && form !== 'B') return fail(t('record.form', { what }));
  const answers = value.answers;
  if (!Array.isArray(answers) || answers.length !== ITEM_COUNT) return fail(t('record.answers', { what, count: ITEM_COUNT }));
  const items = ITEMS[form];
  for (let slot = 0; slot < ITEM_COUNT; slot++) {
    const answer: unknown = answers[slot];
    if (answer === null) continue;
    if (typeof answer !== 'string' || !items[slot]!.options.some((o) => o.id === answer)) {
      return fail(t('record.answer', { what, n: slot + 1, item: items[slot]!.id }));
    }
  }
  return { ok: true, value: { form, answers: answers as (string | null)[] } };
}

/** Validates a record already read from JSON. */
export function recordFromValue(value: unknown): Parsed<ResultRecord> {
  if (!isObject(value)) return fail(t('record.notRecord'));
  if (value.app !== RECORD_APP) return fail(t('record.notRecord'));
  if (value.v !== RECORD_VERSION) return fail(t('record.version', { got: String(JSON.stringify(value.v)?.slice(0, 12)), version: RECORD_VERSION }));
  const extra = onlyFields(value, ['app', 'v', 'name', 'before', 'after'], 'the record');
  if (extra) return fail(extra);
  const name = parseName(value.name);
  if (!name.ok) return name;
  const before = parseAttempt(value.before, 'before');
  if (!before.ok) return before;
  const after = parseAttempt(value.after, 'after');
  if (!after.ok) return after;
  if (before.value === null && after.value === null) return fail(t('record.empty'));
  return { ok: true, value: { name: name.value, before: before.value, after: after.value } };
}

/** Parses a record file's text. Never throws. */
export function parseRecord(text: unknown): Parsed<ResultRecord> {
  if (typeof text !== 'string') return fail(t('record.text'));
  if (text.length > MAX_RECORD_CHARS) return fail(t('record.tooLarge', { max: String(MAX_RECORD_CHARS) }));
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return fail(t('record.notJson'));
  }
  return recordFromValue(value);
}

/** The record as a value for JSON (what a file holds). */
export function recordValue(record: ResultRecord): Record<string, unknown> {
  return { app: RECORD_APP, v: RECORD_VERSION, ...(record.name ? { name: record.name } : {}), before: record.before, after: record.after };
}

export const recordJson = (record: ResultRecord): string => `${JSON.stringify(recordValue(record), null, 2)}\n`;

// ---- the short code ----

const BASE64URL = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';

function toBase64url(bytes: readonly number[]): string {
  let out = '';
  for (let i = 0; i < bytes.length; i += 3) {
    const n = (bytes[i]! << 16) | ((bytes[i + 1] ?? 0) << 8) | (bytes[i + 2] ?? 0);
    const chars = Math.min(4, Math.ceil(((bytes.length - i) * 8) / 6));
    for (let c = 0; c < chars; c++) out += BASE64URL[(n >> (18 - 6 * c)) & 63];
  }
  return out;
}

function fromBase64url(text: string): number[] | null {
  if (text.length % 4 === 1) return null;
  const bytes: number[] = [];
  for (let i = 0; i < text.length; i += 4) {
    const chunk = text.slice(i, i + 4);
    let n = 0;
    for (let c = 0; c < 4; c++) {
      const v = c < chunk.length ? BASE64URL.indexOf(chunk[c]!) : 0;
      if (v < 0) return null;
      n = (n << 6) | v;
    }
    const count = chunk.length - 1;
    for (let b = 0; b < count; b++) bytes.push((n >> (16 - 8 * b)) & 255);
  }
  return bytes;
}

/** FNV-1a over the bytes, folded to 16 bits: catches a mistyped or truncated code. */
function checksum(bytes: readonly number[]): number {
  let h = 0x811c9dc5;
  for (const b of bytes) h = Math.imul(h ^ b, 0x01000193);
  return ((h >>> 16) ^ h) & 0xffff;
}

/** Per slot a nibble: 0 when skipped, else 1 + the option's index in the item's canonical order. */
function packAnswers(attempt: Attempt): number[] {
  const nibbles = ITEMS[attempt.form].map((item, slot) => {
    const index = item.options.findIndex((o) => o.id === attempt.answers[slot]);
    return index < 0 ? 0 : index + 1;
  });
  const bytes: number[] = [];
  for (let i = 0; i < nibbles.length; i += 2) bytes.push((nibbles[i]! << 4) | (nibbles[i + 1] ?? 0));
  return bytes;
}

function unpackAnswers(form: Form, bytes: readonly number[]): Attempt | null {
  const answers: (string | null)[] = [];
  for (const [slot, item] of ITEMS[form].entries()) {
    const byte = bytes[slot >> 1]!;
    const nibble = slot % 2 === 0 ? byte >> 4 : byte & 15;
    if (nibble > item.options.length) return null;
    answers.push(nibble === 0 ? null : item.options[nibble - 1]!.id);
  }
  return { form, answers };
}

const ATTEMPT_BYTES = Math.ceil(ITEM_COUNT / 2);

/** The short code of a record: `GLC1.` and base64url of [flags, answers…, name length, name…, checksum]. */
export function recordCode(record: ResultRecord): string {
  const flag = (a: Attempt | null, present: number, formB: number) => (a ? present | (a.form === 'B' ? formB : 0) : 0);
  const name = [...new TextEncoder().encode(record.name)];
  const body = [
    flag(record.before, 1, 4) | flag(record.after, 2, 8),
    ...(record.before ? packAnswers(record.before) : []),
    ...(record.after ? packAnswers(record.after) : []),
    name.length,
    ...name,
  ];
  const sum = checksum(body);
  return CODE_PREFIX + toBase64url([...body, sum >> 8, sum & 255]);
}

/** Reads a short code back into a record. Never throws. */
export function parseCode(text: unknown): Parsed<ResultRecord> {
  const bad = fail(t('record.badCode'));
  if (typeof text !== 'string') return bad;
  const code = text.trim();
  if (!code.startsWith(CODE_PREFIX) || code.length > MAX_CODE_CHARS) return bad;
  const bytes = fromBase64url(code.slice(CODE_PREFIX.length));
  if (bytes === null || bytes.length < 4) return bad;
  const body = bytes.slice(0, -2);
  if (checksum(body) !== ((bytes[bytes.length - 2]! << 8) | bytes[bytes.length - 1]!)) return bad;
  const flags = body[0]!;
  if (flags & ~15 || (flags & 3) === 0) return bad;
  let at = 1;
  const attempt = (present: number, formB: number): Attempt | null | undefined => {
    if (!(flags & present)) return (flags & formB) ? undefined : null;
    const part = body.slice(at, at + ATTEMPT_BYTES);
    at += ATTEMPT_BYTES;
    return part.length === ATTEMPT_BYTES ? unpackAnswers(flags & formB ? FORMS[1]! : FORMS[0]!, part) ?? undefined : undefined;
  };
  const before = attempt(1, 4), after = attempt(2, 8);
  if (before === undefined || after === undefined) return bad;
  const length = body[at];
  if (length === undefined || at + 1 + length !== body.length) return bad;
  let nameText: string;
  try {
    nameText = new TextDecoder('utf-8', { fatal: true }).decode(Uint8Array.from(body.slice(at + 1)));
  } catch {
    return bad;
  }
  const name = parseName(nameText);
  return name.ok ? { ok: true, value: { name: name.value, before, after } } : bad;
}

/** A record file or a code, whichever the text is. */
export function parseRecordOrCode(text: string): Parsed<ResultRecord> {
  return text.trim().startsWith(CODE_PREFIX) ? parseCode(text) : parseRecord(text);
}
