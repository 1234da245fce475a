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
          throw new ParseError(`expected a number or a name, got ${quoteToken(word)}`, this.line);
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
    if (i >= n) throw new ParseError('a string that starts here is never closed with "', start);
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

  private next(expected: string): Token {
    this.lexer.fill(this.at + 1);
    const token = this.tokens[this.at++];
    if (!token) throw new ParseError(`expected ${expected}, but the text ends`, this.lastLine);
    return token;
  }

  private expect(kind: TokenKind, expected: string): Token {
    const token = this.next(expected);
    if (token.kind !== kind) throw new ParseError(`expected ${expected}, got ${quoteToken(token.text)}`, token.line);
    return token;
  }

  private name(expected: string): Token {
    const token = this.expect('word', expected);
    if (!IDENTIFIER.test(token.text)) throw new ParseError(`expected ${expected}, got ${quoteToken(token.text)}`, token.line);
    return token;
  }

  private deeper(line: number): void {
    if (++this.depth > MAX_NESTING) throw new ParseError(`nodes and lists are nested more than ${MAX_NESTING} deep here`, line);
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
            this.name('a profile name after PROFILE, such as Interchange');
            return;
          case 'COMPONENT':
            this.component();
            return;
          case 'META':
            this.at++;
            this.expect('string', 'a quoted META name');
            this.expect('string', 'a quoted META value');
            return;
          case 'UNIT':
            this.unit();
            return;
          case 'EXPORT':
            this.at++;
            this.name('a DEF name after EXPORT');
            if (this.peek()?.text === 'AS') {
              this.at++;
              this.name('a name after AS');
            }
            return;
          case 'IMPORT':
            this.at++;
            this.dotted('an Inline and the name it exports after IMPORT, such as Robot.Arm');
            if (this.peek()?.text === 'AS') {
              this.at++;
              this.name('a name after AS');
            }
            this.skipped.push('IMPORT (nodes of Inline files are not loaded)');
            return;
        }
      }
    }
    const node = this.node('a node');
    if (node) into.push(node);
  }

  /** COMPONENT Name:level, with or without spaces around the colon (X_ITE writes “Scripting : 1”). */
  private component(): void {
    this.at++;
    const name = this.name('a component name and level after COMPONENT, such as Interpolation:1');
    if (/:\d+$/.test(name.text)) return;
    if (!name.text.endsWith(':')) {
      const colon = this.peek();
      if (colon?.kind !== 'word' || !colon.text.startsWith(':')) return; // no level: the component's whole
      this.at++;
      if (/^:\d+$/.test(colon.text)) return;
      if (colon.text !== ':') throw new ParseError(`expected a component level after the colon, such as 1, got ${quoteToken(colon.text.slice(1))}`, colon.line);
    }
    const level = this.next('a component level after the colon, such as 1');
    if (level.kind !== 'number') throw new ParseError(`expected a component level after the colon, such as 1, got ${quoteToken(level.text)}`, level.line);
  }

  private unit(): void {
    this.at++;
    const category = this.name('a unit category after UNIT, such as angle');
    this.name('a unit name, such as degree');
    const factor = this.next('the unit’s conversion factor');
    if (factor.kind !== 'number') throw new ParseError(`expected the unit’s conversion factor, got ${quoteToken(factor.text)}`, factor.line);
    const value = toNumber(factor);
    if (!(value > 0)) throw new ParseError(`a unit’s conversion factor must be positive, got ${factor.text}`, factor.line);
    if (category.text === 'angle') this.angleUnit = value;
  }

  private dotted(expected: string): [string, string, number] {
    const token = this.expect('word', expected);
    if (!DOTTED.test(token.text)) throw new ParseError(`expected ${expected}, got ${quoteToken(token.text)}`, token.line);
    const dot = token.text.indexOf('.');
    return [token.text.slice(0, dot), token.text.slice(dot + 1), token.line];
  }

  private route(): void {
    const line = this.next('ROUTE').line;
    const [fromNode, fromField] = this.dotted('a node and its output after ROUTE, such as Clock.fraction_changed');
    const to = this.expect('word', 'TO between the two ends of a ROUTE');
    if (to.text !== 'TO') throw new ParseError(`expected TO between the two ends of a ROUTE, got ${quoteToken(to.text)}`, to.line);
    const [toNode, toField] = this.dotted('a node and its input after TO, such as OI.set_fraction');
    this.scope.routes.push({ fromNode, fromField, toNode, toField, line });
  }

  /**
   * PROTO name [ interface ] { body } and EXTERNPROTO name [ interface ] url. The body is read
   * in a scope of its own (its DEF names, ROUTEs and prototypes belong to it); its fields may
   * be connected to the interface with IS. An EXTERNPROTO's definition is in another file.
   */
  private prototype(): void {
    const token = this.next('PROTO');
    const keyword = token.text;
    const external = keyword === 'EXTERNPROTO';
    const name = this.name(`a name after ${keyword}`).text;
    const fields = this.protoInterface(keyword, name);
    let body: GraphNode[] = [];
    let inner = newScope();
    if (!external) {
      const open = this.expect('{', `“{” to open the body of PROTO ${name}`);
      this.deeper(open.line);
      const outer = this.scope;
      this.scope = inner;
      for (;;) {
        const next = this.peek();
        if (!next) throw new ParseError(`the body of PROTO ${name} opened here is never closed with “}”`, open.line);
        if (next.kind === '}') {
          this.at++;
          break;
        }
        this.statement(body, false);
      }
      this.scope = outer;
      this.depth--;
    } else if (this.peek()?.kind === '[') {
      this.skipBalanced('[', ']', `the URLs of EXTERNPROTO ${name}`);
      body = [];
      inner = newScope();
    } else {
      this.expect('string', `the URL of EXTERNPROTO ${name}`);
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
    const open = this.expect('[', `“[” to open the field list of ${keyword} ${name}`);
    const fields: ProtoFieldDeclaration[] = [];
    const seen = new Set<string>();
    for (;;) {
      const token = this.next(`a field declaration or “]” in ${keyword} ${name}`);
      if (token.kind === ']') break;
      if (token.kind !== 'word' || !DECLARATIONS.has(token.text)) {
        throw new ParseError(`expected a field declaration (field, exposedField, eventIn, eventOut…) or “]” in ${keyword} ${name} (opened on line ${open.line}), got ${quoteToken(token.text)}`, token.line);
      }
      const type = this.name(`a field type after ${token.text}, such as SFRotation`).text;
      const field = this.name('a field name');
      if (seen.has(field.text)) throw new ParseError(`${field.text} is declared twice in ${keyword} ${name}`, field.line);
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
  private skipBalanced(open: TokenKind, close: TokenKind, what: string): void {
    const first = this.expect(open, `“${open}” to open ${what}`);
    let depth = 1;
    while (depth > 0) {
      this.lexer.fill(this.at + 1);
      const token = this.tokens[this.at++];
      if (!token) throw new ParseError(`${what} opened here is never closed with “${close}”`, first.line);
      if (token.kind === open) depth++;
      else if (token.kind === close) depth--;
    }
  }

  /** DEF name Type { … }, USE name, Type { … }, or NULL (returned as null). */
  private node(expected: string): GraphNode | null {
    let token = this.next(expected);
    if (token.kind === 'word' && token.text === 'NULL') return null;
    if (token.kind === 'word' && token.text === 'USE') {
      const name = this.name('a DEF name after USE');
      const node = this.scope.defs.get(name.text);
      if (!node) {
        const where = this.scope === this.file ? '' : ' in the same prototype body';
        throw new ParseError(`USE ${name.text} names no node: DEF ${name.text} must come before it${where}`, name.line);
      }
      return node;
    }
    let def: string | null = null;
    if (token.kind === 'word' && token.text === 'DEF') {
      def = this.name('a name after DEF').text;
      token = this.next(`a node after DEF ${def}`);
    }
    if (token.kind !== 'word' || !IDENTIFIER.test(token.text) || this.peek()?.kind !== '{') {
      throw new ParseError(`expected ${def ? `a node after DEF ${def}` : expected}, such as Transform { … }, got ${quoteToken(token.text)}`, token.line);
    }
    const node = this.nodeBody(token.text, def, token.line);
    if (def !== null) this.scope.defs.set(def, node);
    return node;
  }

  private nodeBody(type: string, def: string | null, line: number): GraphNode {
    this.deeper(line);
    this.expect('{', `“{” after ${type}`);
    const node: MutableNode = { type, def, line, fields: new Map(), children: [] };
    for (;;) {
      const token = this.peek();
      if (!token) throw new ParseError(`expected a field or “}” to close ${type}, but the text ends`, this.lastLine);
      if (token.kind === '}') {
        this.at++;
        break;
      }
      if (token.kind !== 'word') throw new ParseError(`expected a field name in ${type}, got ${quoteToken(token.text)}`, token.line);
      if (token.text === 'ROUTE' || token.text === 'PROTO' || token.text === 'EXTERNPROTO') {
        this.statement(node.children, false);
        continue;
      }
      this.at++;
      if (DECLARATIONS.has(token.text)) {
        this.declaration(token, node);
        continue;
      }
      if (!IDENTIFIER.test(token.text)) throw new ParseError(`expected a field name in ${type}, got ${quoteToken(token.text)}`, token.line);
      if (node.fields.has(token.text) || node.is?.has(token.text)) throw new ParseError(`${token.text} is given twice in this ${type}`, token.line);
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
    const is = this.next('IS');
    if (this.scope === this.file) throw new ParseError(`${field.text} IS … connects a field to a prototype's interface, so it belongs inside a PROTO's body`, is.line);
    const protoField = this.name('a prototype field after IS');
    (node.is ??= new Map()).set(field.text, { protoField: protoField.text, line: protoField.line });
  }

  /** field SFFloat speed 1 (Scripts, shaders): the type and name, then a value where one belongs. */
  private declaration(keyword: Token, node: MutableNode): void {
    this.name(`a field type after ${keyword.text}, such as SFFloat`);
    const name = this.name('a field name');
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
    if (!start) throw new ParseError(`expected a value for ${field.text}, but the text ends`, this.lastLine);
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
        if (!token) throw new ParseError(`expected a value or “]” to close ${field.text}, but the text ends`, this.lastLine);
        if (token.kind === ']') {
          this.at++;
          break;
        }
        if (token.kind === 'number' || token.kind === 'string' || (token.kind === 'word' && VALUE_WORDS.has(token.text) && token.text !== 'NULL')) {
          if (atoms.length >= MAX_FIELD_VALUES) throw new ParseError(`${field.text} holds more than ${MAX_FIELD_VALUES} values, more than the lab reads`, token.line);
          atoms.push(token as Atom);
          this.at++;
        } else if (token.kind === 'word' && (token.text === 'ROUTE' || token.text === 'PROTO' || token.text === 'EXTERNPROTO')) {
          this.statement(children, false);
        } else if (token.kind === 'word') {
          addNode(this.node(`a value in ${field.text}`));
        } else {
          throw new ParseError(`expected a value in ${field.text}, got ${quoteToken(token.text)}`, token.line);
        }
      }
      this.depth--;
    } else if (start.kind === 'number' || start.kind === 'string') {
      while (this.peek()?.kind === 'number' || this.peek()?.kind === 'string') {
        if (atoms.length >= MAX_FIELD_VALUES) throw new ParseError(`${field.text} holds more than ${MAX_FIELD_VALUES} values, more than the lab reads`, start.line);
        atoms.push(this.tokens[this.at++]! as Atom);
      }
    } else if (start.kind === 'word' && (start.text === 'TRUE' || start.text === 'FALSE')) {
      atoms.push({ kind: 'word', text: start.text, line: start.line });
      this.at++;
    } else if (start.kind === 'word') {
      addNode(this.node(`a value for ${field.text}`));
    } else {
      throw new ParseError(`expected a value for ${field.text} in ${type}, got ${quoteToken(start.text)}`, start.line);
    }
    return { name: field.text, line: field.line, atoms, nodes };
  }
}

export function toNumber(token: { readonly text: string; readonly line: number }): number {
  const value = token.text.length > 1 && (token.text[1] === 'x' || token.text[1] === 'X' || token.text[2] === 'x' || token.text[2] === 'X') && /^[+-]?0[xX]/.test(token.text)
    ? parseInt(token.text, 16)
    : Number(token.text);
  if (!Number.isFinite(value)) throw new ParseError(`the number ${quoteToken(token.text)} is too large`, token.line);
  return value;
}

/** The encoding a classic-syntax text declares in its first line; null when it has no header. */
function encodingOf(text: string): Encoding {
  const first = text.slice(0, 200).split('\n', 1)[0]!;
  if (/^#VRML V1\.0/.test(first)) {
    throw new ParseError('this is VRML 1.0, a different language from VRML97 (#VRML V2.0); convert it to VRML97 or X3D first', 1);
  }
  if (/^#X3D V/.test(first)) return 'X3D classic';
  return 'VRML97';
}

/** Reads classic-encoding text (VRML97 or X3D). Throws ParseError with the line. */
export function parseClassic(text: string): SceneGraph {
  if (text.length > MAX_TEXT_LENGTH) {
    throw new ParseError(`the text is ${text.length} characters long; at most ${MAX_TEXT_LENGTH} are read`, 0);
  }
  const encoding = encodingOf(text);
  let lastLine = 1;
  for (let i = text.indexOf('\n'); i >= 0; i = text.indexOf('\n', i + 1)) lastLine++;
  return new ClassicParser(new Lexer(text), lastLine, encoding).parseFile();
}
