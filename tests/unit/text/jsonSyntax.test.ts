// A glTF's JSON that does not parse: the app finds the line and column itself and says what is
// wrong in its own words, in the page's language, with none of the JavaScript engine's text.
import { afterEach, describe, expect, it } from 'vitest';
import { jsonSyntaxError } from '../../../src/text/jsonSyntax';
import { englishText, importErrorText, problemWords } from '../../../src/text/importProblem';
import { readTracks } from '../../../src/exchange/trackImport';
import { setLocale } from '../../../src/i18n';

afterEach(() => setLocale('en'));

/** What the engine says of a text, so no word of it may reach ours. */
function engineMessage(text: string): string {
  try {
    JSON.parse(text);
  } catch (error) {
    return (error as Error).message;
  }
  throw new Error('the text parses');
}

/** Words of the engine's message that are no part of the app's own (V8: "Unexpected token", "in JSON at position", "after array element"). */
const ENGINE_WORDS = /Unexpected|position|token|JSON\.parse|Expected|property name|array element|Bad control|Unterminated|SyntaxError/;

const GLTF_HEAD = '{\n  "asset": { "version": "2.0" },\n';
const cases: [string, string, number, number, string, RegExp, RegExp][] = [
  ['a missing comma', `${GLTF_HEAD}  "nodes": [ {} ]\n  "animations": []\n}\n`, 4, 3, 'json.missingComma', /a comma is missing before the string “animations”/, /falta una coma antes de la cadena “animations”/],
  ['a trailing comma', `${GLTF_HEAD}  "nodes": [ {}, {}, ],\n  "animations": []\n}\n`, 3, 22, 'json.trailingComma', /a comma stands just before “\]”/, /hay una coma justo antes de “\]”/],
  ['a trailing comma in an object', `${GLTF_HEAD}  "nodes": [ { "name": "a", } ]\n}\n`, 3, 29, 'json.trailingComma', /before “\}”/, /antes de “\}”/],
  ['an unterminated string', `${GLTF_HEAD}  "nodes": [ { "name": "Body } ]\n}\n`, 3, 33, 'json.controlInString', /a line break inside a string/, /un salto de línea dentro de una cadena/],
  ['a string the file ends in', `${GLTF_HEAD}  "nodes": [ { "name": "Bo`, 3, 24, 'json.unclosedString', /is not closed with a double quote/, /no se cierra con comillas dobles/],
  ['a bad number', `${GLTF_HEAD}  "nodes": [ { "translation": [0, 01.5, 0] } ]\n}\n`, 3, 35, 'json.badNumber', /“01\.5” is not a number as JSON writes it/, /“01\.5” no es un número escrito como en JSON/],
  ['a number without its leading zero', `${GLTF_HEAD}  "extras": { "scale": .5 }\n}\n`, 3, 24, 'json.badNumber', /“\.5” is not a number/, /“\.5” no es un número/],
  ['a truncated file', `${GLTF_HEAD}  "nodes": [ { "name": "a" }`, 3, 29, 'json.end', /the text ends before the “\]” that closes the “\[” of line 3, column 12/, /el texto termina antes del “\]” que cierra el “\[” de la línea 3, columna 12/],
  ['a bad escape', `${GLTF_HEAD}  "nodes": [ { "name": "C:\\models" } ]\n}\n`, 3, 27, 'json.badEscape', /“\\m” is not an escape JSON knows/, /“\\m” no es una secuencia de escape de JSON/],
  ['a key without quotes', `${GLTF_HEAD}  nodes: []\n}\n`, 3, 3, 'json.keyExpected', /a key in double quotes was expected, not “nodes”/, /se esperaba una clave entre comillas dobles, no “nodes”/],
  ['a byte-order mark inside', `${GLTF_HEAD}  "nodes": [\uFEFF]\n}\n`, 3, 13, 'json.bom', /byte-order mark/, /marca de orden de bytes/],
  ['a bracket that closes the wrong thing', `${GLTF_HEAD}  "nodes": [ { "name": "a" ] }\n}\n`, 3, 28, 'json.closeMismatch', /“\]” cannot close the “\{” of line 3, column 14; it closes with “\}”/, /“\]” no puede cerrar el “\{” de la línea 3, columna 14/],
  ['text after the document', `${GLTF_HEAD}  "nodes": []\n}\n}\n`, 5, 1, 'json.afterEnd', /“\}” follows the end/, /“\}” sigue al final/],
];

describe('where a glTF’s JSON breaks, in the app’s words', () => {
  it.each(cases)('finds the line and column of %s', (_what, text, line, column, key, english, spanish) => {
    const found = jsonSyntaxError(text);
    expect(found).not.toBeNull();
    expect({ line: found!.line, column: found!.column, key: found!.problem.key }).toEqual({ line, column, key });
    const en = englishText(found!.problem);
    expect(en).toMatch(english);
    setLocale('es');
    // Said as the import's detail says it: quoting the file (its “01.5” keeps its point).
    const es = problemWords(found!.problem, true);
    expect(es).toMatch(spanish);
    // None of the engine's words, in either language.
    for (const words of [en, es]) {
      expect(words).not.toMatch(ENGINE_WORDS);
      expect(words).not.toContain(engineMessage(text));
    }
  });

  it('counts the column in characters, not UTF-16 units', () => {
    expect(jsonSyntaxError('{"name": "🌍" "x": 1}')).toMatchObject({ line: 1, column: 14 });
  });

  it('reads a text that starts with a byte-order mark, and JSON as JSON', () => {
    expect(jsonSyntaxError('\uFEFF{"asset": {"version": "2.0"}}')).toBeNull();
    expect(jsonSyntaxError('{"a": [1, 2.5e-3, -0, true, null, "x\\u00e9"]}')).toBeNull();
    expect(jsonSyntaxError('   ')!.problem.key).toBe('json.empty');
  });

  it('says where and what in the import’s error, in English for the API and in Spanish beside the control', () => {
    const text = `${GLTF_HEAD}  "nodes": [ {}, {}, ],\n  "animations": []\n}\n`;
    const read = readTracks(text);
    expect(read.ok).toBe(false);
    if (read.ok) return;
    expect(read.error).toBe('line 3: the JSON could not be read at column 22: a comma stands just before “]”: JSON allows none after the last item');
    expect(read.line).toBe(3);
    setLocale('es');
    expect(importErrorText(read)).toBe('línea 3: no se pudo leer el JSON en la columna 22: hay una coma justo antes de “]”: JSON no admite ninguna tras el último elemento');
    expect(importErrorText(read)).not.toMatch(ENGINE_WORDS);
  });

  it('in a glb, names the line and column within its JSON chunk', () => {
    const json = new TextEncoder().encode('{"asset": {"version": "2.0"},\n "nodes": [1 2]}  ');
    const bytes = new Uint8Array(20 + json.length);
    const view = new DataView(bytes.buffer);
    view.setUint32(0, 0x46546c67, true);
    view.setUint32(4, 2, true);
    view.setUint32(8, bytes.length, true);
    view.setUint32(12, json.length, true);
    view.setUint32(16, 0x4e4f534a, true);
    bytes.set(json, 20);
    const read = readTracks(bytes);
    expect(read.ok).toBe(false);
    if (read.ok) return;
    expect(read.error).toBe('byte 20: the JSON could not be read at line 2, column 14 of the JSON chunk: a comma is missing before “2”');
    setLocale('es');
    expect(importErrorText(read)).toBe('byte 20: no se pudo leer el JSON en la línea 2, columna 14 del fragmento JSON: falta una coma antes de “2”');
  });
});
