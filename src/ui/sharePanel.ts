// Sharing and exchange: "Copy link" (the URL hash always holds the scene, see
// model/urlState.ts), import of VRML97 / X3D worlds, glTF animations and BVH motion capture by
// paste or file (src/exchange/trackImport.ts), with the choice of track, the reduction
// tolerance, the Euler filter and a report of what was read; export of the scene as playable
// VRML97 / X3D worlds and as glTF binary, and a PNG of the views. Also the notice shown when a
// link cannot be opened.
import { DEFAULT_TOLERANCE_DEG, MAX_IMPORT_BYTES, MAX_TOLERANCE_DEG, MIN_TOLERANCE_DEG, buildImport, readTracks, type ImportOptions, type ImportReport, type ParsedFile } from '../exchange/trackImport';
import { exportWorld, WORLD_FILES, type WorldFormat } from '../exchange/worldExport';
import { describeImport } from '../exchange/importReport';
import { el, setText } from '../dom/el';
import type { Commands } from '../model/commands';
import type { Store } from '../model/store';
import { encodeScene } from '../model/urlState';
import type { ImportResult } from '../exchange/importResult';
import './sharePanel.css';

/** Files up to this size are shown in the text field after reading; bigger ones are not. */
const SHOW_TEXT_BYTES = 200_000;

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
  /** Imports text or bytes (any format trackImport reads) as the file picker does. */
  importData(data: string | Uint8Array, options?: ImportOptions): ImportResult;
  /** The last successful import's report, or null. */
  lastImport(): ImportReport | null;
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
  const importSection = section('Import', 'share-import-title');
  const importHelp = el(
    'p',
    'share-help',
    'VRML97 and X3D worlds (classic or XML), glTF animations (.gltf, .glb) and BVH motion capture. A key is timed by the TimeSensor routed into its interpolator (1 s without one); long tracks are reduced to the fewest keys within the tolerance. A failed import changes nothing.',
  );
  const importLabel = el('label', 'share-label', 'Interpolator text, world, glTF JSON or BVH');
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
  fileInput.accept = '.wrl,.x3dv,.x3d,.gltf,.glb,.bvh,.txt,model/vrml,model/x3d+vrml,model/x3d+xml,model/gltf+json,model/gltf-binary,text/plain';
  fileLabel.append(document.createTextNode('Import from a file '), fileInput);
  const importRow = el('div', 'share-row');
  importRow.append(importButton, example);

  // What the last import read, and the choices that re-import it: track, tolerance, filter.
  const result = el('div', 'share-import-result');
  result.hidden = true;
  const trackLabel = el('label', 'share-label', 'Track');
  const trackSelect = el('select', 'share-track');
  trackSelect.id = 'share-import-track';
  trackLabel.htmlFor = trackSelect.id;
  const toleranceLabel = el('label', 'share-inline', 'Reduction tolerance (°) ');
  const toleranceInput = el('input', 'share-tolerance');
  toleranceInput.type = 'number';
  toleranceInput.min = String(MIN_TOLERANCE_DEG);
  toleranceInput.max = String(MAX_TOLERANCE_DEG);
  toleranceInput.step = '0.1';
  toleranceInput.value = String(DEFAULT_TOLERANCE_DEG);
  toleranceInput.id = 'share-import-tolerance';
  toleranceLabel.htmlFor = toleranceInput.id;
  const toleranceError = el('p', 'field-error');
  toleranceError.id = 'share-import-tolerance-error';
  toleranceError.setAttribute('aria-live', 'polite');
  toleranceInput.setAttribute('aria-describedby', toleranceError.id);
  toleranceLabel.append(toleranceInput);
  const filterLabel = el('label', 'share-inline');
  const filterInput = el('input');
  filterInput.type = 'checkbox';
  filterInput.id = 'share-import-filter';
  filterLabel.append(filterInput, document.createTextNode(' Euler filter: make the angle curves continuous'));
  const optionsRow = el('div', 'share-row share-options');
  optionsRow.append(toleranceLabel, filterLabel);
  const reportTitle = el('h4', 'share-report-title', 'What was read');
  reportTitle.id = 'share-import-report-title';
  const report = el('ul', 'share-report');
  report.setAttribute('aria-labelledby', reportTitle.id);
  result.append(trackLabel, trackSelect, optionsRow, toleranceError, reportTitle, report);
  importSection.append(importHelp, importLabel, importArea, importError, importRow, fileLabel, result);

  let parsed: ParsedFile | null = null;
  let lastReport: ImportReport | null = null;
  let choice: ImportOptions = {};

  const showError = (message: string) => {
    importArea.setAttribute('aria-invalid', message === '' ? 'false' : 'true');
    setText(importError, message);
  };

  const failed = (r: { error: string; line: number; where?: string }): ImportResult =>
    r.where === undefined ? { ok: false, error: r.error, line: r.line } : { ok: false, error: r.error, line: r.line, where: r.where };

  /** Builds the scene input for `file` with `options` and applies it: one undo step. */
  const apply = (file: ParsedFile, options: ImportOptions): ImportResult => {
    const { scene } = store.get();
    const built = buildImport(file, scene, options);
    if (!built.ok) return failed(built);
    try {
      commands.setScene(built.input, built.summary);
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      const line = file.tracks[built.report.track]?.line ?? 0;
      return { ok: false, error: line > 0 ? `line ${line}: ${message}` : message, line };
    }
    parsed = file;
    choice = { ...options, track: built.report.track };
    lastReport = built.report;
    showReport(built.report);
    return { ok: true };
  };

  const importData = (data: string | Uint8Array, options: ImportOptions = {}): ImportResult => {
    const read = readTracks(data);
    if (!read.ok) return failed(read);
    return apply(read.file, options);
  };

  const runImport = (data: string | Uint8Array) => {
    const outcome = importData(data, { toleranceDeg: currentTolerance() ?? DEFAULT_TOLERANCE_DEG, eulerFilter: filterInput.checked });
    showError(outcome.ok ? '' : outcome.error);
    if (!outcome.ok) commands.notify(`Import failed: ${outcome.error}`);
  };

  const currentTolerance = (): number | null => {
    const value = Number(toleranceInput.value);
    return toleranceInput.value.trim() !== '' && value >= MIN_TOLERANCE_DEG && value <= MAX_TOLERANCE_DEG ? value : null;
  };

  /** Re-imports the file read last with the choices now in the controls. */
  const reapply = (options: ImportOptions) => {
    if (!parsed) return;
    const outcome = apply(parsed, { ...choice, ...options });
    setText(toleranceError, outcome.ok ? '' : outcome.error);
    toleranceInput.setAttribute('aria-invalid', String(!outcome.ok));
    if (!outcome.ok) {
      commands.notify(`Import failed: ${outcome.error}`);
      if (lastReport) syncControls(lastReport);
    }
  };

  const syncControls = (r: ImportReport) => {
    trackSelect.value = String(r.track);
    toleranceInput.value = String(r.toleranceDeg);
    filterInput.checked = r.eulerFilter;
  };

  const showReport = (r: ImportReport) => {
    result.hidden = false;
    trackSelect.replaceChildren(
      ...r.tracks.map((t, i) => {
        const option = el('option', undefined, t.unusable ? `${t.label} — ${t.unusable}` : t.label);
        option.value = String(i);
        option.disabled = t.unusable !== null;
        return option;
      }),
    );
    trackSelect.disabled = r.tracks.length < 2;
    syncControls(r);
    setText(toleranceError, '');
    toleranceInput.setAttribute('aria-invalid', 'false');
    toleranceInput.disabled = !r.reduced;
    report.replaceChildren(...describeImport(r).map(([term, text]) => {
      const item = el('li');
      item.append(el('strong', undefined, `${term}: `), document.createTextNode(text));
      return item;
    }));
  };

  importButton.addEventListener('click', () => runImport(importArea.value));
  example.addEventListener('click', () => {
    importArea.value = LECTURE_EXAMPLE;
    importArea.focus();
  });
  fileInput.addEventListener('change', async () => {
    const file = fileInput.files?.[0];
    fileInput.value = '';
    if (!file) return;
    if (file.size > MAX_IMPORT_BYTES) {
      showError(`${file.name} is ${file.size} bytes; at most ${MAX_IMPORT_BYTES} are read, so it was not opened.`);
      return;
    }
    const bytes = new Uint8Array(await file.arrayBuffer());
    const binary = /\.glb$/i.test(file.name) || (bytes[0] === 0x67 && bytes[1] === 0x6c && bytes[2] === 0x54 && bytes[3] === 0x46);
    if (!binary && bytes.length <= SHOW_TEXT_BYTES) importArea.value = new TextDecoder().decode(bytes);
    else importArea.value = '';
    runImport(bytes);
  });
  trackSelect.addEventListener('change', () => reapply({ track: Number(trackSelect.value) }));
  toleranceInput.addEventListener('change', () => {
    const value = currentTolerance();
    if (value === null) {
      toleranceInput.setAttribute('aria-invalid', 'true');
      setText(toleranceError, `The tolerance is a number of degrees from ${MIN_TOLERANCE_DEG} to ${MAX_TOLERANCE_DEG}.`);
      return;
    }
    reapply({ toleranceDeg: value });
  });
  filterInput.addEventListener('change', () => reapply({ eulerFilter: filterInput.checked }));

  // ---- export ----------------------------------------------------------------------------
  const exportSection = section('Export', 'share-export-title');
  const exportHelp = el(
    'p',
    'share-help',
    'A complete world that VRML and X3D browsers play as the lab does (its TimeSensor drives the keys; the Z-up lab is turned to Y-up), or the bodies animated in a glTF file that Blender and glTF viewers open.',
  );
  const exportRow = el('div', 'share-row');
  const worldButtons = (Object.keys(WORLD_FILES) as WorldFormat[]).map((format) => {
    const b = button(`Export ${WORLD_FILES[format].label} (${WORLD_FILES[format].name.replace(/^.*\./, '.')})`);
    b.addEventListener('click', () => exportText(format));
    return b;
  });
  const glb = button('Export glTF (.glb)');
  const png = button('Save PNG of the views');
  exportRow.append(...worldButtons, glb, png);
  const exportNote = el('p', 'field-notice share-export-note');
  exportNote.setAttribute('aria-live', 'polite');
  const outLabel = el('label', 'share-label', 'Exported text');
  const outArea = el('textarea', 'share-text');
  outArea.id = 'share-export-text';
  outArea.rows = 7;
  outArea.readOnly = true;
  outArea.spellcheck = false;
  outLabel.htmlFor = outArea.id;
  exportSection.append(exportHelp, exportRow, exportNote, outLabel, outArea);

  const exportText = (format: WorldFormat) => {
    const { text, summary } = exportWorld(store.get().scene, format);
    outArea.value = text;
    download(WORLD_FILES[format].name, WORLD_FILES[format].mime, text);
    setText(exportNote, summary);
    commands.notify(summary);
  };

  glb.addEventListener('click', async () => {
    glb.disabled = true;
    try {
      const { exportGlb } = await import('../exchange/gltfExport');
      const { data, summary } = await exportGlb(store.get().scene);
      download('gimbal-lab.glb', 'model/gltf-binary', data);
      setText(exportNote, summary);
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
    importData,
    lastImport: () => lastReport,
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
