// A lesson (or a collection of lessons) inside a link: the document's text, deflated
// (CompressionStream 'deflate-raw'), written in base64url after a version and a checksum, in
// the URL's hash so it never reaches a server:
//
//   #lesson=1.<checksum>.<data>         one lesson document (docs/lesson-format.md)
//   #collection=1.<checksum>.<data>     a collection: its JSON (./lessonCollection.ts)
//
// The checksum (FNV-1a, 32 bits, 8 hex digits, of the text) tells a link cut short or mistyped
// from a lesson that is merely wrong, so the student reads "the link is damaged" instead of a
// parse error about garbage. A link is untrusted input: its size is bounded before and after
// unpacking (a small link cannot unpack to megabytes), and decoding never throws — it returns
// an error in plain words. What the text says is for the lesson parser to judge.

/** The longest link we write or read, all of it (address and hash): what mail, chat and QR codes carry safely. */
export const MAX_LINK_CHARS = 8000;
/** The most text a link may unpack to: far above any lesson that fits the link limit compressed. */
export const MAX_UNPACKED_CHARS = 200_000;
export const LINK_VERSION = 1;

export type LinkKind = 'lesson' | 'collection';

const PREFIX: Readonly<Record<LinkKind, string>> = { lesson: 'lesson=', collection: 'collection=' };
const BASE64URL = /^[A-Za-z0-9_-]*$/;

/**
 * Why a link cannot be made or read, as a code and its values: the page says it in its own
 * language (the catalogue's authoring.link.<code>), beside the English `error`.
 */
export interface LinkProblem {
  readonly code: 'textTooLong' | 'linkTooLong' | 'noText' | 'notLesson' | 'tooLong' | 'shape' | 'version' | 'checksumForm' | 'base64' | 'unpacksTooLong' | 'inflate' | 'notText' | 'checksum';
  readonly values: Readonly<Record<string, string | number>>;
}
export type LinkEncoding = { ok: true; link: string } | { ok: false; error: string; problem: LinkProblem; length: number };
export type LinkDecoding = { ok: true; kind: LinkKind; text: string } | { ok: false; error: string; problem: LinkProblem };

const fail = (error: string, code: LinkProblem['code'], values: LinkProblem['values'] = {}) => ({ ok: false as const, error, problem: { code, values } });

/** FNV-1a over the UTF-16 code units of `text`, as 8 hex digits. */
export function checksum(text: string): string {
  let hash = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    hash ^= text.charCodeAt(i);
    hash = Math.imul(hash, 0x01000193) >>> 0;
  }
  return hash.toString(16).padStart(8, '0');
}

export function toBase64Url(bytes: Uint8Array): string {
  let binary = '';
  for (let i = 0; i < bytes.length; i++) binary += String.fromCharCode(bytes[i]!);
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

/** The bytes of base64url text, or null when it is not base64url. */
export function fromBase64Url(text: string): Uint8Array | null {
  if (!BASE64URL.test(text) || text.length % 4 === 1) return null;
  try {
    const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (text.length % 4)) % 4));
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
    return bytes;
  } catch {
    return null;
  }
}

async function deflate(text: string): Promise<Uint8Array> {
  const stream = new Blob([new TextEncoder().encode(text)]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

class TooLong extends Error {}

/** Inflates at most `limit` bytes; past that it stops reading (a small link cannot unpack to megabytes). */
async function inflate(bytes: Uint8Array, limit: number): Promise<Uint8Array> {
  const reader = new Blob([bytes as BlobPart]).stream().pipeThrough(new DecompressionStream('deflate-raw')).getReader();
  const chunks: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    total += value.length;
    if (total > limit) {
      await reader.cancel().catch(() => undefined);
      throw new TooLong();
    }
    chunks.push(value);
  }
  const out = new Uint8Array(total);
  let at = 0;
  for (const chunk of chunks) {
    out.set(chunk, at);
    at += chunk.length;
  }
  return out;
}

/**
 * The link to `text` after `base` (the page's address without its hash). Past MAX_LINK_CHARS
 * it returns an error saying how long the link would be; share the file instead.
 */
export async function encodeLessonLink(kind: LinkKind, text: string, base: string): Promise<LinkEncoding> {
  if (text.length > MAX_UNPACKED_CHARS) {
    return { ...fail(`the ${kind} is ${text.length} characters long, more than a link carries (${MAX_UNPACKED_CHARS})`, 'textTooLong', { kind, length: text.length, max: MAX_UNPACKED_CHARS }), length: text.length };
  }
  const data = toBase64Url(await deflate(text));
  const link = `${base.split('#')[0]}#${PREFIX[kind]}${LINK_VERSION}.${checksum(text)}.${data}`;
  if (link.length > MAX_LINK_CHARS) {
    return {
      ...fail(`the link would be ${link.length} characters long, more than the ${MAX_LINK_CHARS} a link may have; share the ${kind} as a file instead`, 'linkTooLong', { kind, length: link.length, max: MAX_LINK_CHARS }),
      length: link.length,
    };
  }
  return { ok: true, link };
}

/** Which kind of lesson link a hash is (with or without '#'), or null when it is none. */
export function lessonLinkKind(hash: string): LinkKind | null {
  const raw = hash.startsWith('#') ? hash.slice(1) : hash;
  if (raw.startsWith(PREFIX.lesson)) return 'lesson';
  if (raw.startsWith(PREFIX.collection)) return 'collection';
  return null;
}

/** The text a lesson link's hash carries, or why it cannot be read. Never throws. */
export async function decodeLessonLink(hash: string): Promise<LinkDecoding> {
  if (typeof hash !== 'string') return fail('the link holds no text', 'noText');
  const kind = lessonLinkKind(hash);
  if (kind === null) return fail('this is not a link to a lesson or a collection', 'notLesson');
  const raw = (hash.startsWith('#') ? hash.slice(1) : hash).slice(PREFIX[kind].length);
  if (raw.length > MAX_LINK_CHARS) return fail(`the link is ${raw.length} characters long, more than the ${MAX_LINK_CHARS} a lesson link may have`, 'tooLong', { length: raw.length, max: MAX_LINK_CHARS });
  const parts = raw.split('.');
  if (parts.length !== 3) return fail(`the link is damaged: it should read ${PREFIX[kind]}${LINK_VERSION}.checksum.data`, 'shape', { shape: `${PREFIX[kind]}${LINK_VERSION}.checksum.data` });
  const [version, sum, data] = parts as [string, string, string];
  if (version !== String(LINK_VERSION)) return fail(`this ${kind} link is of version ${version.slice(0, 10)}, and this Gimbal Lab reads version ${LINK_VERSION}`, 'version', { kind, version: version.slice(0, 10), supported: LINK_VERSION });
  if (!/^[0-9a-f]{8}$/.test(sum)) return fail('the link is damaged: its checksum is not 8 hex digits', 'checksumForm');
  const bytes = fromBase64Url(data);
  if (bytes === null || bytes.length === 0) return fail('the link is damaged: its data is not base64url (was it cut short or changed?)', 'base64');
  let unpacked: Uint8Array;
  try {
    unpacked = await inflate(bytes, MAX_UNPACKED_CHARS * 3);
  } catch (error) {
    if (error instanceof TooLong) return fail(`the link unpacks to more than ${MAX_UNPACKED_CHARS} characters, more than a ${kind} may have`, 'unpacksTooLong', { kind, max: MAX_UNPACKED_CHARS });
    return fail('the link is damaged: its data does not unpack (was it cut short or changed?)', 'inflate');
  }
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(unpacked);
  } catch {
    return fail('the link is damaged: it unpacks to something that is not text', 'notText');
  }
  if (text.length > MAX_UNPACKED_CHARS) return fail(`the link unpacks to more than ${MAX_UNPACKED_CHARS} characters, more than a ${kind} may have`, 'unpacksTooLong', { kind, max: MAX_UNPACKED_CHARS });
  if (checksum(text) !== sum) return fail('the link is damaged: its checksum does not match what it holds (was it cut short or changed?)', 'checksum');
  return { ok: true, kind, text };
}
