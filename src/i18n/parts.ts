// Which part of a catalogue a message is in. The first screen's script carries the "first"
// part of every language (so the page is drawn in its language at once, with no wait and no
// flash of another); the "later" part is what only the panels and chunks loaded after start-up
// say (the concept check, import, the lesson panel and its editor, the readouts), in a chunk of
// its own per language, loaded right after start-up (src/i18n/index.ts: laterMessages). The
// catalogues stay one file per language; the build splits them (build/messagesPlugin.ts), and
// fails if the first screen's script names a later message.
// Imports nothing: the build's config reads it too.

/** Key prefixes (the part before the first dot) of the messages the first screen never says. */
export const LATER_PREFIXES: readonly string[] = [
  // the concept check (src/check, src/ui/check)
  'item', 'check', 'checkResults', 'checkClass', 'concept', 'checkItem',
  // import and its report (src/exchange, src/ui/share/importSection)
  'import', 'record',
  // the importers' problems with a file (src/exchange: parsers of each format)
  'vrml', 'x3d', 'world', 'proto', 'bvh', 'gltf', 'parse',
  // a glTF's JSON syntax errors (src/text/jsonSyntax.ts)
  'json',
  // the lesson file checker's problems (src/lessons/doc: schema, template, expressions, text)
  'lessonFile',
  // the lessons: panel, task card, session, presenter mode, editor, expressions
  'lesson', 'task', 'session', 'judge', 'presenter', 'editor', 'expression',
  // the lesson editor and "My lessons" (src/ui/authoring, src/lessons/authoring)
  'authoring',
  // the lessons' figures (src/lessons/figures and each lesson's widgets)
  'figure',
  // the Readouts panel
  'readouts',
];

export type MessagePart = 'first' | 'later';

export function partOf(key: string): MessagePart {
  return LATER_PREFIXES.includes(key.slice(0, key.indexOf('.'))) ? 'later' : 'first';
}

/** The messages of `catalogue` in `part`, in the catalogue's order. */
export function messagesIn(catalogue: Readonly<Record<string, string>>, part: MessagePart): Record<string, string> {
  return Object.fromEntries(Object.entries(catalogue).filter(([key]) => partOf(key) === part));
}
