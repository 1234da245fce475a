// The XML encoding of X3D, read into the same SceneGraph as the classic encoding: elements
// are nodes (DEF, USE and containerField attributes aside, each attribute is a field), and
// ROUTE, EXPORT, IMPORT, ProtoDeclare (interface, body and <IS><connect/></IS>, each body with
// its own DEF names and ROUTEs; protoExpand.ts expands the ProtoInstances) and the head's unit
// elements are statements.
//
//   <X3D profile='Interchange' version='3.3'><Scene>
//     <TimeSensor DEF='Clock' cycleInterval='4' loop='true'/>
//     <OrientationInterpolator DEF='OI' key='0 1' keyValue='0 0 1 0, 0 -1 0 1.570796'/>
//     <ROUTE fromNode='Clock' fromField='fraction_changed' toNode='OI' toField='set_fraction'/>
//   </Scene></X3D>
//
// A small XML reader of its own (no DOM: the parsers are pure): elements, attributes, the five
// predefined entities and character references, comments, CDATA, processing instructions and
// a DOCTYPE (whose entity declarations are not expanded, so no "billion laughs").
import {
  firstInterpolatorIn, MAX_NESTING, MAX_TEXT_LENGTH, ParseError, quoteToken,
  type Atom, type GraphField, type GraphNode, type GraphRoute, type IsConnection, type ProtoFieldDeclaration,
  type Prototype, type SceneGraph,
} from './sceneGraph';
import { t } from '../i18n';
import { problem, type ImportProblem } from '../text/importProblem';

interface Element {
  readonly name: string;
  readonly line: number;
  readonly attributes: ReadonlyMap<string, { value: string; line: number }>;
  readonly children: Element[];
}

const NAME = /[A-Za-z_:][\w:.-]*/y;
const ENTITIES: Readonly<Record<string, string>> = { lt: '<', gt: '>', amp: '&', quot: '"', apos: "'" };

class XmlReader {
  private i = 0;
  private line = 1;

  constructor(private readonly text: string) {}

  private fail(message: ImportProblem, line = this.line): never {
    throw new ParseError(message, line);
  }

  /** Advances to `to`, counting lines on the way. */
  private advance(to: number): void {
    for (let k = this.i; k < to; k++) if (this.text.charCodeAt(k) === 10) this.line++;
    this.i = to;
  }

  private skipPast(marker: string, what: 'pi' | 'comment' | 'cdata'): void {
    const end = this.text.indexOf(marker, this.i);
    if (end < 0) this.fail(problem('x3d.skip', { what, marker }));
    this.advance(end + marker.length);
  }

  private skipSpace(): void {
    let k = this.i;
    while (k < this.text.length && this.text.charCodeAt(k) <= 32) k++;
    this.advance(k);
  }

  private readName(what: ImportProblem): string {
    NAME.lastIndex = this.i;
    const match = NAME.exec(this.text);
    if (!match) this.fail(problem('vrml.got', { got: quoteToken(this.text.slice(this.i, this.i + 12)) }, { what }));
    this.i += match[0].length;
    return match[0];
  }

  private decode(raw: string, line: number): string {
    return raw.replace(/&(#x[0-9a-fA-F]+|#\d+|\w+);|&/g, (whole, ref: string | undefined) => {
      if (ref === undefined) this.fail(problem('x3d.amp'), line);
      if (ref.startsWith('#')) {
        const code = ref[1] === 'x' ? parseInt(ref.slice(2), 16) : parseInt(ref.slice(1), 10);
        if (!(code > 0 && code <= 0x10ffff)) this.fail(problem('x3d.charRef', { ref: quoteToken(whole) }), line);
        return String.fromCodePoint(code);
      }
      const value = ENTITIES[ref];
      if (value === undefined) this.fail(problem('x3d.entity', { entity: quoteToken(whole) }), line);
      return value;
    });
  }

  /** Prolog, the root element, and trailing comments. */
  document(): Element {
    let root: Element | null = null;
    for (;;) {
      this.skipSpace();
      if (this.i >= this.text.length) break;
      if (this.text.startsWith('<?', this.i)) this.skipPast('?>', 'pi');
      else if (this.text.startsWith('<!--', this.i)) this.skipPast('-->', 'comment');
      else if (this.text.startsWith('<!DOCTYPE', this.i)) this.doctype();
      else if (this.text.charCodeAt(this.i) === 60) {
        if (root) this.fail(problem('x3d.secondRoot'));
        root = this.element(0);
      } else {
        this.fail(problem('x3d.outside', { text: quoteToken(this.text.slice(this.i, this.i + 20)) }));
      }
    }
    if (!root) this.fail(problem('x3d.noRoot'), this.line);
    return root;
  }

  private doctype(): void {
    const start = this.line;
    let k = this.i;
    let inSubset = false;
    while (k < this.text.length) {
      const c = this.text[k];
      if (c === '[') inSubset = true;
      else if (c === ']') inSubset = false;
      else if (c === '>' && !inSubset) break;
      k++;
    }
    if (k >= this.text.length) this.fail(problem('x3d.doctype'), start);
    this.advance(k + 1);
  }

  private element(depth: number): Element {
    if (depth > MAX_NESTING) this.fail(problem('x3d.deep', { max: MAX_NESTING }));
    const line = this.line;
    this.i++; // <
    const name = this.readName(problem('x3d.what.element'));
    const attributes = new Map<string, { value: string; line: number }>();
    for (;;) {
      this.skipSpace();
      const c = this.text[this.i];
      if (c === undefined) this.fail(problem('x3d.unclosed', { name }), line);
      if (c === '/' && this.text[this.i + 1] === '>') {
        this.i += 2;
        return { name, line, attributes, children: [] };
      }
      if (c === '>') {
        this.i++;
        break;
      }
      const attributeLine = this.line;
      const attribute = this.readName(problem('x3d.what.attribute', { name }));
      this.skipSpace();
      if (this.text[this.i] !== '=') this.fail(problem('x3d.equals', { attribute, name }));
      this.i++;
      this.skipSpace();
      const quote = this.text[this.i];
      if (quote !== '"' && quote !== "'") this.fail(problem('x3d.quoted', { attribute, name }));
      const end = this.text.indexOf(quote, this.i + 1);
      if (end < 0) this.fail(problem('x3d.valueOpen', { attribute, quote }), attributeLine);
      const raw = this.text.slice(this.i + 1, end);
      if (raw.includes('<')) this.fail(problem('x3d.lt', { attribute }), attributeLine);
      if (attributes.has(attribute)) this.fail(problem('x3d.attributeTwice', { attribute, name }), attributeLine);
      attributes.set(attribute, { value: this.decode(raw, attributeLine), line: attributeLine });
      this.advance(end + 1);
    }
    const children: Element[] = [];
    for (;;) {
      const next = this.text.indexOf('<', this.i);
      if (next < 0) this.fail(problem('x3d.neverClosed', { name }), line);
      this.advance(next);
      if (this.text.startsWith('</', this.i)) {
        const closeLine = this.line;
        this.i += 2;
        const closing = this.readName(problem('x3d.what.closing'));
        this.skipSpace();
        if (this.text[this.i] !== '>') this.fail(problem('x3d.endClosing', { closing }));
        this.i++;
        if (closing !== name) this.fail(problem('x3d.mismatch', { closing, name, line }), closeLine);
        return { name, line, attributes, children };
      }
      if (this.text.startsWith('<!--', this.i)) this.skipPast('-->', 'comment');
      else if (this.text.startsWith('<![CDATA[', this.i)) this.skipPast(']]>', 'cdata');
      else if (this.text.startsWith('<?', this.i)) this.skipPast('?>', 'pi');
      else children.push(this.element(depth + 1));
    }
  }
}

/** Attributes that are not fields. */
const NOT_FIELDS = new Set(['DEF', 'USE', 'containerField', 'class', 'id', 'style']);
/** Elements inside nodes that declare or connect fields (Scripts, prototypes): read past. */
const FIELD_ELEMENTS = new Set(['field', 'fieldValue', 'IS', 'connect']);

/** An attribute's value as atoms: numbers where they parse, words otherwise (commas are white space). */
function atomsOf(value: string, line: number): Atom[] {
  const atoms: Atom[] = [];
  let currentLine = line;
  for (const piece of value.split(/([\s,]+)/)) {
    if (piece === '') continue;
    if (/^[\s,]+$/.test(piece)) {
      for (const c of piece) if (c === '\n') currentLine++;
      continue;
    }
    const kind = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/.test(piece) ? 'number' : 'word';
    atoms.push({ kind, text: piece, line: currentLine });
  }
  return atoms;
}

/** What DEF names, ROUTEs and prototypes belong to: the scene, or one ProtoBody. */
interface Scope {
  readonly defs: Map<string, GraphNode>;
  readonly routes: GraphRoute[];
  readonly protos: Prototype[];
}

const newScope = (): Scope => ({ defs: new Map(), routes: [], protos: [] });

class GraphBuilder {
  readonly file: Scope = newScope();
  scope: Scope = this.file;
  readonly skipped: string[] = [];
  angleUnit = 1;

  attribute(element: Element, name: string): string {
    const value = element.attributes.get(name);
    if (!value || value.value.trim() === '') throw new ParseError(problem('x3d.needs', { element: element.name, name }), element.line);
    return value.value.trim();
  }

  head(element: Element): void {
    for (const child of element.children) {
      if (child.name !== 'unit') continue;
      const category = this.attribute(child, 'category');
      const factor = Number(this.attribute(child, 'conversionFactor'));
      if (!(factor > 0) || !Number.isFinite(factor)) throw new ParseError(problem('x3d.factor'), child.line);
      if (category === 'angle') this.angleUnit = factor;
    }
  }

  statement(element: Element, into: GraphNode[]): void {
    switch (element.name) {
      case 'ROUTE':
        this.scope.routes.push({
          fromNode: this.attribute(element, 'fromNode'),
          fromField: this.attribute(element, 'fromField'),
          toNode: this.attribute(element, 'toNode'),
          toField: this.attribute(element, 'toField'),
          line: element.line,
        });
        return;
      case 'EXPORT':
        this.attribute(element, 'localDEF');
        return;
      case 'IMPORT':
        this.skipped.push(t('vrml.skippedImport'));
        return;
      case 'ProtoDeclare':
      case 'ExternProtoDeclare':
        this.scope.protos.push(this.prototype(element));
        return;
    }
    if (FIELD_ELEMENTS.has(element.name)) return;
    into.push(this.node(element));
  }

  /** <ProtoDeclare name> with <ProtoInterface> fields and a <ProtoBody>; <ExternProtoDeclare name url> with fields only. */
  prototype(element: Element): Prototype {
    const keyword = element.name;
    const external = keyword === 'ExternProtoDeclare';
    const name = this.attribute(element, 'name');
    const declarations = external ? element.children.filter((c) => c.name === 'field') : element.children.find((c) => c.name === 'ProtoInterface')?.children.filter((c) => c.name === 'field') ?? [];
    const seen = new Set<string>();
    const fields: ProtoFieldDeclaration[] = declarations.map((field) => {
      const fieldName = this.attribute(field, 'name');
      if (seen.has(fieldName)) throw new ParseError(problem('x3d.declaredTwice', { field: fieldName, keyword, name }), field.line);
      seen.add(fieldName);
      return {
        access: field.attributes.get('accessType')?.value.trim() ?? 'inputOutput',
        type: field.attributes.get('type')?.value.trim() ?? '',
        name: fieldName,
        line: field.line,
        value: external ? null : this.fieldValue(field, fieldName, []),
      };
    });
    const inner = newScope();
    const body: GraphNode[] = [];
    if (!external) {
      const bodyElement = element.children.find((c) => c.name === 'ProtoBody');
      if (!bodyElement) throw new ParseError(problem('x3d.noBody', { name }), element.line);
      const outer = this.scope;
      this.scope = inner;
      for (const child of bodyElement.children) this.statement(child, body);
      this.scope = outer;
    }
    const interpolator = firstInterpolatorIn([...body, ...inner.protos.flatMap((p) => p.body)]);
    return {
      keyword, name, line: element.line, external,
      interpolator: interpolator ? { type: interpolator.type, line: interpolator.line } : null,
      fields, body, routes: inner.routes, defs: inner.defs, protos: inner.protos,
    };
  }

  /** A <field> default or a <fieldValue>: its value attribute, or the nodes inside it (their DEF names their own when a default). */
  fieldValue(element: Element, name: string, into: GraphNode[]): GraphField {
    const value = element.attributes.get('value');
    const nodes: GraphNode[] = [];
    const isDefault = element.name === 'field';
    const outer = this.scope;
    if (isDefault) this.scope = newScope();
    for (const child of element.children) if (!FIELD_ELEMENTS.has(child.name)) this.statement(child, nodes);
    this.scope = outer;
    into.push(...nodes);
    if (!value && nodes.length === 0 && element.children.length === 0 && isDefault) {
      const access = element.attributes.get('accessType')?.value.trim();
      // inputOnly and outputOnly fields hold no value; an MFNode/SFNode default may be empty.
      if (access === 'inputOnly' || access === 'outputOnly') return { name, line: element.line, atoms: [], nodes: [] };
    }
    return { name, line: value?.line ?? element.line, atoms: value ? atomsOf(value.value, value.line) : [], nodes };
  }

  /** <IS><connect nodeField protoField/></IS>: only inside a ProtoBody. */
  connections(element: Element, into: Map<string, IsConnection>): void {
    if (this.scope === this.file) throw new ParseError(problem('x3d.isOutside'), element.line);
    for (const connect of element.children) {
      if (connect.name !== 'connect') continue;
      const nodeField = this.attribute(connect, 'nodeField');
      if (into.has(nodeField)) throw new ParseError(problem('x3d.connectedTwice', { field: nodeField }), connect.line);
      into.set(nodeField, { protoField: this.attribute(connect, 'protoField'), line: connect.line });
    }
  }

  node(element: Element): GraphNode {
    const use = element.attributes.get('USE');
    if (use) {
      const node = this.scope.defs.get(use.value.trim());
      if (!node) {
        throw new ParseError(problem('x3d.use', { name: use.value, inProto: this.scope === this.file ? 'no' : 'yes' }), use.line);
      }
      return node;
    }
    const instance = element.name === 'ProtoInstance';
    const type = instance ? this.attribute(element, 'name') : element.name;
    const fields = new Map<string, GraphField>();
    for (const [name, { value, line }] of element.attributes) {
      if (NOT_FIELDS.has(name) || name.includes(':') || (instance && name === 'name')) continue;
      fields.set(name, { name, line, atoms: atomsOf(value, line), nodes: [] });
    }
    const children: GraphNode[] = [];
    const is = new Map<string, IsConnection>();
    for (const child of element.children) {
      if (child.name === 'IS') this.connections(child, is);
      else if (instance && child.name === 'fieldValue') {
        const name = this.attribute(child, 'name');
        if (fields.has(name)) throw new ParseError(problem('x3d.instanceTwice', { field: name, type }), child.line);
        fields.set(name, this.fieldValue(child, name, children));
      } else this.statement(child, children);
    }
    const def = element.attributes.get('DEF')?.value.trim() || null;
    const node: GraphNode = is.size > 0 ? { type, def, line: element.line, fields, children, is } : { type, def, line: element.line, fields, children };
    if (def !== null) this.scope.defs.set(def, node);
    return node;
  }
}

/** True when the text looks like XML rather than the classic encoding. */
export function looksLikeXml(text: string): boolean {
  return /^\uFEFF?\s*</.test(text.slice(0, 1000));
}

/** Reads X3D's XML encoding. Throws ParseError with the line. */
export function parseX3dXml(text: string): SceneGraph {
  if (text.length > MAX_TEXT_LENGTH) {
    throw new ParseError(problem('parse.tooLong', { length: text.length, max: MAX_TEXT_LENGTH }), 0);
  }
  const root = new XmlReader(text.replace(/^\uFEFF/, '')).document();
  if (root.name !== 'X3D') throw new ParseError(problem('x3d.root', { name: root.name }), root.line);
  const builder = new GraphBuilder();
  const roots: GraphNode[] = [];
  let scene = false;
  for (const child of root.children) {
    if (child.name === 'head') builder.head(child);
    else if (child.name === 'Scene') {
      scene = true;
      for (const element of child.children) builder.statement(element, roots);
    } else throw new ParseError(problem('x3d.child', { name: child.name }), child.line);
  }
  if (!scene) throw new ParseError(problem('x3d.noScene'), root.line);
  const { routes, defs, protos } = builder.file;
  return { encoding: 'X3D XML', roots, routes, defs, angleUnit: builder.angleUnit, skipped: builder.skipped, prototypes: protos };
}
