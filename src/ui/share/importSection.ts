// Import: VRML97 / X3D worlds, glTF animations and BVH motion capture, pasted or from a file
// (src/exchange/trackImport.ts reads them), with the choice of track, the reduction tolerance,
// the Euler filter, and a report of what was read. Every import is one undo step through
// commands.setScene; a failed import changes nothing and says why beside the text.
import { button, el, setText } from '../../dom/el';
import { t } from '../../i18n';
import { importErrorText, importFailure, sameProblem } from '../../text/importProblem';
import { describeImport } from '../../exchange/importReport';
import type { ImportResult } from '../../exchange/importResult';
import {
  buildImport, DEFAULT_TOLERANCE_DEG, MAX_IMPORT_BYTES, MAX_TOLERANCE_DEG, MIN_TOLERANCE_DEG, readFiles, readTracks,
  type ImportOptions, type ImportReport, type NamedFile, type ParsedFile, type ReadResult, type TimeWindow, type TrackSource,
} from '../../exchange/trackImport';
import type { Commands } from '../../model/commands';
import type { Store } from '../../model/store';
import { ImportWindow } from './importWindow';
import { section } from './section';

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

/** Indentation per level of a skeleton in the track list (an em space: option text keeps no markup). */
const INDENT = '\u2003';

/** A track as the picker lists it, indented by its depth in the file's hierarchy: why it cannot be used, or that it does not move. */
function trackOptionText(track: TrackSource): string {
  const label = INDENT.repeat(track.depth) + track.label;
  if (track.unusable) return t('import.unusable', { track: label, why: track.unusable });
  return track.still ? t('import.still', { track: label }) : label;
}

function failed(r: { error: string; line: number; where?: string }): ImportResult {
  return sameProblem(r, r.where === undefined ? { ok: false, error: r.error, line: r.line } : { ok: false, error: r.error, line: r.line, where: r.where });
}

/** The choices that re-import the last file (track, tolerance, filter) and the report of what it read. */
class ImportResultBox {
  readonly element = el('div', 'share-import-result');
  readonly track = el('select', 'share-track');
  readonly tolerance = el('input', 'share-tolerance');
  readonly toleranceError = el('p', 'field-error');
  readonly filter = el('input');
  /** Local rotation or world orientation (BVH joints, glTF nodes). */
  readonly space = el('select', 'share-space');
  private readonly spaceLabel = el('label', 'share-inline', `${t('import.rotation')} `);
  private readonly report = el('ul', 'share-report');
  /** Set by the section: a window was chosen (null: the whole clip). */
  onWindow: (chosen: TimeWindow | null) => void = () => {};
  readonly timeWindow = new ImportWindow((chosen) => this.onWindow(chosen));

  constructor() {
    this.element.hidden = true;
    const trackLabel = el('label', 'share-label', t('import.track'));
    this.track.id = 'share-import-track';
    trackLabel.htmlFor = this.track.id;
    const toleranceLabel = el('label', 'share-inline', `${t('import.toleranceLabel')} `);
    Object.assign(this.tolerance, { type: 'number', min: String(MIN_TOLERANCE_DEG), max: String(MAX_TOLERANCE_DEG), step: '0.1' });
    this.tolerance.value = String(DEFAULT_TOLERANCE_DEG);
    this.tolerance.id = 'share-import-tolerance';
    toleranceLabel.htmlFor = this.tolerance.id;
    this.toleranceError.id = 'share-import-tolerance-error';
    this.toleranceError.setAttribute('aria-live', 'polite');
    this.tolerance.setAttribute('aria-describedby', this.toleranceError.id);
    toleranceLabel.append(this.tolerance);
    const filterLabel = el('label', 'share-inline');
    this.filter.type = 'checkbox';
    this.filter.id = 'share-import-filter';
    filterLabel.append(this.filter, document.createTextNode(` ${t('import.filter')}`));
    const options = el('div', 'share-row share-options');
    options.append(toleranceLabel, filterLabel, this.spaceChoice());
    const reportTitle = el('h4', 'share-report-title', t('import.reportTitle'));
    reportTitle.id = 'share-import-report-title';
    this.report.setAttribute('aria-labelledby', reportTitle.id);
    this.element.append(trackLabel, this.track, options, this.toleranceError, this.timeWindow.element, reportTitle, this.report);
  }

  /** The Rotation picker: a joint's local rotation or its world orientation (its parents composed). */
  private spaceChoice(): HTMLElement {
    this.space.id = 'share-import-space';
    this.spaceLabel.htmlFor = this.space.id;
    for (const [value, text] of [['local', t('import.space', { space: 'local' })], ['world', t('import.space', { space: 'world' })]] as const) {
      const option = el('option', undefined, text);
      option.value = value;
      this.space.append(option);
    }
    this.spaceLabel.append(this.space);
    this.spaceLabel.hidden = true;
    return this.spaceLabel;
  }

  /** The tolerance typed, or null when it is not a number of degrees in range. */
  toleranceValue(): number | null {
    const value = Number(this.tolerance.value);
    return this.tolerance.value.trim() !== '' && value >= MIN_TOLERANCE_DEG && value <= MAX_TOLERANCE_DEG ? value : null;
  }

  setToleranceError(message: string): void {
    setText(this.toleranceError, message);
    this.tolerance.setAttribute('aria-invalid', String(message !== ''));
  }

  sync(r: ImportReport): void {
    this.track.value = String(r.track);
    this.space.value = r.space;
    this.spaceLabel.hidden = (r.tracks[r.track]?.chain.length ?? 0) === 0;
    this.tolerance.value = String(r.toleranceDeg);
    this.filter.checked = r.eulerFilter;
  }

  /** Hidden and empty: no file is loaded. */
  clear(): void {
    this.element.hidden = true;
    this.track.replaceChildren();
    this.report.replaceChildren();
    this.tolerance.value = String(DEFAULT_TOLERANCE_DEG);
    this.setToleranceError('');
  }

  private listTracks(tracks: readonly TrackSource[]): void {
    this.track.replaceChildren(
      ...tracks.map((t, i) => {
        const option = el('option', undefined, trackOptionText(t));
        option.value = String(i);
        option.disabled = t.unusable !== null;
        return option;
      }),
    );
    this.track.disabled = tracks.length < 2;
  }

  /** A file read whose chosen track could not be built: its tracks and the tolerance, no report. */
  showTracks(file: ParsedFile, options: ImportOptions): void {
    this.element.hidden = false;
    this.listTracks(file.tracks);
    const first = file.tracks.findIndex((t) => !t.unusable);
    this.track.value = String(typeof options.track === 'number' ? options.track : Math.max(first, 0));
    this.tolerance.value = String(options.toleranceDeg ?? DEFAULT_TOLERANCE_DEG);
    this.tolerance.disabled = false;
    this.space.value = options.space ?? 'local';
    const track = file.tracks[Number(this.track.value)];
    if (track) this.timeWindow.show(track.clip, options.window ?? null);
    this.report.replaceChildren();
  }

  show(r: ImportReport): void {
    this.element.hidden = false;
    this.listTracks(r.tracks);
    this.sync(r);
    this.timeWindow.show(r.clip, r.window);
    this.setToleranceError('');
    this.tolerance.disabled = !r.reduced;
    this.report.replaceChildren(
      ...describeImport(r).map(([term, text]) => {
        const item = el('li');
        item.append(el('strong', undefined, `${term}: `), document.createTextNode(text));
        return item;
      }),
    );
  }
}

export class ImportSection {
  readonly element = section(t('import.title'), 'share-import-title');
  private readonly area = el('textarea', 'share-text');
  private readonly error = el('p', 'field-error');
  private readonly result = new ImportResultBox();
  private parsed: ParsedFile | null = null;
  private choice: ImportOptions = {};
  /** What the last successful import read. */
  lastReport: ImportReport | null = null;

  constructor(private readonly store: Store, private readonly commands: Commands) {
    const help = el(
      'p',
      'share-help',
      t('import.help'),
    );
    const label = el('label', 'share-label', t('import.textLabel'));
    this.area.id = 'share-import-text';
    this.area.rows = 7;
    this.area.spellcheck = false;
    label.htmlFor = this.area.id;
    this.error.id = 'share-import-error';
    this.error.setAttribute('aria-live', 'polite');
    this.area.setAttribute('aria-describedby', this.error.id);
    const row = el('div', 'share-row');
    row.append(
      button(t('import.run'), () => this.run(this.area.value)),
      button(t('import.example'), () => {
        this.area.value = LECTURE_EXAMPLE;
        this.area.focus();
      }),
    );
    this.element.append(help, label, this.area, this.error, row, this.filePicker(), this.result.element);
    this.listenToChoices();
  }

  private filePicker(): HTMLElement {
    const label = el('label', 'share-file');
    const input = el('input');
    input.type = 'file';
    input.multiple = true;
    input.accept = '.wrl,.x3dv,.x3d,.gltf,.glb,.bin,.bvh,.txt,model/vrml,model/x3d+vrml,model/x3d+xml,model/gltf+json,model/gltf-binary,application/octet-stream,text/plain';
    label.append(document.createTextNode(`${t('import.fileLabel')} `), input);
    input.addEventListener('change', () => {
      const files = [...(input.files ?? [])];
      input.value = '';
      void this.openFiles(files);
    });
    // Files dropped anywhere on the section are read the same way.
    this.element.addEventListener('dragover', (event) => {
      if (!event.dataTransfer?.types.includes('Files')) return;
      event.preventDefault();
      event.dataTransfer.dropEffect = 'copy';
    });
    this.element.addEventListener('drop', (event) => {
      const files = [...(event.dataTransfer?.files ?? [])];
      if (files.length === 0) return;
      event.preventDefault();
      void this.openFiles(files);
    });
    return label;
  }

  /** Reads files picked or dropped together (one model and its buffers) and imports the model. */
  private async openFiles(files: readonly File[]): Promise<void> {
    if (files.length === 0) return;
    const big = files.find((f) => f.size > MAX_IMPORT_BYTES);
    if (big) {
      this.forgetFile();
      this.showError(t('import.fileTooBig', { name: big.name, size: String(big.size), max: String(MAX_IMPORT_BYTES) }));
      return;
    }
    const named: NamedFile[] = await Promise.all(files.map(async (f) => ({ name: f.name, bytes: new Uint8Array(await f.arrayBuffer()) })));
    const read = readFiles(named);
    const main = named.find((f) => f.name === read.name);
    const binary = !main || /\.glb$/i.test(main.name) || (main.bytes[0] === 0x67 && main.bytes[1] === 0x6c && main.bytes[2] === 0x54 && main.bytes[3] === 0x46);
    this.area.value = !binary && main.bytes.length <= SHOW_TEXT_BYTES ? new TextDecoder().decode(main.bytes) : '';
    this.finish(this.importRead(read, this.newFileOptions()));
  }

  private listenToChoices(): void {
    const { track, tolerance, filter } = this.result;
    track.addEventListener('change', () => this.reapply({ track: Number(track.value) }));
    tolerance.addEventListener('change', () => {
      const value = this.result.toleranceValue();
      if (value === null) this.result.setToleranceError(t('import.toleranceRange', { min: String(MIN_TOLERANCE_DEG), max: String(MAX_TOLERANCE_DEG) }));
      else this.reapply({ toleranceDeg: value });
    });
    filter.addEventListener('change', () => this.reapply({ eulerFilter: filter.checked }));
    this.result.onWindow = (chosen) => this.reapply({ window: chosen ?? undefined });
    this.result.space.addEventListener('change', () => this.reapply({ space: this.result.space.value === 'world' ? 'world' : 'local' }));
  }

  private showError(message: string): void {
    this.area.setAttribute('aria-invalid', message === '' ? 'false' : 'true');
    setText(this.error, message);
  }

  /** Reads `data` and applies its track with `options`: window.gimbalLab.importText/importBytes. */
  importData(data: string | Uint8Array, options: ImportOptions = {}): ImportResult {
    return this.importRead(readTracks(data), options);
  }

  /**
   * Applies a newly read file. A file that cannot be read clears the previous file's track list
   * and report; one that reads but whose track cannot be built shows its own track list, so the
   * student can pick another track or tolerance.
   */
  private importRead(read: ReadResult, options: ImportOptions): ImportResult {
    if (!read.ok) {
      this.forgetFile();
      return failed(read);
    }
    const outcome = this.apply(read.file, options);
    if (!outcome.ok) {
      this.forgetFile();
      this.parsed = read.file;
      this.choice = { ...options };
      this.result.showTracks(read.file, options);
    }
    return outcome;
  }

  /** The previous file is gone: no track list, no report, nothing to re-import. */
  private forgetFile(): void {
    this.parsed = null;
    this.choice = {};
    this.lastReport = null;
    this.result.clear();
  }

  /** Options for a file just opened: the default tolerance (each file starts afresh), the filter as set. */
  private newFileOptions(): ImportOptions {
    return { toleranceDeg: DEFAULT_TOLERANCE_DEG, eulerFilter: this.result.filter.checked };
  }

  /** Builds the scene input for `file` with `options` and applies it: one undo step. */
  private apply(file: ParsedFile, options: ImportOptions): ImportResult {
    const built = buildImport(file, this.store.get().scene, options);
    if (!built.ok) return failed(built);
    try {
      this.commands.setScene(built.input, built.summary);
    } catch (error) {
      const message = error instanceof Error ? error.message : String(error);
      const line = file.tracks[built.report.track]?.line ?? 0;
      return line > 0 ? importFailure('import.atLine', { line: String(line), detail: message }, line) : { ok: false, error: message, line };
    }
    this.parsed = file;
    this.choice = { ...options, track: built.report.track };
    this.lastReport = built.report;
    this.result.show(built.report);
    return { ok: true };
  }

  private finish(outcome: ImportResult): void {
    this.showError(outcome.ok ? '' : importErrorText(outcome));
    if (!outcome.ok) this.commands.notify(t('import.failed', { error: importErrorText(outcome) }));
  }

  private run(data: string | Uint8Array): void {
    this.finish(this.importData(data, this.newFileOptions()));
  }

  /** Re-imports the file read last with the choices now in the controls. */
  private reapply(options: ImportOptions): void {
    if (!this.parsed) return;
    const outcome = this.apply(this.parsed, { ...this.choice, ...options });
    this.result.setToleranceError(outcome.ok ? '' : importErrorText(outcome));
    if (outcome.ok) this.showError('');
    else {
      this.commands.notify(t('import.failed', { error: importErrorText(outcome) }));
      if (this.lastReport) this.result.sync(this.lastReport);
    }
  }
}
