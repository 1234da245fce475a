// The Share panel: the link to the scene (./share/linkSection.ts), import of VRML97 / X3D
// worlds, glTF animations and BVH motion capture (./share/importSection.ts), and export of
// playable worlds, glTF and a PNG of the views (./share/exportSection.ts).
import type { ImportResult } from '../exchange/importResult';
import type { ImportOptions, ImportReport } from '../exchange/trackImport';
import type { Commands } from '../model/commands';
import type { Store } from '../model/store';
import { laterMessages } from '../i18n';
import type { ImportSection } from './share/importSection';
import { LinkSection } from './share/linkSection';
import './sharePanel.css';

export interface ShareDeps {
  readonly store: Store;
  readonly commands: Commands;
  readonly panel: HTMLElement;
  /** #header-actions: the Copy link button goes here. */
  readonly actions: HTMLElement;
  /** Where the bad-link notice appears (main#app). */
  readonly app: HTMLElement;
  /** Selects the Share tab. */
  showPanel(): void;
  /** Calls `mount` when the Share tab is first shown (its import and export are built then, or on first use). */
  whenShown(mount: () => () => void): void;
  /** Asks the 3D views to draw now (for the PNG); absent without WebGL. */
  readonly requestRender?: () => void;
}

export interface Share {
  /** Imports text or bytes (any format trackImport reads) as the file picker does. */
  importData(data: string | Uint8Array, options?: ImportOptions): ImportResult;
  /** The last successful import's report, or null. */
  lastImport(): ImportReport | null;
  showLinkNotice(message: string): void;
  /** Back to a fresh page's panel: no notice, import and export built anew when next shown or used (window.gimbalLab.reset). */
  reset(): void;
  /** Resolves when import and export are loaded (window.gimbalLab.ready waits for it). */
  readonly loaded: Promise<void>;
}

export function mountShare({ store, commands, panel, actions, app, showPanel, whenShown, requestRender }: ShareDeps): Share {
  const link = new LinkSection(store, commands, actions, app, showPanel);
  panel.replaceChildren(link.element);
  type Sections = typeof import('./share/exchangeSections');
  let sections: Sections | null = null;
  let imports: ImportSection | null = null;
  let built: HTMLElement[] = [];
  const build = (): ImportSection | null => {
    if (imports || !sections) return imports;
    imports = new sections.ImportSection(store, commands);
    built = [imports.element, new sections.ExportSection(store, commands, requestRender).element];
    panel.append(...built);
    return imports;
  };
  const takeDown = () => {
    for (const element of built) element.remove();
    built = [];
    imports = null;
  };
  let shown = false;
  whenShown(() => {
    shown = true;
    build();
    return () => {
      shown = false;
      takeDown();
    };
  });
  // Import's messages are in the catalogues' later part: the chunk runs once they are in.
  const loaded = laterMessages().then(() => import('./share/exchangeSections')).then((module) => {
    sections = module;
    if (shown) build();
  });
  return {
    importData(data, options) {
      const section = build();
      return section ? section.importData(data, options) : { ok: false, error: 'the importer is still loading; try again in a moment', line: 0 };
    },
    lastImport: () => imports?.lastReport ?? null,
    showLinkNotice: (message) => link.showNotice(message),
    reset() {
      link.reset();
      takeDown();
    },
    loaded,
  };
}
