// The Share panel: the link to the scene (./share/linkSection.ts), import of VRML97 / X3D
// worlds, glTF animations and BVH motion capture (./share/importSection.ts), and export of
// playable worlds, glTF and a PNG of the views (./share/exportSection.ts).
import type { ImportResult } from '../exchange/importResult';
import type { ImportOptions, ImportReport } from '../exchange/trackImport';
import type { Commands } from '../model/commands';
import type { Store } from '../model/store';
import { ExportSection } from './share/exportSection';
import { ImportSection } from './share/importSection';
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
  whenShown(mount: () => void): void;
  /** Asks the 3D views to draw now (for the PNG); absent without WebGL. */
  readonly requestRender?: () => void;
}

export interface Share {
  /** Imports text or bytes (any format trackImport reads) as the file picker does. */
  importData(data: string | Uint8Array, options?: ImportOptions): ImportResult;
  /** The last successful import's report, or null. */
  lastImport(): ImportReport | null;
  showLinkNotice(message: string): void;
}

export function mountShare({ store, commands, panel, actions, app, showPanel, whenShown, requestRender }: ShareDeps): Share {
  const link = new LinkSection(store, commands, actions, app, showPanel);
  panel.replaceChildren(link.element);
  let imports: ImportSection | null = null;
  const build = (): ImportSection => {
    if (imports) return imports;
    imports = new ImportSection(store, commands);
    panel.append(imports.element, new ExportSection(store, commands, requestRender).element);
    return imports;
  };
  whenShown(() => void build());
  return {
    importData: (data, options) => build().importData(data, options),
    lastImport: () => imports?.lastReport ?? null,
    showLinkNotice: (message) => link.showNotice(message),
  };
}
