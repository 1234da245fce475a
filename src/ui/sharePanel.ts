// Sharing and exchange: "Copy link" (the URL hash always holds the scene, see
// model/urlState.ts), import of VRML97 / X3D interpolators by paste or file, export of the
// keys as VRML97 / X3D text and as glTF binary, and a PNG of the views. Also the notice shown
// when a link cannot be opened.
import { exportInterpolatorText, importFromText, type TextFormat } from '../exchange/interpolatorText';
import { el, setText } from '../dom/el';
import type { Commands } from '../model/commands';
import type { Store } from '../model/store';
import { encodeScene } from '../model/urlState';
import type { ImportResult } from '../exchange/importResult';
import './sharePanel.css';

/** Largest file read for import: interpolator text is small; bigger files are surely something else. */
const MAX_FILE_BYTES = 1_000_000;

export const LECTURE_EXAMPLE = `#VRML V2.0 utf8
# The lecture's example (slide 10): a quarter turn about -y in one second.
DEF OI OrientationInterpolator {
  key [ 0 1 ]
  keyValue [
    0 0 1 0,
    0 -1 0 1.570796
  ]
}
`;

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
  /** Asks the 3D views to draw now (for the PNG); absent without WebGL. */
  readonly requestRender?: () => void;
}

export interface Share {
  importText(text: string): ImportResult;
  showLinkNotice(message: string): void;
}

function download(name: string, type: string, data: BlobPart): void {
  const url = URL.createObjectURL(new Blob([data], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

function section(title: string, id: string): HTMLElement {
  const s = el('section', 'share-section');
  s.setAttribute('aria-labelledby', id);
  const h = el('h3', undefined, title);
  h.id = id;
  s.append(h);
  return s;
}

function button(text: string): HTMLButtonElement {
  const b = el('button', undefined, text);
  b.type = 'button';
  return b;
}

export function mountShare({ store, commands, panel, actions, app, showPanel, requestRender }: ShareDeps): Share {
  const linkOf = () => `${location.href.split('#')[0]}#${encodeScene(store.get().scene, store.get().time)}`;

  // ---- link ------------------------------------------------------------------------------
  const copy = button('Copy link');
  copy.title = 'Copy a link that opens exactly this scene';
  actions.append(copy);
  const linkSection = section('Link to this scene', 'share-link-title');
  const linkHelp = el('p', 'share-help', 'The address bar always holds the whole scene: keys, order, methods, time and lesson. Anyone opening the link sees exactly this.');
  const linkLabel = el('label', 'share-label', 'Link');
  const linkField = el('input', 'share-link');
  linkField.type = 'text';
  linkField.readOnly = true;
  linkField.id = 'share-link-field';
  linkLabel.htmlFor = linkField.id;
  linkSection.append(linkHelp, linkLabel, linkField);

  copy.addEventListener('click', async () => {
    const link = linkOf();
    linkField.value = link;
    try {
      await navigator.clipboard.writeText(link);
      commands.notify('Link copied: it opens exactly this scene');
    } catch {
      // No clipboard (permission, old browser): show the link selected, ready for Ctrl+C.
      showPanel();
      linkField.focus();
      linkField.select();
      commands.notify('The browser did not allow copying: the link is selected in the Share panel, press Ctrl+C');
    }
  });

  // ---- import ----------------------------------------------------------------------------
  const importSection = section('Import VRML or X3D', 'share-import-title');
  const importHelp = el('p', 'share-help', 'Paste an OrientationInterpolator (VRML97 or X3D classic encoding); its keys become the keyframes, read as seconds. A failed import changes nothing.');
  const importLabel = el('label', 'share-label', 'Interpolator text');
  const importArea = el('textarea', 'share-text');
  importArea.id = 'share-import-text';
  importArea.rows = 7;
  importArea.spellcheck = false;
  importLabel.htmlFor = importArea.id;
  const importError = el('p', 'field-error');
  importError.id = 'share-import-error';
  importError.setAttribute('aria-live', 'polite');
  importArea.setAttribute('aria-describedby', importError.id);
  const importButton = button('Import');
  const example = button("Paste the lecture's example");
  const fileLabel = el('label', 'share-file');
  const fileInput = el('input');
  fileInput.type = 'file';
  fileInput.accept = '.wrl,.x3dv,.txt,model/vrml,model/x3d+vrml,text/plain';
  fileLabel.append(document.createTextNode('Import from a file '), fileInput);
  const importRow = el('div', 'share-row');
  importRow.append(importButton, example);
  importSection.append(importHelp, importLabel, importArea, importError, importRow, fileLabel);

  const importText = (text: string): ImportResult => {
    const result = importFromText(text);
    if (!result.ok) return { ok: false, error: result.error, line: result.line };
    try {
      commands.setScene(result.input, result.summary);
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      return { ok: false, error: `line ${result.line}: ${message}`, line: result.line };
    }
    return { ok: true };
  };

  const runImport = (text: string) => {
    const result = importText(text);
    importArea.setAttribute('aria-invalid', String(!result.ok));
    setText(importError, result.ok ? '' : result.error);
    if (!result.ok) commands.notify(`Import failed: ${result.error}`);
  };
  importButton.addEventListener('click', () => runImport(importArea.value));
  example.addEventListener('click', () => {
    importArea.value = LECTURE_EXAMPLE;
    importArea.focus();
  });
  fileInput.addEventListener('change', async () => {
    const file = fileInput.files?.[0];
    if (!file) return;
    if (file.size > MAX_FILE_BYTES) {
      importArea.setAttribute('aria-invalid', 'true');
      setText(importError, `${file.name} is ${file.size} bytes; interpolator files are far smaller, so it was not read.`);
      return;
    }
    const text = await file.text();
    importArea.value = text;
    runImport(text);
    fileInput.value = '';
  });

  // ---- export ----------------------------------------------------------------------------
  const exportSection = section('Export', 'share-export-title');
  const exportHelp = el('p', 'share-help', 'The keys as an OrientationInterpolator (key = time in seconds), or both bodies animated in a glTF file that Blender and other tools open.');
  const exportRow = el('div', 'share-row');
  const vrml = button('Export VRML97 (.wrl)');
  const x3d = button('Export X3D (.x3dv)');
  const glb = button('Export glTF (.glb)');
  const png = button('Save PNG of the views');
  exportRow.append(vrml, x3d, glb, png);
  const outLabel = el('label', 'share-label', 'Exported text');
  const outArea = el('textarea', 'share-text');
  outArea.id = 'share-export-text';
  outArea.rows = 7;
  outArea.readOnly = true;
  outArea.spellcheck = false;
  outLabel.htmlFor = outArea.id;
  exportSection.append(exportHelp, exportRow, outLabel, outArea);

  const exportText = (format: TextFormat) => {
    const text = exportInterpolatorText(store.get().scene, format);
    outArea.value = text;
    download(format === 'vrml' ? 'gimbal-lab.wrl' : 'gimbal-lab.x3dv', format === 'vrml' ? 'model/vrml' : 'model/x3d+vrml', text);
    commands.notify(`Exported ${store.get().scene.keyframes.length} keys as ${format === 'vrml' ? 'VRML97' : 'X3D'}`);
  };
  vrml.addEventListener('click', () => exportText('vrml'));
  x3d.addEventListener('click', () => exportText('x3d'));

  glb.addEventListener('click', async () => {
    glb.disabled = true;
    try {
      const { exportGlb } = await import('../exchange/gltfExport');
      const { data, summary } = await exportGlb(store.get().scene);
      download('gimbal-lab.glb', 'model/gltf-binary', data);
      commands.notify(summary);
    } catch (error) {
      commands.notify(`glTF export failed: ${error instanceof Error ? error.message : String(error)}`);
    } finally {
      glb.disabled = false;
    }
  });

  png.addEventListener('click', () => {
    requestRender?.();
    // After the render host's frame in this same animation frame, while its drawing buffer is intact.
    requestAnimationFrame(() => {
      try {
        const url = viewsPng();
        const a = document.createElement('a');
        a.href = url;
        a.download = 'gimbal-lab-views.png';
        a.hidden = true;
        document.body.append(a);
        a.click();
        a.remove();
        commands.notify('Saved a PNG of the views');
      } catch (error) {
        commands.notify(`The PNG could not be made: ${error instanceof Error ? error.message : String(error)}`);
      }
    });
  });

  panel.replaceChildren(linkSection, importSection, exportSection);

  // ---- bad-link notice -------------------------------------------------------------------
  const notice = el('div', 'link-notice');
  notice.setAttribute('role', 'alert');
  notice.hidden = true;
  const noticeText = el('p');
  const dismiss = button('Dismiss');
  dismiss.addEventListener('click', () => {
    notice.hidden = true;
  });
  notice.append(noticeText, dismiss);
  app.append(notice);

  return {
    importText,
    showLinkNotice(message) {
      noticeText.textContent = message;
      notice.hidden = false;
      commands.notify(message);
    },
  };
}

/** The views region as one image: the WebGL canvas, every other canvas (plots), the titles. */
function viewsPng(): string {
  const views = document.getElementById('views');
  if (!views) throw new Error('the views are not on the page');
  const box = views.getBoundingClientRect();
  const scale = window.devicePixelRatio || 1;
  const out = document.createElement('canvas');
  out.width = Math.max(1, Math.round(box.width * scale));
  out.height = Math.max(1, Math.round(box.height * scale));
  const g = out.getContext('2d');
  if (!g) throw new Error('no 2D canvas available');
  g.scale(scale, scale);
  g.fillStyle = getComputedStyle(document.documentElement).getPropertyValue('--bg').trim() || '#0d1117';
  g.fillRect(0, 0, box.width, box.height);
  for (const view of views.querySelectorAll<HTMLElement>('.view')) {
    const r = view.getBoundingClientRect();
    if (r.width < 2 || r.height < 2) continue;
    g.fillStyle = '#14181f';
    g.fillRect(r.left - box.left, r.top - box.top, r.width, r.height);
  }
  for (const canvas of views.querySelectorAll('canvas')) {
    const r = canvas.getBoundingClientRect();
    if (r.width < 2 || r.height < 2) continue;
    g.drawImage(canvas, r.left - box.left, r.top - box.top, r.width, r.height);
  }
  g.fillStyle = '#e6edf3';
  g.font = `600 ${Math.round(15 * (parseFloat(getComputedStyle(document.documentElement).fontSize) / 15))}px system-ui, sans-serif`;
  g.textBaseline = 'top';
  for (const title of views.querySelectorAll<HTMLElement>('.view-title')) {
    const r = title.getBoundingClientRect();
    if (r.width < 1) continue;
    g.fillText(title.textContent ?? '', r.left - box.left, r.top - box.top);
  }
  return out.toDataURL('image/png');
}
