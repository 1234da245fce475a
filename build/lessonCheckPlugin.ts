// The build's check of the lesson documents (docs/lesson-format.md): every file in
// src/lessons/documents/ (the catalogue, and the translations beside its documents, each
// checked against its base document) and src/lessons/templates/ (the authoring's starting
// points) is read with the same schema the app uses, and any error fails the build as
// "file:line: field: message". Runs when the dev server starts and at every build.
import { readdirSync, readFileSync } from 'node:fs';
import { join, relative } from 'node:path';
import { runnerImport, type Plugin } from 'vite';
import type { checkLessonFolders } from '../src/lessons/doc/folders';
import { messagesPlugin } from './messagesPlugin.ts';

export function filesIn(root: string, folder: string) {
  const dir = join(root, folder);
  return readdirSync(dir)
    .filter((name) => name.endsWith('.md'))
    .sort()
    .map((name) => ({ file: relative(root, join(dir, name)), text: readFileSync(join(dir, name), 'utf8') }));
}

export function lessonCheckPlugin(): Plugin {
  return {
    name: 'gimbal-lab-lesson-check',
    async buildStart() {
      const root = process.cwd();
      // Loaded through Vite's module runner (the app's own resolution), not bundled into the config.
      const { module } = await runnerImport<{ checkLessonFolders: typeof checkLessonFolders }>(join(root, 'src/lessons/doc/folders.ts'), {
        configFile: false,
        logLevel: 'silent',
        plugins: [messagesPlugin()],
      });
      const errors = module.checkLessonFolders(filesIn(root, 'src/lessons/documents'), filesIn(root, 'src/lessons/templates'));
      for (const file of [...filesIn(root, 'src/lessons/documents'), ...filesIn(root, 'src/lessons/templates')]) this.addWatchFile(join(root, file.file));
      if (errors.length > 0) this.error(`The lesson documents have errors:\n${errors.join('\n')}`);
    },
  };
}
