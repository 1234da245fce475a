// VRML97 and X3D classic-encoding interpolators, read and written as text: the format the
// lecture's examples use (slides 10 and 29).
//
//   DEF OI OrientationInterpolator {
//     key [ 0 1 ]
//     keyValue [ 0 0 1 0, 0 -1 0 1.570796 ]   # axis x y z, angle in radians
//   }
//
// Times: a VRML key is a fraction that a TimeSensor scales by its cycleInterval. Gimbal Lab
// has no TimeSensor, so a key is read as seconds directly: key [ 0 1 ] is a one-second
// animation, and export writes each keyframe's time in seconds as its key.
//
// Orientations: a keyValue (x, y, z, θ) is the rotation by θ radians about (x, y, z), i.e. the
// quaternion [cos θ/2, n sin θ/2] (Hamilton, scalar first; conventions in src/math/types.ts).
// Export writes θ in [0, 2π], so the sign of q survives the round trip (θ > π is −q's way
// of writing the same turn, and it matters to 'direct' SLERP: the double-cover lesson).
import { fromAxisAngle, type Quat, type Vec3 } from '../math';
import { MAX_KEYS, MIN_KEYS, type Scene } from '../model/scene';
import type { SceneInput } from '../model/sceneInput';

export interface OrientationTrack {
  readonly kind: 'orientation';
  /** The DEF name, or null when the node has none. */
  readonly name: string | null;
  /** Key times in seconds (see above). */
  readonly keys: readonly number[];
  readonly values: readonly Quat[];
  /** Line of the node's type name, 1-based. */
  readonly line: number;
}

export interface PositionTrack {
  readonly kind: 'position';
  readonly name: string | null;
  readonly keys: readonly number[];
  readonly values: readonly Vec3[];
  readonly line: number;
}

export type Track = OrientationTrack | PositionTrack;

export type ParseResult =
  | { readonly ok: true; readonly tracks: readonly Track[] }
  | { readonly ok: false; readonly error: string; readonly line: number };

/** Longest text accepted: a generous VRML file of keyframes is a few kilobytes. */
export const MAX_TEXT_LENGTH = 1_000_000;

type TokenKind = 'word' | 'number' | 'string' | '{' | '}' | '[' | ']';

interface Token {
  readonly kind: TokenKind;
  readonly text: string;
  readonly line: number;
}

class ParseError extends Error {
  constructor(
    message: string,
    readonly line: number,
  ) {
    super(message);
  }
}

const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;
/** VRML identifiers: no control characters, spaces, quotes, #, commas, periods, brackets, braces or backslash; not starting with a digit, + or −. */
const IDENTIFIER = /^[^\x00-\x20"'#,.[\]\\{}\x7f0-9+-][^\x00-\x20"'#,.[\]\\{}\x7f]*$/;

/** Splits VRML text into tokens. Commas count as white space, # starts a comment to the line's end. */
function tokenize(text: string): Token[] {
  const tokens: Token[] = [];
  let line = 1;
  let i = 0;
  const n = text.length;
  while (i < n) {
    const c = text[i]!;
    if (c === '\n') {
      line++;
      i++;
    } else if (c === ' ' || c === '\t' || c === '\r' || c === ',' || c === '\f' || c === '\v') {
      i++;
    } else if (c === '#') {
      while (i < n && text[i] !== '\n') i++;
    } else if (c === '{' || c === '}' || c === '[' || c === ']') {
      tokens.push({ kind: c, text: c, line });
      i++;
    } else if (c === '"') {
      const start = line;
      let value = '';
      i++;
      while (i < n && text[i] !== '"') {
        if (text[i] === '\\' && i + 1 < n) i++;
        if (text[i] === '\n') line++;
        value += text[i];
        i++;
      }
      if (i >= n) throw new ParseError('a string that starts here is never closed with "', start);
      i++;
      tokens.push({ kind: 'string', text: value, line: start });
    } else {
      let j = i;
      while (j < n && !/[\s,#{}[\]"]/.test(text[j]!)) j++;
      const word = text.slice(i, j);
      const kind: TokenKind = NUMBER.test(word) ? 'number' : 'word';
      if (kind === 'word' && !IDENTIFIER.test(word)) {
        throw new ParseError(`expected a number or a name, got ${quoteToken(word)}`, line);
      }
      tokens.push({ kind, text: word, line });
      i = j;
    }
  }
  return tokens;
}

function quoteToken(text: string): string {
  const short = text.length > 24 ? `${text.slice(0, 24)}…` : text;
  return `“${short}”`;
}

const NODE_TYPES = { OrientationInterpolator: 4, PositionInterpolator: 3 } as const;
type NodeType = keyof typeof NODE_TYPES;

class Parser {
  private at = 0;

  constructor(
    private readonly tokens: readonly Token[],
    private readonly lastLine: number,
  ) {}

  private peek(): Token | undefined {
    return this.tokens[this.at];
  }

  private next(expected: string): Token {
    const token = this.tokens[this.at++];
    if (!token) throw new ParseError(`expected ${expected}, but the text ends`, this.lastLine);
    return token;
  }

  private expect(kind: TokenKind, expected: string): Token {
    const token = this.next(expected);
    if (token.kind !== kind) throw new ParseError(`expected ${expected}, got ${quoteToken(token.text)}`, token.line);
    return token;
  }

  parseFile(): Track[] {
    const tracks: Track[] = [];
    while (this.peek()) {
      const token = this.peek()!;
      if (token.kind === 'word' && token.text === 'PROFILE') {
        this.at++;
        this.expect('word', 'a profile name after PROFILE');
      } else if (token.kind === 'word' && token.text === 'COMPONENT') {
        this.at++;
        this.expect('word', 'a component name and level after COMPONENT, such as Interpolation:1');
      } else if (token.kind === 'word' && token.text === 'META') {
        this.at++;
        this.expect('string', 'a quoted META name');
        this.expect('string', 'a quoted META value');
      } else {
        tracks.push(this.parseNode());
      }
    }
    if (tracks.length === 0) {
      throw new ParseError('expected an OrientationInterpolator or PositionInterpolator node, but found none', this.lastLine);
    }
    return tracks;
  }

  private parseNode(): Track {
    let name: string | null = null;
    let token = this.next('an OrientationInterpolator or PositionInterpolator node');
    if (token.kind === 'word' && token.text === 'DEF') {
      name = this.expect('word', 'a name after DEF').text;
      token = this.next(`an interpolator node after DEF ${name}`);
    }
    if (token.kind !== 'word' || !(token.text in NODE_TYPES)) {
      throw new ParseError(`expected OrientationInterpolator or PositionInterpolator, got ${quoteToken(token.text)}`, token.line);
    }
    const type = token.text as NodeType;
    const nodeLine = token.line;
    this.expect('{', `“{” after ${type}`);
    let keys: { values: number[]; line: number } | null = null;
    let keyValues: { values: number[]; line: number; lines: number[] } | null = null;
    for (;;) {
      const field = this.next(`a field (key, keyValue) or “}” to close ${type}`);
      if (field.kind === '}') break;
      if (field.kind !== 'word') throw new ParseError(`expected a field name (key or keyValue), got ${quoteToken(field.text)}`, field.line);
      if (field.text === 'key' || field.text === 'keyValue') {
        if ((field.text === 'key' ? keys : keyValues) !== null) {
          throw new ParseError(`${field.text} is given twice in this ${type}`, field.line);
        }
        const numbers = this.parseNumbers(field.text);
        if (field.text === 'key') keys = { values: numbers.values, line: field.line };
        else keyValues = { values: numbers.values, line: field.line, lines: numbers.lines };
      } else if (field.text === 'metadata') {
        throw new ParseError('metadata nodes are not supported here; remove the metadata field', field.line);
      } else {
        throw new ParseError(`expected a field name (key or keyValue), got ${quoteToken(field.text)}`, field.line);
      }
    }
    if (!keys) throw new ParseError(`this ${type} has no key field`, nodeLine);
    if (!keyValues) throw new ParseError(`this ${type} has no keyValue field`, nodeLine);
    return buildTrack(type, name, nodeLine, keys, keyValues);
  }

  /** An MF field: numbers in [ ], or a single number without brackets. */
  private parseNumbers(field: string): { values: number[]; lines: number[] } {
    const values: number[] = [];
    const lines: number[] = [];
    const first = this.next(`“[” or a number after ${field}`);
    if (first.kind === 'number') return { values: [toNumber(first)], lines: [first.line] };
    if (first.kind !== '[') throw new ParseError(`expected “[” or a number after ${field}, got ${quoteToken(first.text)}`, first.line);
    for (;;) {
      const token = this.next(`a number or “]” to close ${field}`);
      if (token.kind === ']') break;
      if (token.kind !== 'number') throw new ParseError(`expected a number in ${field}, got ${quoteToken(token.text)}`, token.line);
      values.push(toNumber(token));
      lines.push(token.line);
    }
    return { values, lines };
  }
}

function toNumber(token: Token): number {
  const value = Number(token.text);
  if (!Number.isFinite(value)) throw new ParseError(`the number ${quoteToken(token.text)} is too large`, token.line);
  return value;
}

function buildTrack(
  type: NodeType,
  name: string | null,
  line: number,
  keys: { values: number[]; line: number },
  keyValues: { values: number[]; line: number; lines: number[] },
): Track {
  const width = NODE_TYPES[type];
  const what = type === 'OrientationInterpolator' ? 'an axis and an angle (x y z θ)' : 'a position (x y z)';
  if (keyValues.values.length % width !== 0) {
    throw new ParseError(
      `keyValue holds ${keyValues.values.length} numbers, which is not a whole number of values: each is ${what}, ${width} numbers`,
      keyValues.lines[keyValues.lines.length - 1] ?? keyValues.line,
    );
  }
  const count = keyValues.values.length / width;
  if (count !== keys.values.length) {
    throw new ParseError(`key has ${keys.values.length} entries but keyValue has ${count} values; they must match`, keyValues.line);
  }
  for (let i = 1; i < keys.values.length; i++) {
    if (!(keys.values[i]! > keys.values[i - 1]!)) {
      throw new ParseError(`keys must increase: key ${i + 1} (${keys.values[i]}) is not after key ${i} (${keys.values[i - 1]})`, keys.line);
    }
  }
  const v = keyValues.values;
  if (type === 'PositionInterpolator') {
    const values = Array.from({ length: count }, (_, i) => ({ x: v[3 * i]!, y: v[3 * i + 1]!, z: v[3 * i + 2]! }));
    return { kind: 'position', name, keys: keys.values, values, line };
  }
  const values = Array.from({ length: count }, (_, i) => {
    const [x, y, z, angle] = [v[4 * i]!, v[4 * i + 1]!, v[4 * i + 2]!, v[4 * i + 3]!];
    if (x === 0 && y === 0 && z === 0) {
      throw new ParseError(`keyValue ${i + 1} has the zero axis (0 0 0), which names no direction to turn about`, keyValues.lines[4 * i] ?? keyValues.line);
    }
    return fromAxisAngle({ x, y, z }, angle);
  });
  return { kind: 'orientation', name, keys: keys.values, values, line };
}

/** Reads every interpolator node in the text. Never throws: errors come back with their line. */
export function parseInterpolators(text: string): ParseResult {
  if (typeof text !== 'string') return { ok: false, error: `expected text, got ${typeof text}`, line: 0 };
  if (text.length > MAX_TEXT_LENGTH) {
    return { ok: false, error: `the text is ${text.length} characters long; at most ${MAX_TEXT_LENGTH} are read`, line: 0 };
  }
  const lastLine = text.split('\n').length;
  try {
    return { ok: true, tracks: new Parser(tokenize(text), lastLine).parseFile() };
  } catch (error) {
    if (error instanceof ParseError) return { ok: false, error: `line ${error.line}: ${error.message}`, line: error.line };
    return { ok: false, error: `the text could not be read: ${String(error)}`, line: 0 };
  }
}

export type TextImport =
  | { readonly ok: true; readonly input: SceneInput; readonly summary: string; readonly line: number }
  | { readonly ok: false; readonly error: string; readonly line: number };

/**
 * The scene change an import makes: the first OrientationInterpolator's keys become the
 * keyframes (the playhead goes to the first); PositionInterpolators are read and checked,
 * but the lab animates orientations only, so the summary says they were left out.
 */
export function importFromText(text: string): TextImport {
  const parsed = parseInterpolators(text);
  if (!parsed.ok) return parsed;
  const orientations = parsed.tracks.filter((t): t is OrientationTrack => t.kind === 'orientation');
  const track = orientations[0];
  if (!track) {
    return { ok: false, error: `line ${parsed.tracks[0]!.line}: expected an OrientationInterpolator; only PositionInterpolators were found`, line: parsed.tracks[0]!.line };
  }
  if (track.keys.length < MIN_KEYS || track.keys.length > MAX_KEYS) {
    return { ok: false, error: `line ${track.line}: the lab needs ${MIN_KEYS} to ${MAX_KEYS} keys, this interpolator has ${track.keys.length}`, line: track.line };
  }
  const input: SceneInput = {
    keyframes: track.keys.map((time, i) => {
      const q = track.values[i]!;
      return { time, q: { w: q.w, x: q.x, y: q.y, z: q.z } };
    }),
    time: track.keys[0]!,
  };
  const label = track.name ? `OrientationInterpolator ${track.name}` : 'the OrientationInterpolator';
  const skipped = parsed.tracks.length - 1;
  const rest = skipped === 0 ? '' : ` (${skipped} more interpolator${skipped === 1 ? '' : 's'} read and left out: the lab animates one orientation track)`;
  return { ok: true, input, summary: `Imported ${label}: ${track.keys.length} keys${rest}`, line: track.line };
}

export type TextFormat = 'vrml' | 'x3d';

const HEADERS: Readonly<Record<TextFormat, string>> = {
  vrml: '#VRML V2.0 utf8',
  x3d: '#X3D V3.3 utf8\nPROFILE Interchange',
};

/**
 * The rotation as a VRML keyValue (x, y, z, θ) with θ in [0, 2π], so that q and −q stay apart:
 * q = [cos θ/2, n sin θ/2] with θ/2 = atan2(|v|, w) ∈ [0, π].
 */
export function toVrmlRotation(q: Quat): [number, number, number, number] {
  const s = Math.hypot(q.x, q.y, q.z);
  if (s === 0) return [0, 0, 1, q.w < 0 ? 2 * Math.PI : 0];
  return [q.x / s, q.y / s, q.z / s, 2 * Math.atan2(s, q.w)];
}

/** Shortest text that reads back as the same double ("-0" written as "0"). */
function num(value: number): string {
  return Object.is(value, -0) ? '0' : String(value);
}

/** The scene's keyframes as an OrientationInterpolator, in VRML97 or X3D classic encoding. */
export function exportInterpolatorText(scene: Scene, format: TextFormat = 'vrml', name = 'OI'): string {
  const euler = `${scene.frame} ${scene.order}`;
  const lines = [
    HEADERS[format],
    '# Exported by Gimbal Lab. key: time in seconds; keyValue: axis x y z and angle in radians.',
    `DEF ${name} OrientationInterpolator {`,
    `  key [ ${scene.keyframes.map((k) => num(k.time)).join(', ')} ]`,
    '  keyValue [',
    ...scene.keyframes.map((k, i) => {
      const value = toVrmlRotation(k.q).map(num).join(' ');
      const angles = k.euler.map((a) => `${+a.toFixed(3)}°`).join(', ');
      const comma = i < scene.keyframes.length - 1 ? ',' : '';
      return `    ${value}${comma}  # t = ${num(k.time)} s, Euler ${euler} (${angles})`;
    }),
    '  ]',
    '}',
    '',
  ];
  return lines.join('\n');
}
