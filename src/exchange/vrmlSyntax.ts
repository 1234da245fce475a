// The classic (curly-brace) encoding of VRML97 and X3D, read into a SceneGraph: nodes with
// DEF/USE, fields, ROUTE, PROTO (interface, body and IS connections, each body with its own DEF
// names and ROUTEs: protoExpand.ts expands the instances), EXTERNPROTO, EXPORT/IMPORT, and X3D's PROFILE,
// COMPONENT, META and UNIT statements. Field types are not known here (they belong to the
// node types), so a value is read by its shape: numbers, strings and words in a row, a
// bracketed list, or a node. That is enough to walk past any node, known or not.
//
//   #VRML V2.0 utf8
//   DEF Clock TimeSensor { cycleInterval 4 loop TRUE }
//   DEF OI OrientationInterpolator { key [ 0 1 ] keyValue [ 0 0 1 0, 0 -1 0 1.570796 ] }
//   ROUTE Clock.fraction_changed TO OI.set_fraction
//
// Commas count as white space; # starts a comment to the line's end.
import {
  firstInterpolatorIn, MAX_FIELD_VALUES, MAX_NESTING, MAX_TEXT_LENGTH, ParseError, quoteToken,
  type Atom, type Encoding, type GraphField, type GraphNode, type GraphRoute, type IsConnection, type ProtoFieldDeclaration,
  type Prototype, type SceneGraph,
} from './sceneGraph';
import { t } from '../i18n';
import { problem, type ImportProblem } from '../text/importProblem';

/** "expected …, got “token”": what the parser expected (a problem of its own) and the token it found. */
const got = (expected: ImportProblem, token: string): ImportProblem => problem('vrml.got', { got: quoteToken(token) }, { what: expected });

type TokenKind = 'word' | 'number' | 'string' | '{' | '}' | '[' | ']';

interface Token {
  readonly kind: TokenKind;
  readonly text: string;
  readonly line: number;
}

const NUMBER = /^[+-]?(?:0[xX][0-9a-fA-F]+|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)$/;
/** VRML identifiers: no control characters, spaces, quotes, #, commas, periods, brackets, braces or backslash; not starting with a digit, + or −. */
const IDENTIFIER_PART = '[^\\x00-\\x20"\'#,.[\\]\\\\{}\\x7f0-9+-][^\\x00-\\x20"\'#,.[\\]\\\\{}\\x7f]*';
const IDENTIFIER = new RegExp(`^${IDENTIFIER_PART}$`);
/** A node and field, as ROUTE, IMPORT and EXPORT write them: Clock.fraction_changed. */
const DOTTED = new RegExp(`^${IDENTIFIER_PART}\\.${IDENTIFIER_PART}$`);

/** Field declarations of Script nodes and prototypes, VRML97 and X3D spellings. */
const DECLARATIONS = new Set(['field', 'exposedField', 'eventIn', 'eventOut', 'initializeOnly', 'inputOutput', 'inputOnly', 'outputOnly']);
const DECLARATIONS_WITH_VALUE = new Set(['field', 'exposedField', 'initializeOnly', 'inputOutput']);
const VALUE_WORDS = new Set(['TRUE', 'FALSE', 'NULL']);

function isDelimiter(code: number): boolean {
  // white space, comma, #, braces, brackets, double quote
  return code <= 32 || code === 44 || code === 35 || code === 123 || code === 125 || code === 91 || code === 93 || code === 34 || code === 127;
}

/** Digits with at most one point (the common case, checked without a regular expression). */
function isPlainNumber(word: string): boolean {
  let point = false;
  let digits = false;
  for (let k = word.charCodeAt(0) === 45 ? 1 : 0; k < word.length; k++) {
    const c = word.charCodeAt(k);
    if (c >= 48 && c <= 57) digits = true;
    else if (c === 46 && !point) point = true;
    else return false;
  }
  return digits;
}

/**
 * Splits classic-encoding text into tokens, on demand: the parser asks for the next few, so a
 * text that goes wrong early (too deep, a stray character) is refused without reading the rest.
 */
class Lexer {
  readonly tokens: Token[] = [];
  private i = 0;
  private line = 1;

  constructor(private readonly text: string) {}

  /** Reads until `count` tokens exist or the text ends; returns whether they do. */
  fill(count: number): boolean {
    const text = this.text;
    const n = text.length;
    while (this.tokens.length < count && this.i < n) {
      const i = this.i;
      const code = text.charCodeAt(i);
      if (code === 10) {
        this.line++;
        this.i++;
      } else if (code <= 32 || code === 44) {
        this.i++;
      } else if (code === 35) {
        const end = text.indexOf('\n', i);
        this.i = end < 0 ? n : end;
      } else if (code === 123 || code === 125 || code === 91 || code === 93) {
        const c = text[i] as '{' | '}' | '[' | ']';
        this.tokens.push({ kind: c, text: c, line: this.line });
        this.i++;
      } else if (code === 34) {
        this.string();
      } else {
        let j = i;
        while (j < n && !isDelimiter(text.charCodeAt(j))) j++;
        const word = text.slice(i, j);
        // Numbers start with a digit, a sign or a point; names never do.
        const numeric = (code >= 48 && code <= 57) || code === 43 || code === 45 || code === 46;
        if (numeric ? isPlainNumber(word) || NUMBER.test(word) : IDENTIFIER.test(word) || DOTTED.test(word)) {
          this.tokens.push({ kind: numeric ? 'number' : 'word', text: word, line: this.line });
        } else {
          throw new ParseError(got(problem('vrml.what.numberOrName'), word), this.line);
        }
        this.i = j;
      }
    }
    return this.tokens.length >= count;
  }

  private string(): void {
    const text = this.text;
    const n = text.length;
    const start = this.line;
    const parts: string[] = [];
    let i = this.i + 1;
    let from = i;
    while (i < n && text.charCodeAt(i) !== 34) {
      if (text.charCodeAt(i) === 92 && i + 1 < n) {
        parts.push(text.slice(from, i));
        i++;
        from = i;
      }
      if (text.charCodeAt(i) === 10) this.line++;
      i++;
    }
    if (i >= n) throw new ParseError(problem('vrml.string'), start);
    parts.push(text.slice(from, i));
    this.tokens.push({ kind: 'string', text: parts.join(''), line: start });
    this.i = i + 1;
  }
}

interface MutableNode {
  type: string;
  def: string | null;
  line: number;
  fields: Map<string, GraphField>;
  children: GraphNode[];
  is?: Map<string, IsConnection>;
}

/** What DEF names, ROUTEs and prototypes belong to: the file, or one prototype's body. */
interface Scope {
  readonly defs: Map<string, GraphNode>;
  readonly routes: GraphRoute[];
  readonly protos: Prototype[];
}

const newScope = (): Scope => ({ defs: new Map(), routes: [], protos: [] });

class ClassicParser {
  private at = 0;
  private depth = 0;
  private readonly file: Scope = newScope();
  private scope: Scope = this.file;
  private readonly skipped: string[] = [];
  private angleUnit = 1;

  private readonly tokens: Token[];

  constructor(
    private readonly lexer: Lexer,
    private readonly lastLine: number,
    private readonly encoding: Encoding,
  ) {
    this.tokens = lexer.tokens;
  }

  private peek(offset = 0): Token | undefined {
    this.lexer.fill(this.at + offset + 1);
    return this.tokens[this.at + offset];
  }

  private next(expected: ImportProblem): Token {
    this.lexer.fill(this.at + 1);
    const token = this.tokens[this.at++];
    if (!token) throw new ParseError(problem('vrml.ends', {}, { what: expected }), this.lastLine);
    return token;
  }

  private expect(kind: TokenKind, expected: ImportProblem): Token {
    const token = this.next(expected);
    if (token.kind !== kind) throw new ParseError(got(expected, token.text), token.line);
    return token;
  }

  private name(expected: ImportProblem): Token {
    const token = this.expect('word', expected);
    if (!IDENTIFIER.test(token.text)) throw new ParseError(got(expected, token.text), token.line);
    return token;
  }

  private deeper(line: number): void {
    if (++this.depth > MAX_NESTING) throw new ParseError(problem('vrml.deep', { max: MAX_NESTING }), line);
  }

  parseFile(): SceneGraph {
    const roots: GraphNode[] = [];
    while (this.peek()) this.statement(roots, true);
    const { routes, defs, protos } = this.file;
    return { encoding: this.encoding, roots, routes, defs, angleUnit: this.angleUnit, skipped: this.skipped, prototypes: protos };
  }

  /** One statement: a node (added to `into`), a ROUTE, a prototype, or an X3D header statement. */
  private statement(into: GraphNode[], topLevel: boolean): void {
    const token = this.peek()!;
    if (token.kind === 'word') {
      switch (token.text) {
        case 'ROUTE':
          this.route();
          return;
        case 'PROTO':
        case 'EXTERNPROTO':
          this.prototype();
          return;
      }
      if (topLevel) {
        switch (token.text) {
          case 'PROFILE':
            this.at++;
            this.name(problem('vrml.what.profile'));
            return;
          case 'COMPONENT':
            this.component();
            return;
          case 'META':
            this.at++;
            this.expect('string', problem('vrml.what.meta', { part: 'name' }));
            this.expect('string', problem('vrml.what.meta', { part: 'value' }));
            return;
          case 'UNIT':
            this.unit();
            return;
          case 'EXPORT':
            this.at++;
            this.name(problem('vrml.what.export'));
            if (this.peek()?.text === 'AS') {
              this.at++;
              this.name(problem('vrml.what.nameAfter', { word: 'AS' }));
            }
            return;
          case 'IMPORT':
            this.at++;
            this.dotted(problem('vrml.what.import'));
            if (this.peek()?.text === 'AS') {
              this.at++;
              this.name(problem('vrml.what.nameAfter', { word: 'AS' }));
            }
            this.skipped.push(t('vrml.skippedImport'));
            return;
        }
      }
    }
    const node = this.node(problem('vrml.what.node'));
    if (node) into.push(node);
  }

  /** COMPONENT Name:level, with or without spaces around the colon (X_ITE writes “Scripting : 1”). */
  private component(): void {
    this.at++;
    const name = this.name(problem('vrml.what.component'));
    if (/:\d+$/.test(name.text)) return;
    if (!name.text.endsWith(':')) {
      const colon = this.peek();
      if (colon?.kind !== 'word' || !colon.text.startsWith(':')) return; // no level: the component's whole
      this.at++;
      if (/^:\d+$/.test(colon.text)) return;
      if (colon.text !== ':') throw new ParseError(got(problem('vrml.what.level'), colon.text.slice(1)), colon.line);
    }
    const level = this.next(problem('vrml.what.level'));
    if (level.kind !== 'number') throw new ParseError(got(problem('vrml.what.level'), level.text), level.line);
  }

  private unit(): void {
    this.at++;
    const category = this.name(problem('vrml.what.unitCategory'));
    this.name(problem('vrml.what.unitName'));
    const factor = this.next(problem('vrml.what.factor'));
    if (factor.kind !== 'number') throw new ParseError(got(problem('vrml.what.factor'), factor.text), factor.line);
    const value = toNumber(factor);
    if (!(value > 0)) throw new ParseError(problem('vrml.factor', { got: factor.text }), factor.line);
    if (category.text === 'angle') this.angleUnit = value;
  }

  private dotted(expected: ImportProblem): [string, string, number] {
    const token = this.expect('word', expected);
    if (!DOTTED.test(token.text)) throw new ParseError(got(expected, token.text), token.line);
    const dot = token.text.indexOf('.');
    return [token.text.slice(0, dot), token.text.slice(dot + 1), token.line];
  }

  private route(): void {
    const line = this.next(problem('vrml.what.word', { word: 'ROUTE' })).line;
    const [fromNode, fromField] = this.dotted(problem('vrml.what.routeFrom'));
    const to = this.expect('word', problem('vrml.what.to'));
    if (to.text !== 'TO') throw new ParseError(got(problem('vrml.what.to'), to.text), to.line);
    const [toNode, toField] = this.dotted(problem('vrml.what.routeTo'));
    this.scope.routes.push({ fromNode, fromField, toNode, toField, line });
  }

  /**
   * PROTO name [ interface ] { body } and EXTERNPROTO name [ interface ] url. The body is read
   * in a scope of its own (its DEF names, ROUTEs and prototypes belong to it); its fields may
   * be connected to the interface with IS. An EXTERNPROTO's definition is in another file.
   */
  private prototype(): void {
    const token = this.next(problem('vrml.what.word', { word: 'PROTO' }));
    const keyword = token.text;
    const external = keyword === 'EXTERNPROTO';
    const name = this.name(problem('vrml.what.nameAfter', { word: keyword })).text;
    const fields = this.protoInterface(keyword, name);
    let body: GraphNode[] = [];
    let inner = newScope();
    if (!external) {
      const open = this.expect('{', problem('vrml.what.protoBody', { name }));
      this.deeper(open.line);
      const outer = this.scope;
      this.scope = inner;
      for (;;) {
        const next = this.peek();
        if (!next) throw new ParseError(problem('vrml.protoOpen', { name }), open.line);
        if (next.kind === '}') {
          this.at++;
          break;
        }
        this.statement(body, false);
      }
      this.scope = outer;
      this.depth--;
    } else if (this.peek()?.kind === '[') {
      this.skipBalanced('[', ']', problem('vrml.what.urls', { name }));
      body = [];
      inner = newScope();
    } else {
      this.expect('string', problem('vrml.what.url', { name }));
    }
    const interpolator = firstInterpolatorIn([...body, ...inner.protos.flatMap((p) => p.body)]);
    this.scope.protos.push({
      keyword, name, line: token.line, external,
      interpolator: interpolator ? { type: interpolator.type, line: interpolator.line } : null,
      fields, body, routes: inner.routes, defs: inner.defs, protos: inner.protos,
    });
  }

  /** [ field SFTime rate 1  eventIn SFFloat set_fraction … ]: a PROTO's fields have defaults, an EXTERNPROTO's do not. */
  private protoInterface(keyword: string, name: string): ProtoFieldDeclaration[] {
    const open = this.expect('[', problem('vrml.what.fieldList', { keyword, name }));
    const fields: ProtoFieldDeclaration[] = [];
    const seen = new Set<string>();
    for (;;) {
      const token = this.next(problem('vrml.what.declaration', { keyword, name }));
      if (token.kind === ']') break;
      if (token.kind !== 'word' || !DECLARATIONS.has(token.text)) {
        throw new ParseError(problem('vrml.declaration', { keyword, name, line: open.line, got: quoteToken(token.text) }), token.line);
      }
      const type = this.name(problem('vrml.what.fieldType', { after: token.text, example: 'SFRotation' })).text;
      const field = this.name(problem('vrml.what.fieldName'));
      if (seen.has(field.text)) throw new ParseError(problem('vrml.twice', { field: field.text, keyword, name }), field.line);
      seen.add(field.text);
      let value: GraphField | null = null;
      if (keyword === 'PROTO' && DECLARATIONS_WITH_VALUE.has(token.text)) {
        // A default's nodes are copied into each instance; their DEF names are their own.
        const outer = this.scope;
        this.scope = newScope();
        value = this.fieldValue(field, `${keyword} ${name}`, []);
        this.scope = outer;
      }
      fields.push({ access: token.text, type, name: field.text, line: field.line, value });
    }
    return fields;
  }

  /** Skips from an opening token to its matching close, counting (not recursing), so any depth is cheap. */
  private skipBalanced(open: TokenKind, close: TokenKind, what: ImportProblem): void {
    const first = this.expect(open, problem('vrml.what.open', { open }, { what }));
    let depth = 1;
    while (depth > 0) {
      this.lexer.fill(this.at + 1);
      const token = this.tokens[this.at++];
      if (!token) throw new ParseError(problem('vrml.unclosed', { close }, { what }), first.line);
      if (token.kind === open) depth++;
      else if (token.kind === close) depth--;
    }
  }

  /** DEF name Type { … }, USE name, Type { … }, or NULL (returned as null). */
  private node(expected: ImportProblem): GraphNode | null {
    let token = this.next(expected);
    if (token.kind === 'word' && token.text === 'NULL') return null;
    if (token.kind === 'word' && token.text === 'USE') {
      const name = this.name(problem('vrml.what.use'));
      const node = this.scope.defs.get(name.text);
      if (!node) {
        throw new ParseError(problem('vrml.use', { name: name.text, inProto: this.scope === this.file ? 'no' : 'yes' }), name.line);
      }
      return node;
    }
    let def: string | null = null;
    if (token.kind === 'word' && token.text === 'DEF') {
      def = this.name(problem('vrml.what.nameAfter', { word: 'DEF' })).text;
      token = this.next(problem('vrml.what.nodeAfterDef', { def }));
    }
    if (token.kind !== 'word' || !IDENTIFIER.test(token.text) || this.peek()?.kind !== '{') {
      throw new ParseError(problem('vrml.nodeGot', { got: quoteToken(token.text) }, { what: def ? problem('vrml.what.nodeAfterDef', { def }) : expected }), token.line);
    }
    const node = this.nodeBody(token.text, def, token.line);
    if (def !== null) this.scope.defs.set(def, node);
    return node;
  }

  private nodeBody(type: string, def: string | null, line: number): GraphNode {
    this.deeper(line);
    this.expect('{', problem('vrml.what.openAfter', { type }));
    const node: MutableNode = { type, def, line, fields: new Map(), children: [] };
    for (;;) {
      const token = this.peek();
      if (!token) throw new ParseError(problem('vrml.ends', {}, { what: problem('vrml.what.close', { type }) }), this.lastLine);
      if (token.kind === '}') {
        this.at++;
        break;
      }
      if (token.kind !== 'word') throw new ParseError(got(problem('vrml.what.fieldIn', { type }), token.text), token.line);
      if (token.text === 'ROUTE' || token.text === 'PROTO' || token.text === 'EXTERNPROTO') {
        this.statement(node.children, false);
        continue;
      }
      this.at++;
      if (DECLARATIONS.has(token.text)) {
        this.declaration(token, node);
        continue;
      }
      if (!IDENTIFIER.test(token.text)) throw new ParseError(got(problem('vrml.what.fieldIn', { type }), token.text), token.line);
      if (node.fields.has(token.text) || node.is?.has(token.text)) throw new ParseError(problem('vrml.given', { field: token.text, type }), token.line);
      if (this.peek()?.text === 'IS') {
        this.connect(node, token);
        continue;
      }
      node.fields.set(token.text, this.fieldValue(token, type, node.children));
    }
    this.depth--;
    return node;
  }

  /** nodeField IS protoField: only inside a prototype's body. */
  private connect(node: MutableNode, field: Token): void {
    const is = this.next(problem('vrml.what.word', { word: 'IS' }));
    if (this.scope === this.file) throw new ParseError(problem('vrml.isOutside', { field: field.text }), is.line);
    const protoField = this.name(problem('vrml.what.isField'));
    (node.is ??= new Map()).set(field.text, { protoField: protoField.text, line: protoField.line });
  }

  /** field SFFloat speed 1 (Scripts, shaders): the type and name, then a value where one belongs. */
  private declaration(keyword: Token, node: MutableNode): void {
    this.name(problem('vrml.what.fieldType', { after: keyword.text, example: 'SFFloat' }));
    const name = this.name(problem('vrml.what.fieldName'));
    if (this.peek()?.text === 'IS') {
      this.connect(node, name);
      return;
    }
    if (!DECLARATIONS_WITH_VALUE.has(keyword.text)) return;
    if (!node.fields.has(name.text)) node.fields.set(name.text, this.fieldValue(name, node.type, node.children));
    else this.fieldValue(name, node.type, node.children);
  }

  /** A field's value, by its shape. Nodes inside it are also added to `children`. */
  private fieldValue(field: Token, type: string, children: GraphNode[]): GraphField {
    const atoms: Atom[] = [];
    const nodes: GraphNode[] = [];
    const start = this.peek();
    if (!start) throw new ParseError(problem('vrml.ends', {}, { what: problem('vrml.what.valueFor', { field: field.text }) }), this.lastLine);
    const addNode = (node: GraphNode | null) => {
      if (!node) return;
      nodes.push(node);
      children.push(node);
    };
    if (start.kind === '[') {
      this.at++;
      this.deeper(start.line);
      for (;;) {
        const token = this.peek();
        if (!token) throw new ParseError(problem('vrml.ends', {}, { what: problem('vrml.what.valueClose', { field: field.text }) }), this.lastLine);
        if (token.kind === ']') {
          this.at++;
          break;
        }
        if (token.kind === 'number' || token.kind === 'string' || (token.kind === 'word' && VALUE_WORDS.has(token.text) && token.text !== 'NULL')) {
          if (atoms.length >= MAX_FIELD_VALUES) throw new ParseError(problem('vrml.tooMany', { field: field.text, max: MAX_FIELD_VALUES }), token.line);
          atoms.push(token as Atom);
          this.at++;
        } else if (token.kind === 'word' && (token.text === 'ROUTE' || token.text === 'PROTO' || token.text === 'EXTERNPROTO')) {
          this.statement(children, false);
        } else if (token.kind === 'word') {
          addNode(this.node(problem('vrml.what.valueIn', { field: field.text })));
        } else {
          throw new ParseError(got(problem('vrml.what.valueIn', { field: field.text }), token.text), token.line);
        }
      }
      this.depth--;
    } else if (start.kind === 'number' || start.kind === 'string') {
      while (this.peek()?.kind === 'number' || this.peek()?.kind === 'string') {
        if (atoms.length >= MAX_FIELD_VALUES) throw new ParseError(problem('vrml.tooMany', { field: field.text, max: MAX_FIELD_VALUES }), start.line);
        atoms.push(this.tokens[this.at++]! as Atom);
      }
    } else if (start.kind === 'word' && (start.text === 'TRUE' || start.text === 'FALSE')) {
      atoms.push({ kind: 'word', text: start.text, line: start.line });
      this.at++;
    } else if (start.kind === 'word') {
      addNode(this.node(problem('vrml.what.valueFor', { field: field.text })));
    } else {
      throw new ParseError(got(problem('vrml.what.valueForIn', { field: field.text, type }), start.text), start.line);
    }
    return { name: field.text, line: field.line, atoms, nodes };
  }
}

export function toNumber(token: { readonly text: string; readonly line: number }): number {
  const value = token.text.length > 1 && (token.text[1] === 'x' || token.text[1] === 'X' || token.text[2] === 'x' || token.text[2] === 'X') && /^[+-]?0[xX]/.test(token.text)
    ? parseInt(token.text, 16)
    : Number(token.text);
  if (!Number.isFinite(value)) throw new ParseError(problem('vrml.large', { number: quoteToken(token.text) }), token.line);
  return value;
}

/** The encoding a classic-syntax text declares in its first line; null when it has no header. */
function encodingOf(text: string): Encoding {
  const first = text.slice(0, 200).split('\n', 1)[0]!;
  if (/^#VRML V1\.0/.test(first)) {
    throw new ParseError(problem('vrml.v1'), 1);
  }
  if (/^#X3D V/.test(first)) return 'X3D classic';
  return 'VRML97';
}

/** Reads classic-encoding text (VRML97 or X3D). Throws ParseError with the line. */
export function parseClassic(text: string): SceneGraph {
  if (text.length > MAX_TEXT_LENGTH) {
    throw new ParseError(problem('parse.tooLong', { length: text.length, max: MAX_TEXT_LENGTH }), 0);
  }
  const encoding = encodingOf(text);
  let lastLine = 1;
  for (let i = text.indexOf('\n'); i >= 0; i = text.indexOf('\n', i + 1)) lastLine++;
  return new ClassicParser(new Lexer(text), lastLine, encoding).parseFile();
}
