// Prototype expansion, as players do it: each instance of a PROTO (classic) or ProtoDeclare
// (XML) becomes a copy of the prototype's body, with
// - its fields: the instance's value where it gives one, else the interface's default, put
//   into every body field connected to it by IS (`cycleInterval IS rate`,
//   `<connect nodeField='cycleInterval' protoField='rate'/>`);
// - DEF names of its own: two instances each have their `DEF I OrientationInterpolator`, and the
//   body's ROUTEs connect the nodes of the same copy;
// - events through the interface: a ROUTE to `Inst.set_rot` reaches every body field connected
//   to `rot`, a ROUTE from `Inst.rot_changed` leaves from it (fields of an exposedField /
//   inputOutput may be named with or without set_ and _changed);
// - the first body node in the instance's place (it is what is rendered, so its Transform
//   chain is the instance's); the other body nodes still run (TimeSensors, interpolators).
// Prototypes nest (an instance inside a body is expanded in turn, its IS connections reaching
// the outer interface). An EXTERNPROTO's definition is in another file, which the lab does not
// load: its instances stay unknown nodes.
//
// Bounded: instances nest at most MAX_PROTO_DEPTH deep, a prototype may not contain itself, and
// expansion stops at MAX_EXPANDED_NODES copied nodes (nested prototypes multiply), each with a
// message at the instance's line.
import { problem } from '../text/importProblem';
import {
  ParseError, type ExpansionSummary, type GraphField, type GraphNode, type GraphRoute, type InstanceScope, type Prototype, type SceneGraph,
} from './sceneGraph';

/** Deepest nesting of instances inside prototype bodies. */
export const MAX_PROTO_DEPTH = 32;
/** Most nodes copied by expanding prototypes: far past real worlds, well short of exhausting memory. */
export const MAX_EXPANDED_NODES = 50_000;

/** A field of a node, or of an instance's interface, that events reach. */
interface Endpoint {
  readonly node: GraphNode;
  readonly field: string;
}

/** An expanded instance: the node in its place, and where each interface field's events go. */
interface Instance {
  readonly primary: GraphNode | null;
  readonly proto: Prototype;
  readonly connections: Map<string, Endpoint[]>;
}

type Expanded = { readonly node: GraphNode; readonly instance: Instance | null };

interface ProtoScope {
  readonly protos: ReadonlyMap<string, Prototype>;
  readonly parent: ProtoScope | null;
}

interface Env {
  readonly scope: ProtoScope;
  /** The source node → its copy in this body (so USE shares it). */
  readonly memo: Map<GraphNode, Expanded>;
  /** The instance being built, its field values and its scope; null at the top level. */
  readonly instance: Instance | null;
  readonly values: ReadonlyMap<string, GraphField>;
  readonly stack: readonly Prototype[];
  readonly where: InstanceScope | undefined;
}

/** Interface field names as events name them: `set_rot` and `rot_changed` are the exposedField `rot`. */
const eventName = (name: string) => name.replace(/^set_/, '').replace(/_changed$/, '');

function lookup(scope: ProtoScope | null, name: string): Prototype | null {
  for (let s = scope; s; s = s.parent) {
    const proto = s.protos.get(name);
    if (proto) return proto;
  }
  return null;
}

function scopeOf(protos: readonly Prototype[], parent: ProtoScope | null): ProtoScope {
  return { protos: new Map(protos.map((p) => [p.name, p] as const)), parent };
}

class Expander {
  private copied = 0;
  readonly instances = new Map<string, number>();
  readonly external = new Map<string, number>();
  readonly unknownFields: string[] = [];
  readonly used = new Set<Prototype>();
  /** Body nodes after the first, of every instance: they run but are not rendered. */
  readonly extraRoots: GraphNode[] = [];
  readonly routes: GraphRoute[] = [];
  /** The lexical scope each prototype was declared in. */
  private readonly declaredIn = new Map<Prototype, ProtoScope>();

  constructor(private readonly graph: SceneGraph) {}

  private count(line: number): void {
    if (++this.copied > MAX_EXPANDED_NODES) {
      throw new ParseError(problem('proto.tooMany', { max: MAX_EXPANDED_NODES }), line);
    }
  }

  run(): SceneGraph {
    const top = scopeOf(this.graph.prototypes, null);
    this.declare(this.graph.prototypes, top);
    const env: Env = { scope: top, memo: new Map(), instance: null, values: new Map(), stack: [], where: undefined };
    const roots = this.graph.roots.map((n) => this.expand(n, env).node);
    const defs = new Map<string, GraphNode>();
    for (const [name, node] of this.graph.defs) {
      const copy = env.memo.get(node);
      if (copy) defs.set(name, copy.node);
    }
    this.addRoutes(this.graph.routes, this.graph.defs, env);
    const unused: Prototype[] = [];
    const walk = (protos: readonly Prototype[]) => {
      for (const p of protos) {
        if (!p.external && p.interpolator && !this.used.has(p)) unused.push(p);
        walk(p.protos);
      }
    };
    walk(this.graph.prototypes);
    const expansion: ExpansionSummary = { instances: this.instances, unused, external: this.external, unknownFields: this.unknownFields };
    return { ...this.graph, roots: [...roots, ...this.extraRoots], routes: this.routes, defs, expansion };
  }

  private declare(protos: readonly Prototype[], scope: ProtoScope): void {
    for (const p of protos) {
      this.declaredIn.set(p, scope);
      this.declare(p.protos, scopeOf(p.protos, scope));
    }
  }

  /** The routes of one scope (the file or a body), resolved to the copies' nodes, through instances' interfaces. */
  private addRoutes(routes: readonly GraphRoute[], defs: ReadonlyMap<string, GraphNode>, env: Env): void {
    for (const route of routes) {
      const fromSource = defs.get(route.fromNode);
      const toSource = defs.get(route.toNode);
      const from = fromSource ? env.memo.get(fromSource) : undefined;
      const to = toSource ? env.memo.get(toSource) : undefined;
      if (!from || !to) {
        // A name not defined here: kept unresolved, so the report names it.
        this.routes.push({ ...route, ...(from ? { from: from.node } : {}), ...(to ? { to: to.node } : {}) });
        continue;
      }
      const starts = this.endpoints(from, route.fromField);
      const ends = this.endpoints(to, route.toField);
      for (const start of starts) {
        for (const end of ends) {
          this.routes.push({ ...route, fromField: start.field, toField: end.field, from: start.node, to: end.node });
        }
      }
    }
  }

  private endpoints(expanded: Expanded, field: string): Endpoint[] {
    if (!expanded.instance) return [{ node: expanded.node, field }];
    return expanded.instance.connections.get(eventName(field)) ?? [];
  }

  /** A node's copy in `env` (the same copy for every USE of it there). */
  private expand(node: GraphNode, env: Env): Expanded {
    const done = env.memo.get(node);
    if (done) return done;
    this.count(node.line);
    // The node's own fields, and those its IS connections take from the instance.
    const fields = new Map<string, GraphField>();
    const given: GraphField[] = [];
    for (const [name, field] of node.fields) fields.set(name, this.expandField(field, env));
    if (node.is) {
      for (const [nodeField, connection] of node.is) {
        const value = env.values.get(connection.protoField);
        if (!env.instance) continue;
        if (!env.instance.proto.fields.some((f) => f.name === connection.protoField)) {
          throw new ParseError(problem('proto.noField', { field: nodeField, protoField: connection.protoField, keyword: env.instance.proto.keyword, name: env.instance.proto.name }), connection.line);
        }
        if (value) {
          fields.set(nodeField, { ...value, name: nodeField });
          given.push(value);
        }
      }
    }
    const proto = lookup(env.scope, node.type);
    if (proto) return this.instantiate(node, proto, fields, env);
    const children: GraphNode[] = node.children.map((c) => this.expand(c, env).node);
    for (const value of given) for (const n of value.nodes) if (!children.includes(n)) children.push(n);
    const copy: GraphNode = {
      type: node.type, def: node.def, line: node.line, fields, children,
      ...(node.is ? { is: node.is } : {}), ...(env.where ? { scope: env.where } : {}),
    };
    const expanded: Expanded = { node: copy, instance: null };
    env.memo.set(node, expanded);
    this.connect(node, copy, null, env);
    return expanded;
  }

  /** A field's nodes expanded where the field is written. */
  private expandField(field: GraphField, env: Env): GraphField {
    if (field.nodes.length === 0) return field;
    return { ...field, nodes: field.nodes.map((n) => this.expand(n, env).node) };
  }

  /** Adds a body node's IS connections to the instance being built: events to those interface fields reach it. */
  private connect(node: GraphNode, copy: GraphNode, inner: Instance | null, env: Env): void {
    if (!node.is || !env.instance) return;
    for (const [nodeField, connection] of node.is) {
      const targets = inner ? inner.connections.get(eventName(nodeField)) ?? [] : [{ node: copy, field: nodeField }];
      const key = eventName(connection.protoField);
      const list = env.instance.connections.get(key) ?? [];
      list.push(...targets);
      env.instance.connections.set(key, list);
    }
  }

  private instantiate(node: GraphNode, proto: Prototype, fields: Map<string, GraphField>, env: Env): Expanded {
    const label = `${proto.keyword} ${proto.name}`;
    if (proto.external) {
      this.external.set(proto.name, (this.external.get(proto.name) ?? 0) + 1);
      const children = node.children.map((c) => this.expand(c, env).node);
      const copy: GraphNode = { type: node.type, def: node.def, line: node.line, fields, children, ...(env.where ? { scope: env.where } : {}) };
      const expanded: Expanded = { node: copy, instance: null };
      env.memo.set(node, expanded);
      return expanded;
    }
    if (env.stack.includes(proto)) {
      throw new ParseError(problem('proto.self', { label, line: proto.line }), node.line);
    }
    if (env.stack.length >= MAX_PROTO_DEPTH) {
      throw new ParseError(problem('proto.deep', { max: MAX_PROTO_DEPTH, label }), node.line);
    }
    this.used.add(proto);
    this.instances.set(proto.name, (this.instances.get(proto.name) ?? 0) + 1);
    // The instance's values: what it gives, else the interface's defaults (copied for each instance).
    const declaredScope = this.declaredIn.get(proto) ?? env.scope;
    const defaultsEnv: Env = { ...env, scope: declaredScope, memo: new Map(), instance: null, values: new Map() };
    const values = new Map<string, GraphField>();
    for (const declared of proto.fields) {
      const value = fields.get(declared.name);
      if (value) values.set(declared.name, value);
      else if (declared.value) values.set(declared.name, this.expandField(declared.value, defaultsEnv));
    }
    for (const [name, field] of fields) {
      if (!proto.fields.some((f) => f.name === name)) {
        this.unknownFields.push(`${name} (line ${field.line}), which ${label} does not declare`);
      }
    }
    const instanceName = node.def ?? `${proto.name}@${node.line}`;
    const where: InstanceScope = {
      path: env.where ? `${env.where.path}.${instanceName}` : instanceName,
      text: `in ${label}${node.def ? ` ${node.def}` : ''} (the instance on line ${node.line})${env.where ? `, ${env.where.text}` : ''}`,
    };
    const instance: Instance = { primary: null, proto, connections: new Map() };
    const bodyEnv: Env = {
      scope: scopeOf(proto.protos, declaredScope), memo: new Map(), instance, values,
      stack: [...env.stack, proto], where,
    };
    const body = proto.body.map((n) => this.expand(n, bodyEnv).node);
    this.addRoutes(proto.routes, proto.defs, bodyEnv);
    const primary = body[0] ?? null;
    this.extraRoots.push(...body.slice(1));
    const done: Instance = { ...instance, primary };
    // An empty body renders nothing: the instance stays as a node of its own type, with nothing inside.
    const placed: GraphNode = primary ?? { type: node.type, def: node.def, line: node.line, fields: new Map(), children: [], scope: where };
    const expanded: Expanded = { node: placed, instance: done };
    env.memo.set(node, expanded);
    // The instance itself may sit in an outer body, its fields connected to the outer interface.
    this.connect(node, placed, done, env);
    return expanded;
  }
}

/**
 * The world with every prototype instance expanded (see above); routes carry their end nodes.
 * Throws ParseError at the instance's line when expansion is refused (too deep, too large, a
 * prototype containing itself, an IS naming no interface field).
 */
export function expandPrototypes(graph: SceneGraph): SceneGraph {
  if (graph.expansion) return graph;
  return new Expander(graph).run();
}
