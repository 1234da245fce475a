// The node graph that both X3D encodings (and VRML97) read into: the classic text encoding
// in vrmlSyntax.ts, the XML encoding in x3dXml.ts. Field values stay as written (atoms with
// their lines), so the one reader in worldAnimation.ts interprets both the same way, and
// fields nobody needs cost nothing.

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
}

export interface GraphRoute {
  readonly fromNode: string;
  readonly fromField: string;
  readonly toNode: string;
  readonly toField: string;
  readonly line: number;
}

export type Encoding = 'VRML97' | 'X3D classic' | 'X3D XML';

/** A prototype declaration, read past (not expanded): its instances count as unknown nodes. */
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
  /** Prototype declarations, in file order (also named in `skipped`). */
  readonly prototypes: readonly Prototype[];
}

/** A parse error at a line (1-based; 0 when the whole input is refused). */
export class ParseError extends Error {
  constructor(
    message: string,
    readonly line: number,
  ) {
    super(message);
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
