// src/boot.ts loads the app (main.ts) with a dynamic import, once the page's language and its
// catalogue are chosen. So that the browser does not wait for boot.ts to run before it asks for
// the app, the built index.html preloads the app's chunk, the chunks it imports and its styles,
// exactly as it would had main.ts been the page's script.
import type { Plugin } from 'vite';
import type { OutputBundle, OutputChunk } from 'rollup';

const APP = '/src/main.ts';

export function appPreloadPlugin(): Plugin {
  return {
    name: 'gimbal-lab-app-preload',
    apply: 'build',
    transformIndexHtml: {
      order: 'post',
      handler(_html, context) {
        const bundle = context.bundle as OutputBundle | undefined;
        if (!bundle) return [];
        const chunks = Object.values(bundle).filter((c): c is OutputChunk => c.type === 'chunk');
        const app = chunks.find((c) => c.facadeModuleId?.endsWith(APP));
        if (!app) throw new Error(`appPreloadPlugin: no chunk for ${APP}`);
        // The app's chunk and every chunk it imports statically (not those the boot script already has).
        const files = new Set<string>();
        const styles = new Set<string>();
        const visit = (name: string) => {
          if (files.has(name)) return;
          files.add(name);
          const chunk = bundle[name] as OutputChunk | undefined;
          if (!chunk || chunk.type !== 'chunk') return;
          chunk.viteMetadata?.importedCss.forEach((css) => styles.add(css));
          chunk.imports.forEach(visit);
        };
        visit(app.fileName);
        const entry = chunks.find((c) => c.isEntry);
        const already = new Set([entry?.fileName, ...(entry?.imports ?? [])]);
        return [
          ...[...styles].map((href) => ({ tag: 'link', attrs: { rel: 'stylesheet', crossorigin: true, href: `./${href}` }, injectTo: 'head' as const })),
          ...[...files].filter((f) => !already.has(f)).map((href) => ({ tag: 'link', attrs: { rel: 'modulepreload', crossorigin: true, href: `./${href}` }, injectTo: 'head' as const })),
        ];
      },
    },
  };
}
