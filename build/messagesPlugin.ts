// The message catalogues, split for loading (src/i18n/parts.ts says which message is in which
// part): `virtual:messages/<locale>/<part>` is the part of src/i18n/messages/<locale>.json, as
// a module. The first screen's script has every language's first part (src/i18n/index.ts
// imports the whole files, as Node reads them; this plugin gives it their first parts); the
// later parts are chunks of their own. The build fails if the first screen's script (the entry and what
// it imports statically) names a later message: that message would not be there yet.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Plugin } from 'vite';
import { messagesIn, partOf, type MessagePart } from '../src/i18n/parts.ts';

const PREFIX = 'virtual:messages/';
const ID = /^virtual:messages\/([a-z]{2})\/(first|later)$/;

export function messagesPlugin(): Plugin {
  let root = process.cwd();
  const file = (locale: string) => join(root, 'src/i18n/messages', `${locale}.json`);
  return {
    name: 'gimbal-lab-messages',
    // Before Vite's own resolution, which would read src/i18n/index.ts's catalogues whole.
    enforce: 'pre',
    configResolved(config) {
      root = config.root;
    },
    resolveId(id, importer) {
      if (id.startsWith(PREFIX) && ID.test(id)) return `\0${id}`;
      // src/i18n/index.ts imports the catalogues whole (as Node reads them); the app gets their first part.
      const whole = /^\.\/messages\/([a-z]{2})\.json$/.exec(id);
      if (whole && importer?.replace(/\\/g, '/').endsWith('/src/i18n/index.ts')) return `\0${PREFIX}${whole[1]}/first`;
      return null;
    },
    load(id) {
      const match = ID.exec(id.replace(/^\0/, ''));
      if (!id.startsWith('\0') || !match) return null;
      const [, locale, part] = match as unknown as [string, string, MessagePart];
      this.addWatchFile(file(locale));
      const messages = messagesIn(JSON.parse(readFileSync(file(locale), 'utf8')) as Record<string, string>, part);
      // JSON.parse of a string literal is read faster than the same object as a literal.
      return `export default JSON.parse(${JSON.stringify(JSON.stringify(messages))});\n`;
    },
    generateBundle(_options, bundle) {
      const later = Object.keys(JSON.parse(readFileSync(file('en'), 'utf8')) as Record<string, string>).filter((key) => partOf(key) === 'later');
      const chunks = new Map(Object.values(bundle).flatMap((c) => (c.type === 'chunk' ? [[c.fileName, c] as const] : [])));
      const first = new Set<string>();
      const visit = (name: string) => {
        if (first.has(name)) return;
        first.add(name);
        for (const imported of chunks.get(name)?.imports ?? []) visit(imported);
      };
      for (const chunk of chunks.values()) if (chunk.isEntry) visit(chunk.fileName);
      for (const name of first) {
        const code = chunks.get(name)?.code ?? '';
        const named = later.filter((key) => code.includes(`"${key}"`) || code.includes(`'${key}'`) || code.includes(`\`${key}\``));
        if (named.length > 0) {
          this.error(`${name} (the first screen's script) names messages of the later part: ${named.join(', ')}. Move their prefix out of LATER_PREFIXES (src/i18n/parts.ts), or the code that says them into a chunk loaded after start-up.`);
        }
      }
    },
  };
}
