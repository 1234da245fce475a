// The built-in lessons as data: `virtual:lesson-documents/<locale>` is the catalogue's
// documents (src/lessons/documents/*.md) in that language, read and checked here, once, by the
// same code the app uses (src/lessons/doc/library.ts: readLibrary), so the page only compiles
// them: it neither ships the files of every language nor parses their YAML as it starts.
import { join } from 'node:path';
import { runnerImport, type Plugin } from 'vite';
import type { readLibrary } from '../src/lessons/doc/library';
import { filesIn } from './lessonCheckPlugin.ts';
import { messagesPlugin } from './messagesPlugin.ts';

const PREFIX = 'virtual:lesson-documents/';
const ID = /^virtual:lesson-documents\/([a-zA-Z-]{2,10})$/;

/** `value` as a JavaScript literal: JSON but for −0, NaN and ±Infinity, which it keeps (a quaternion's −0 is −0). */
export function literal(value: unknown): string {
  if (typeof value === 'number') return Object.is(value, -0) ? '-0' : Number.isFinite(value) ? JSON.stringify(value) : String(value);
  if (Array.isArray(value)) return `[${value.map(literal).join(',')}]`;
  if (value !== null && typeof value === 'object') {
    return `{${Object.entries(value).filter(([, v]) => v !== undefined).map(([k, v]) => `${JSON.stringify(k)}:${literal(v)}`).join(',')}}`;
  }
  return JSON.stringify(value);
}

export function lessonDocumentsPlugin(): Plugin {
  let root = process.cwd();
  let library: Promise<{ readLibrary: typeof readLibrary }> | null = null;
  return {
    name: 'gimbal-lab-lesson-documents',
    configResolved(config) {
      root = config.root;
    },
    resolveId(id) {
      return id.startsWith(PREFIX) && ID.test(id) ? `\0${id}` : null;
    },
    async load(id) {
      const match = ID.exec(id.replace(/^\0/, ''));
      if (!id.startsWith('\0') || !match) return null;
      const files = filesIn(root, 'src/lessons/documents');
      for (const file of files) this.addWatchFile(join(root, file.file));
      // Loaded through Vite's module runner (the app's own resolution), as the build's check does.
      library ??= runnerImport<{ readLibrary: typeof readLibrary }>(join(root, 'src/lessons/doc/library.ts'), {
        root, configFile: false, logLevel: 'silent', plugins: [messagesPlugin()],
      }).then(({ module }) => module);
      const documents = (await library).readLibrary(files, match[1]);
      return `export default ${literal(documents)};\n`;
    },
    watchChange() {
      // An edited document is read again (the reading code itself may have changed too).
      library = null;
    },
  };
}
