// The layering of src/ (docs/architecture.md), checked on the import graph and the source:
// each folder imports only the layers below it, the model and the math are pure, only
// main.ts wires the test API, and the UI and views are made of short functions.
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';

const SRC = resolve(__dirname, '../../src');

/** What each layer may import (besides itself and packages). A file at src/ is its own layer, named by its file. */
const ALLOWED: Readonly<Record<string, readonly string[]>> = {
  math: [],
  /** The words in every language (catalogues, the locale, numbers written and read): pure, on nothing. */
  i18n: [],
  model: ['i18n', 'math'],
  text: ['i18n', 'math', 'model'],
  dom: ['i18n', 'text'],
  theme: ['i18n', 'math'],
  exchange: ['i18n', 'math', 'model', 'text', 'theme'],
  views: ['i18n', 'math', 'model', 'text', 'dom', 'theme'],
  lessons: ['i18n', 'math', 'model', 'text', 'dom', 'theme'],
  app: ['i18n', 'math', 'model'],
  /** The concept check's items and scoring: pure, on the math (and its words) alone. */
  check: ['i18n', 'math'],
  ui: ['i18n', 'math', 'model', 'text', 'dom', 'theme', 'lessons', 'exchange', 'check'],
  testApi: ['i18n', 'math', 'model', 'exchange', 'lessons', 'check'],
  offline: [],
  main: ['i18n', 'math', 'model', 'text', 'dom', 'theme', 'exchange', 'views', 'lessons', 'app', 'ui', 'testApi', 'offline', 'check'],
};

/** Browser I/O and clocks: none of it in the pure layers. */
const IMPURE = /\b(window|document|localStorage|sessionStorage|location|history|navigator|setTimeout|setInterval|requestAnimationFrame|performance|Date\.now|new Date)\b/;
const PURE_LAYERS = ['math', 'model', 'check', 'i18n'];
/** "About 80 lines": the longest a function in src/ui and src/views may be. */
const MAX_FUNCTION_LINES = 80;

function sourceFiles(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return sourceFiles(path);
    return /\.ts$/.test(name) && !name.endsWith('.d.ts') ? [path] : [];
  });
}

function layerOf(file: string): string {
  const rel = relative(SRC, file).split(/[\\/]/);
  return rel.length === 1 ? rel[0]!.replace(/\.ts$/, '') : rel[0]!;
}

function parse(file: string): ts.SourceFile {
  return ts.createSourceFile(file, readFileSync(file, 'utf8'), ts.ScriptTarget.ES2022, true);
}

/** Every relative import (static, re-export or dynamic) of a file, resolved to a src path. */
function importsOf(source: ts.SourceFile): string[] {
  const found: string[] = [];
  const visit = (node: ts.Node) => {
    if ((ts.isImportDeclaration(node) || ts.isExportDeclaration(node)) && node.moduleSpecifier && ts.isStringLiteral(node.moduleSpecifier)) {
      found.push(node.moduleSpecifier.text);
    } else if (ts.isCallExpression(node) && node.expression.kind === ts.SyntaxKind.ImportKeyword && ts.isStringLiteral(node.arguments[0]!)) {
      found.push((node.arguments[0] as ts.StringLiteral).text);
    }
    ts.forEachChild(node, visit);
  };
  visit(source);
  // Stylesheets and other assets are not modules of a layer.
  return found.filter((spec) => spec.startsWith('.') && !/\.(css|svg|json)$/.test(spec)).map((spec) => resolve(dirname(source.fileName), spec));
}

/** The code without comments and string contents, so words in them are not mistaken for uses. */
function codeOnly(source: ts.SourceFile): string {
  const scanner = ts.createScanner(ts.ScriptTarget.ES2022, true, ts.LanguageVariant.Standard, source.text);
  let out = '';
  for (let kind = scanner.scan(); kind !== ts.SyntaxKind.EndOfFileToken; kind = scanner.scan()) {
    if (kind === ts.SyntaxKind.StringLiteral || kind === ts.SyntaxKind.NoSubstitutionTemplateLiteral) out += ' "" ';
    else if (kind >= ts.SyntaxKind.FirstTemplateToken && kind <= ts.SyntaxKind.LastTemplateToken) out += ' `` ';
    else out += ` ${scanner.getTokenText()}`;
  }
  return out;
}

function longFunctions(source: ts.SourceFile): string[] {
  const found: string[] = [];
  const lineOf = (pos: number) => source.getLineAndCharacterOfPosition(pos).line;
  const visit = (node: ts.Node) => {
    if (ts.isFunctionLike(node) && 'body' in node && node.body) {
      const lines = lineOf(node.getEnd()) - lineOf(node.getStart(source)) + 1;
      if (lines > MAX_FUNCTION_LINES) {
        const name = node.name && ts.isIdentifier(node.name) ? node.name.text : '(anonymous)';
        found.push(`${relative(SRC, source.fileName)}:${lineOf(node.getStart(source)) + 1} ${name} is ${lines} lines`);
      }
    }
    ts.forEachChild(node, visit);
  };
  visit(source);
  return found;
}

const files = sourceFiles(SRC).map(parse);

describe('the layers of src/', () => {
  it('import only the layers below them', () => {
    const problems: string[] = [];
    for (const source of files) {
      const from = layerOf(source.fileName);
      const allowed = ALLOWED[from];
      if (!allowed) {
        problems.push(`${relative(SRC, source.fileName)}: layer "${from}" has no rule in this test`);
        continue;
      }
      for (const target of importsOf(source)) {
        const to = layerOf(target.endsWith('.ts') ? target : `${target}.ts`);
        if (to !== from && !allowed.includes(to)) problems.push(`${relative(SRC, source.fileName)} (${from}) imports ${relative(SRC, target)} (${to})`);
      }
    }
    expect(problems).toEqual([]);
  });

  it('keep math and model pure: no DOM, storage, location, history, timers or clocks', () => {
    const problems = files
      .filter((source) => PURE_LAYERS.includes(layerOf(source.fileName)))
      .flatMap((source) => {
        const match = IMPURE.exec(codeOnly(source));
        return match ? [`${relative(SRC, source.fileName)} uses ${match[0]}`] : [];
      });
    expect(problems).toEqual([]);
  });

  it('let math import nothing of the app and three.js nowhere but the views and exchange', () => {
    const problems = files.flatMap((source) => {
      const layer = layerOf(source.fileName);
      const usesThree = source.statements.some(
        (s) => ts.isImportDeclaration(s) && ts.isStringLiteral(s.moduleSpecifier) && /^three(\/|$)/.test(s.moduleSpecifier.text),
      );
      return usesThree && layer !== 'views' && layer !== 'exchange' ? [`${relative(SRC, source.fileName)} imports three.js`] : [];
    });
    expect(problems).toEqual([]);
  });

  it('wire the in-page test API in main.ts only', () => {
    const importers = files.filter((source) => importsOf(source).some((target) => target === join(SRC, 'testApi')));
    expect(importers.map((source) => relative(SRC, source.fileName))).toEqual(['main.ts']);
  });

  it('keep the lesson format free of the DOM, so documents are checked at build time as in the page', () => {
    // Figures (the registry and its generic widgets) build DOM; reading, checking and compiling a document does not.
    const core = ['document', 'expr', 'markdown', 'schema', 'template', 'check', 'folders', 'compile', 'library', 'parse'];
    const inCore = files.filter((source) => core.some((name) => source.fileName === join(SRC, 'lessons', 'doc', `${name}.ts`)));
    expect(inCore.length).toBe(core.length);
    // "document" is the format's own word here (a lesson document); the DOM's document is used through its methods.
    const DOM = /\b(window|document\.(?:createElement\w*|createTextNode|createDocumentFragment|body|querySelector\w*|getElementById)|localStorage|sessionStorage|location|history|navigator|setTimeout|setInterval|requestAnimationFrame|performance|Date\.now|new Date)\b/;
    const problems = inCore.flatMap((source) => {
      const match = DOM.exec(codeOnly(source));
      const dom = importsOf(source).filter((target) => ['dom', 'ui', 'views'].includes(layerOf(`${target}.ts`)));
      return [...(match ? [`${relative(SRC, source.fileName)} uses ${match[0]}`] : []), ...dom.map((t) => `${relative(SRC, source.fileName)} imports ${relative(SRC, t)}`)];
    });
    expect(problems).toEqual([]);
  });

  it('never evaluate text as code: no eval or Function anywhere in src/', () => {
    const problems = files.flatMap((source) => {
      const match = /\beval\s*\(|\bnew\s+Function\b|\bFunction\s*\(/.exec(codeOnly(source));
      return match ? [`${relative(SRC, source.fileName)} uses ${match[0]}`] : [];
    });
    expect(problems).toEqual([]);
  });

  it('keep lesson texts in the documents: no TypeScript file defines a Lesson or lists the lessons by hand', () => {
    const problems = files
      .filter((source) => layerOf(source.fileName) === 'lessons')
      .flatMap((source) => (/:\s*Lesson\s*=|Lesson\[\]\s*=\s*(?:Object\.freeze\()?\[/.test(codeOnly(source)) ? [relative(SRC, source.fileName)] : []));
    expect(problems).toEqual([]);
  });

  it(`build the UI and the views from functions of at most about ${MAX_FUNCTION_LINES} lines`, () => {
    const problems = files.filter((source) => ['ui', 'views'].includes(layerOf(source.fileName))).flatMap(longFunctions);
    expect(problems).toEqual([]);
  });
});
