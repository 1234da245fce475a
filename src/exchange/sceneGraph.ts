// The node graph that both X3D encodings (and VRML97) read into: the classic text encoding
// in vrmlSyntax.ts, the XML encoding in x3dXml.ts. Field values stay as written (atoms with
// their lines), so the one reader in worldAnimation.ts interprets both the same way, and
// fields nobody needs cost nothing.
import { englishText, type ImportProblem } from '../text/importProblem';

/** One value token: a number, a quoted string, or a bare word (TRUE, FALSE, NULL, true…). */
export interface Atom {
  readonly kind: 'number' | 'string' | 'word';
  readonly text: string;
  readonly line: number;
}

export interface GraphField {
  readonly name: string;
  readonly line: number;
  readonly atoms: readonly Atom[];
  readonly nodes: readonly GraphNode[];
}

export interface GraphNode {
  readonly type: string;
  /** The DEF name, or null. */
  readonly def: string | null;
  /** Line of the node's type name (classic) or start tag (XML), 1-based. */
  readonly line: number;
  readonly fields: ReadonlyMap<string, GraphField>;
  /** Every node nested directly inside (children, geometry, appearance…), in file order. */
  readonly children: readonly GraphNode[];
  /** Inside a prototype's body: fields connected to the prototype's interface (`rotation IS rot`), by the node's field. */
  readonly is?: ReadonlyMap<string, IsConnection>;
  /** Set by expansion (protoExpand.ts) on the nodes of a prototype instance: which instance, outermost first; absent elsewhere. */
  readonly scope?: InstanceScope;
}

/** A node field connected to a field of the enclosing prototype's interface. */
export interface IsConnection {
  readonly protoField: string;
  readonly line: number;
}

/** The instance (and the instances around it) a node of an expanded prototype belongs to. */
export interface InstanceScope {
  /** A name for picking, unique per instance: the instances' DEF names (or Proto@line), joined by dots. */
  readonly path: string;
  /** In words: “in PROTO Rotor (the instance on line 40)”. */
  readonly text: string;
}

export interface GraphRoute {
  readonly fromNode: string;
  readonly fromField: string;
  readonly toNode: string;
  readonly toField: string;
  readonly line: number;
  /** The nodes at its ends, set by expansion (DEF names are scoped per prototype instance); absent: look the names up in `defs`. */
  readonly from?: GraphNode;
  readonly to?: GraphNode;
}

export type Encoding = 'VRML97' | 'X3D classic' | 'X3D XML';

/** A field of a prototype's interface: its access (`field`, `exposedField`, `inputOutput`…), type, name and default. */
export interface ProtoFieldDeclaration {
  readonly access: string;
  readonly type: string;
  readonly name: string;
  readonly line: number;
  /** The default value (fields that hold one; never for EXTERNPROTO), or null. */
  readonly value: GraphField | null;
}

/**
 * A prototype declaration: its interface and body, as parsed. `expandPrototypes` (protoExpand.ts)
 * replaces each instance by a copy of the body; an EXTERNPROTO (defined in another file) is not
 * loaded, so its instances stay unknown nodes.
 */
export interface Prototype {
  /** PROTO, EXTERNPROTO (classic) or ProtoDeclare, ExternProtoDeclare (XML). */
  readonly keyword: string;
  readonly name: string;
  /** Line of the declaration, 1-based. */
  readonly line: number;
  /** True for EXTERNPROTO / ExternProtoDeclare: the definition is in another file. */
  readonly external: boolean;
  /** The first interpolator inside its body, which the lab does not read; null when none. */
  readonly interpolator: { readonly type: string; readonly line: number } | null;
  readonly fields: readonly ProtoFieldDeclaration[];
  /** The body's nodes (the first is the one rendered), ROUTEs, DEF names and nested prototypes, all scoped to the body. */
  readonly body: readonly GraphNode[];
  readonly routes: readonly GraphRoute[];
  readonly defs: ReadonlyMap<string, GraphNode>;
  readonly protos: readonly Prototype[];
}

/** The node types the lab reads as tracks. */
export const INTERPOLATOR_TYPES: ReadonlySet<string> = new Set(['OrientationInterpolator', 'PositionInterpolator']);

export interface SceneGraph {
  readonly encoding: Encoding;
  readonly roots: readonly GraphNode[];
  readonly routes: readonly GraphRoute[];
  /** The last node given each DEF name (what a ROUTE after it refers to). */
  readonly defs: ReadonlyMap<string, GraphNode>;
  /** Radians per angle unit of the file (X3D's UNIT angle statement); 1 without one. */
  readonly angleUnit: number;
  /** Statements read past without effect, in words: "PROTO Robot", "IMPORT", "Script code". */
  readonly skipped: readonly string[];
  /** Top-level prototype declarations, in file order. */
  readonly prototypes: readonly Prototype[];
  /** Set once prototypes are expanded (protoExpand.ts). */
  readonly expansion?: ExpansionSummary;
}

/** What expanding the prototypes did, for the report. */
export interface ExpansionSummary {
  /** Instances expanded, by prototype name. */
  readonly instances: ReadonlyMap<string, number>;
  /** Prototypes (any depth) whose body holds an interpolator but that are never instanced. */
  readonly unused: readonly Prototype[];
  /** Instances of EXTERNPROTOs (not loaded), by name. */
  readonly external: ReadonlyMap<string, number>;
  /** Instance fields not in the prototype's interface, in words. */
  readonly unknownFields: readonly string[];
}

/** The first interpolator in some nodes (depth first), or null. */
export function firstInterpolatorIn(nodes: readonly GraphNode[]): GraphNode | null {
  const stack = [...nodes].reverse();
  const seen = new Set<GraphNode>();
  while (stack.length > 0) {
    const node = stack.pop()!;
    if (seen.has(node)) continue;
    seen.add(node);
    if (INTERPOLATOR_TYPES.has(node.type)) return node;
    for (let i = node.children.length - 1; i >= 0; i--) stack.push(node.children[i]!);
  }
  return null;
}

/**
 * A parse error at a line (1-based; 0 when the whole input is refused). Its message is English;
 * given as a problem (a catalogue code and values), it keeps the problem to be said in the
 * page's language.
 */
export class ParseError extends Error {
  readonly problem: ImportProblem | null;
  constructor(
    message: string | ImportProblem,
    readonly line: number,
  ) {
    super(typeof message === 'string' ? message : englishText(message));
    this.problem = typeof message === 'string' ? null : message;
  }
}

/** Deepest nesting of nodes and brackets read: real worlds stay far below, hostile ones would exhaust the stack. */
export const MAX_NESTING = 200;

/** Most values in one field: 100 000 rotations (14 minutes at 120 Hz), far past what a track needs before reduction. */
export const MAX_FIELD_VALUES = 400_000;

/** Longest text a parser reads: a generous world with a baked animation is a few megabytes. */
export const MAX_TEXT_LENGTH = 16_000_000;

export function quoteToken(text: string): string {
  const short = text.length > 24 ? `${text.slice(0, 24)}…` : text;
  return `“${short}”`;
}
