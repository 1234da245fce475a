// Writes src/math/eulerKernels.ts from the readable Euler method in src/math/eulerMethod.ts.
//   node scripts/gen-euler-kernels.mjs           (npm run gen:euler) rewrites the file
//   node scripts/gen-euler-kernels.mjs --check   (npm run check:generated) fails if it is stale
//
// Each function of SPECIALISED is copied once per (order, frame) slot with the slot's
// EvaluatedSequence (computed by the method module itself) written in for its first
// parameter, and the constant parts folded by the exact rules listed at the top of
// eulerMethod.ts. Numeric module constants (GIMBAL_LOCK_EPSILON among them) are written in
// as the literals of their one definition. Nothing here knows an axis, a parity or a formula.
import ts from 'typescript';
import { runnerImport } from 'vite';
import { readFileSync, writeFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

const ROOT = resolve(import.meta.dirname, '..');
const SOURCE = 'src/math/eulerMethod.ts';
const TARGET = 'src/math/eulerKernels.ts';
/** The method's functions to specialise: the kernel name prefix and the table they fill. */
const SPECIALISED = [
  { name: 'fromEulerSequence', prefix: 'from', table: 'FROM_EULER', doc: 'fromEuler' },
  { name: 'toEulerSequence', prefix: 'to', table: 'TO_EULER', doc: 'toEuler' },
];

const f = ts.factory;
const K = ts.SyntaxKind;

/** The value of a literal the folding can decide on (number, boolean), else undefined. */
function known(node) {
  if (ts.isParenthesizedExpression(node)) return known(node.expression);
  if (ts.isNumericLiteral(node)) return Number(node.text);
  if (node.kind === K.TrueKeyword) return true;
  if (node.kind === K.FalseKeyword) return false;
  if (ts.isPrefixUnaryExpression(node) && node.operator === K.MinusToken && ts.isNumericLiteral(node.operand)) {
    return -Number(node.operand.text);
  }
  return undefined;
}

/** The literal for a field of the sequence (a boolean or a finite number). */
function literal(value) {
  if (typeof value === 'boolean') return value ? f.createTrue() : f.createFalse();
  if (typeof value !== 'number' || !Number.isFinite(value)) throw new Error(`cannot write ${String(value)} as a literal`);
  return value < 0 || Object.is(value, -0)
    ? f.createPrefixUnaryExpression(K.MinusToken, f.createNumericLiteral(String(-value)))
    : f.createNumericLiteral(String(value));
}

/** A negation −e of a non-literal e (the form the sign rules move about). */
function isNegation(node) {
  return ts.isPrefixUnaryExpression(node) && node.operator === K.MinusToken && known(node) === undefined;
}

/** −node, cancelling a negation already there. */
function negate(node) {
  if (isNegation(node)) return unwrap(node.operand);
  return f.createPrefixUnaryExpression(K.MinusToken, unwrap(node));
}

/** The expression inside any parentheses. */
function unwrap(node) {
  return ts.isParenthesizedExpression(node) ? unwrap(node.expression) : node;
}

/** Parentheses around these are never needed. */
function isPrimary(node) {
  return ts.isIdentifier(node) || ts.isNumericLiteral(node) || node.kind === K.TrueKeyword || node.kind === K.FalseKeyword
    || ts.isPropertyAccessExpression(node) || ts.isElementAccessExpression(node) || ts.isCallExpression(node)
    || ts.isParenthesizedExpression(node);
}

/** One rewrite of a node whose children are already folded; each is exact in floating point. */
function fold(node) {
  if (ts.isParenthesizedExpression(node) && isPrimary(node.expression)) return node.expression;
  if (ts.isPrefixUnaryExpression(node) && node.operator === K.ExclamationToken) {
    const v = known(node.operand);
    if (typeof v === 'boolean') return literal(!v);
  }
  if (ts.isConditionalExpression(node)) {
    const v = known(node.condition);
    if (typeof v === 'boolean') return v ? node.whenTrue : node.whenFalse;
  }
  if (ts.isBinaryExpression(node)) {
    const op = node.operatorToken.kind, l = known(node.left), r = known(node.right);
    if ((op === K.EqualsEqualsEqualsToken || op === K.ExclamationEqualsEqualsToken) && l !== undefined && r !== undefined) {
      return literal((l === r) === (op === K.EqualsEqualsEqualsToken));
    }
    if (op === K.BarBarToken && typeof l === 'boolean') return l ? literal(true) : node.right;
    if (op === K.AmpersandAmpersandToken && typeof l === 'boolean') return l ? node.right : literal(false);
    if (op === K.AsteriskToken) {
      // 1·e = e, −1·e = −e, (−x)·y = x·(−y) = −(x·y): rounding is symmetric about 0.
      if (l === 1) return node.right;
      if (r === 1) return node.left;
      if (l === -1) return negate(node.right);
      if (r === -1) return negate(node.left);
      if (isNegation(node.left)) return negate(f.createBinaryExpression(unwrap(node.left.operand), op, node.right));
      if (isNegation(node.right)) return negate(f.createBinaryExpression(node.left, op, unwrap(node.right.operand)));
    }
    // a − (−b) = a + b and a + (−b) = a − b: IEEE 754 defines subtraction as adding the negation.
    if (op === K.MinusToken && isNegation(node.right)) return f.createBinaryExpression(node.left, K.PlusToken, unwrap(node.right.operand));
    if (op === K.PlusToken && isNegation(node.right)) return f.createBinaryExpression(node.left, K.MinusToken, unwrap(node.right.operand));
  }
  return node;
}

/** The top-level `const NAME = <number>` of the source: the number as spelt there, by name. */
function numericConstants(source) {
  const out = new Map();
  for (const st of source.statements) {
    if (!ts.isVariableStatement(st) || !(st.declarationList.flags & ts.NodeFlags.Const)) continue;
    for (const d of st.declarationList.declarations) {
      if (ts.isIdentifier(d.name) && d.initializer && ts.isNumericLiteral(d.initializer)) out.set(d.name.text, d.initializer.getText());
    }
  }
  return out;
}

/** True when the two nodes of the method's source start on the same line. */
function sameLine(a, b) {
  const source = a.getSourceFile();
  const line = (pos) => source.getLineAndCharacterOfPosition(pos).line;
  return line(a.getStart()) === line(b.getStart());
}

/**
 * The function `fn` of the method with its first parameter fixed to `seq`, renamed `name`;
 * calls of itself become calls of `name`. Throws if any use of the parameter is left over.
 */
function specialise(fn, seq, name, constants) {
  const param = fn.parameters[0].name.text;
  const self = fn.name.text;
  const transformer = (context) => {
    const visit = (node) => {
      if (ts.isPropertyAccessExpression(node) && ts.isIdentifier(node.expression) && node.expression.text === param) {
        const field = node.name.text;
        if (!(field in seq)) throw new Error(`${self}: ${param}.${field} is not a field of the sequence`);
        return literal(seq[field]);
      }
      // Property names are not references: visit only what they name.
      if (ts.isPropertyAccessExpression(node)) return fold(f.updatePropertyAccessExpression(node, visit(node.expression), node.name));
      if (ts.isPropertyAssignment(node)) return f.updatePropertyAssignment(node, node.name, visit(node.initializer));
      if (ts.isVariableDeclaration(node) && ts.isIdentifier(node.name) && constants.has(node.name.text)) {
        throw new Error(`${self}: a local ${node.name.text} hides the module constant`);
      }
      if (ts.isIdentifier(node) && constants.has(node.text)) return f.createNumericLiteral(constants.get(node.text));
      if (ts.isCallExpression(node) && ts.isIdentifier(node.expression) && node.expression.text === self) {
        const [first, ...rest] = node.arguments;
        if (!first || !ts.isIdentifier(first) || first.text !== param) throw new Error(`${self}: calls itself with another sequence`);
        return f.createCallExpression(f.createIdentifier(name), undefined, rest.map(visit));
      }
      if (ts.isIfStatement(node)) {
        const condition = visit(node.expression);
        const v = known(condition);
        if (typeof v === 'boolean') return v ? visit(node.thenStatement) : node.elseStatement ? visit(node.elseStatement) : undefined;
        const updated = f.updateIfStatement(node, condition, visit(node.thenStatement), node.elseStatement && visit(node.elseStatement));
        // Keep `if (…) return …;` on one line where the source has it so.
        if (!ts.isBlock(node.thenStatement) && sameLine(node, node.thenStatement)) ts.setEmitFlags(updated, ts.EmitFlags.SingleLine);
        return updated;
      }
      return fold(ts.visitEachChild(node, visit, context));
    };
    return (root) => f.updateFunctionDeclaration(
      root, undefined, root.asteriskToken, f.createIdentifier(name), root.typeParameters,
      root.parameters.slice(1), root.type, visit(root.body),
    );
  };
  const result = ts.transform(fn, [transformer]).transformed[0];
  const leftover = [];
  const scan = (node) => {
    if (ts.isIdentifier(node) && node.text === param) leftover.push(node);
    ts.forEachChild(node, scan);
  };
  scan(result.body);
  if (leftover.length > 0) throw new Error(`${self}: a use of ${param} that the generator cannot fold is left in ${name}`);
  return result;
}

/** Every identifier the node mentions (values and types). */
function identifiers(node, out = new Set()) {
  if (ts.isIdentifier(node)) out.add(node.text);
  ts.forEachChild(node, (child) => { identifiers(child, out); });
  return out;
}

/** Where each name the kernels may use comes from: { from, type } by name. */
function origins(source) {
  const out = new Map();
  const here = `./${SOURCE.split('/').pop().replace(/\.ts$/, '')}`;
  for (const st of source.statements) {
    if (ts.isImportDeclaration(st) && st.importClause?.namedBindings && ts.isNamedImports(st.importClause.namedBindings)) {
      for (const el of st.importClause.namedBindings.elements) {
        out.set(el.name.text, { from: st.moduleSpecifier.text, type: st.importClause.isTypeOnly || el.isTypeOnly });
      }
    } else if (ts.isFunctionDeclaration(st) && st.name) {
      out.set(st.name.text, { from: here, type: false });
    } else if ((ts.isInterfaceDeclaration(st) || ts.isTypeAliasDeclaration(st)) && st.name) {
      out.set(st.name.text, { from: here, type: true });
    }
  }
  return out;
}

/** The import declarations for the names the kernels use: by module, values before types. */
function importLines(used, sourceOrigins) {
  const groups = new Map();
  for (const name of [...used].sort()) { // Array.prototype.sort: code-unit order
    const origin = sourceOrigins.get(name);
    if (!origin) continue;
    const key = `${origin.type ? 'import type' : 'import'} { | } from '${origin.from}';`;
    groups.set(key, [...(groups.get(key) ?? []), name]);
  }
  // Code-unit order (not localeCompare), so that the output does not depend on the locale.
  const order = (a, b) => (a < b ? -1 : a > b ? 1 : 0);
  const from = (line) => line.slice(line.indexOf(" from '"));
  return [...groups].map(([key, names]) => key.replace('|', names.join(', ')))
    .sort((a, b) => order(from(a), from(b)) || Number(a.startsWith('import type')) - Number(b.startsWith('import type')));
}

/** The printer indents by four spaces; the repository by two. */
function reindent(text) {
  return text.split('\n').map((line) => {
    const spaces = line.length - line.trimStart().length;
    return ' '.repeat(spaces / 2) + line.trimStart();
  }).join('\n');
}

export async function generate() {
  const text = readFileSync(join(ROOT, SOURCE), 'utf8');
  const source = ts.createSourceFile(SOURCE, text, ts.ScriptTarget.ES2022, true, ts.ScriptKind.TS);
  const { module: method } = await runnerImport(join(ROOT, SOURCE), { root: ROOT, configFile: false, logLevel: 'error' });
  if (method.EULER_FRAMES.join() !== 'intrinsic,extrinsic') throw new Error('slot = order index · 2 + extrinsic needs EULER_FRAMES intrinsic, extrinsic');
  const constants = numericConstants(source);
  const functions = new Map(source.statements.filter(ts.isFunctionDeclaration).map((fn) => [fn.name.text, fn]));
  const printer = ts.createPrinter({ removeComments: true, newLine: ts.NewLineKind.LineFeed });

  const kernels = [];
  const names = new Map(SPECIALISED.map((s) => [s.table, []]));
  for (const order of method.EULER_ORDERS) {
    for (const frame of method.EULER_FRAMES) {
      const seq = method.evaluatedSequence(order, frame);
      for (const s of SPECIALISED) {
        const fn = functions.get(s.name);
        if (!fn) throw new Error(`${SOURCE} has no function ${s.name}`);
        const name = `${s.prefix}${order}${frame[0]}`;
        const printed = printer.printNode(ts.EmitHint.Unspecified, specialise(fn, seq, name, constants), source);
        kernels.push({ name, text: `/** ${order} ${frame}. */\n${reindent(printed)}` });
        names.get(s.table).push(name);
      }
    }
  }

  const used = new Set();
  for (const k of kernels) identifiers(ts.createSourceFile('k.ts', k.text, ts.ScriptTarget.ES2022, true, ts.ScriptKind.TS), used);
  for (const k of kernels) used.delete(k.name);
  const tables = SPECIALISED.map((s) => {
    const list = names.get(s.table);
    const rows = [];
    for (let i = 0; i < list.length; i += 2) rows.push(`  ${list[i]}, ${list[i + 1]},`);
    // Not frozen (the type is readonly): V8 loads from a frozen array's elements by a slower
    // path, which cost fromEuler and toEuler about a tenth of their time.
    return `/** ${s.doc} kernels by slot (order index · 2 + extrinsic). */\n`
      + `export const ${s.table}: readonly (typeof ${list[0]})[] = [\n${rows.join('\n')}\n];`;
  });

  return [
    `// GENERATED by scripts/gen-euler-kernels.mjs from ${SOURCE}: do not edit.`,
    `// Edit ${SOURCE} and run \`npm run gen:euler\`; \`npm test\` fails while this file is stale.`,
    '/**',
    ` * The Euler kernels: fromEulerSequence and toEulerSequence of \`./eulerMethod.ts\` specialised to`,
    ' * each (order, frame) slot (order index · 2 + extrinsic, in EULER_ORDERS order), with the',
    ' * slot\'s axes, parity and frame written in and folded. Each is straight-line code small',
    ' * enough for V8 to inline, so a call site that keeps to one order and frame runs no per-axis',
    ' * branches. Internal to the math module: use fromEuler and toEuler of `./euler.ts`.',
    ' */',
    ...importLines(used, origins(source)),
    '',
    kernels.map((k) => k.text).join('\n\n'),
    '',
    tables.join('\n\n'),
    '',
  ].join('\n');
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  const output = await generate();
  const path = join(ROOT, TARGET);
  if (process.argv.includes('--check')) {
    const current = readFileSync(path, 'utf8');
    if (current !== output) {
      console.error(`${TARGET} is not what ${SOURCE} generates: run \`npm run gen:euler\` and commit the result.`);
      process.exit(1);
    }
    console.log(`${TARGET} is up to date with ${SOURCE}.`);
  } else {
    writeFileSync(path, output);
    console.log(`wrote ${TARGET}`);
  }
}
