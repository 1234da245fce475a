// The teacher's class view: result files dropped or picked (many at once), or short codes
// pasted, merged into per-concept before/after bars for the class, the items most often
// missed, and a CSV export. Everything stays in this page; nothing is sent anywhere. A file
// that is not a valid record is named beside the control, with the reason, and adds nothing.
import { formatDecimal, t } from '../../i18n';
import { button, el, setText } from '../../dom/el';
import { conceptById } from '../../check/concepts';
import { ITEMS, type Form } from '../../check/items';
import { MAX_RECORD_CHARS, parseRecordOrCode, recordJson } from '../../check/record';
import { classCsv, summariseClass, type ResultRecord } from '../../check/scoring';
import { download } from '../share/section';
import { conceptBars, percentText } from './bars';

/** A class larger than this is not one teacher's drop; later files are refused. */
const MAX_RECORDS = 500;
/** How many of the most missed items are listed. */
const MISSED_SHOWN = 5;

export interface ClassView {
  readonly element: HTMLElement;
  /** Reads files (as the picker and a drop do): the test API and tests may call it too. */
  addFiles(files: readonly File[]): Promise<void>;
}

interface Batch { added: ResultRecord[]; problems: string[] }
/** A file's or a code's text, or why it was not read. */
interface Entry { label: string; text: string; error?: string }

/** Validates texts into records, skipping duplicates; names each refused one with its reason. */
function readBatch(entries: readonly Entry[], known: Set<string>, room: number): Batch {
  const batch: Batch = { added: [], problems: [] };
  for (const { label, text, error } of entries) {
    const parsed = error === undefined ? parseRecordOrCode(text) : { ok: false as const, error };
    if (!parsed.ok) batch.problems.push(t('checkClass.problem', { label, problem: parsed.error }));
    else if (batch.added.length >= room) batch.problems.push(t('checkClass.full', { label, max: MAX_RECORDS }));
    else {
      const key = recordJson(parsed.value);
      if (known.has(key)) batch.problems.push(t('checkClass.already', { label }));
      else {
        known.add(key);
        batch.added.push(parsed.value);
      }
    }
  }
  return batch;
}

async function fileEntry(file: File): Promise<Entry> {
  const label = file.name.slice(0, 60) || t('checkClass.aFile');
  if (file.size > MAX_RECORD_CHARS) return { label, text: '', error: t('checkClass.tooLarge', { size: String(file.size), max: String(MAX_RECORD_CHARS) }) };
  try {
    return { label, text: await file.text() };
  } catch {
    return { label, text: '', error: 'the file could not be read' };
  }
}

/** The class's summary: counts, bars, the most missed items. */
function classSummary(records: readonly ResultRecord[]): HTMLElement {
  const box = el('div', 'check-class-summary');
  if (records.length === 0) {
    box.append(el('p', 'field-notice', t('checkClass.empty')));
    return box;
  }
  const c = summariseClass(records);
  const gain = c.gain === null ? t('checkClass.noGain') : t('checkClass.gain', { gain: formatDecimal(c.gain, 2), matched: c.matched });
  box.append(
    el('p', 'check-score', t('checkClass.summary', { students: c.students, matched: c.matched, before: percentText(c.pre), after: percentText(c.post), gain })),
    conceptBars(t('checkClass.perConcept'), c.perConcept),
  );
  const heading = el('h4', undefined, t('checkClass.missedTitle'));
  const list = el('ol', 'check-missed');
  for (const m of c.missed.slice(0, MISSED_SHOWN)) {
    const item = ITEMS[m.id[0] as Form].find((i) => i.id === m.id)!;
    const entry = el('li');
    entry.append(el('strong', undefined, `${t('checkClass.missed', { id: m.id, concept: conceptById(m.concept).title, missed: m.missed, taken: m.taken })} `), document.createTextNode(item.prompt));
    list.append(entry);
  }
  box.append(heading, list);
  return box;
}

function dropZone(onFiles: (files: File[]) => void, describedBy: string): HTMLElement {
  const zone = el('div', 'check-drop');
  const label = el('label', 'check-label', t('checkClass.files'));
  const input = el('input');
  input.type = 'file';
  input.multiple = true;
  input.accept = '.json,application/json,.txt,text/plain';
  input.id = 'check-class-files';
  input.setAttribute('aria-describedby', describedBy);
  label.htmlFor = input.id;
  input.addEventListener('change', () => {
    const files = [...(input.files ?? [])];
    input.value = '';
    if (files.length) onFiles(files);
  });
  zone.addEventListener('dragover', (event) => {
    event.preventDefault();
    zone.classList.add('is-over');
  });
  zone.addEventListener('dragleave', () => zone.classList.remove('is-over'));
  zone.addEventListener('drop', (event) => {
    event.preventDefault();
    zone.classList.remove('is-over');
    const files = [...(event.dataTransfer?.files ?? [])];
    if (files.length) onFiles(files);
  });
  zone.append(label, input);
  return zone;
}

/** The pasted-codes field and its button. */
function codeField(onCodes: (text: string) => void, describedBy: string): HTMLElement {
  const wrap = el('div', 'check-codes');
  const label = el('label', 'check-label', t('checkClass.codes'));
  const area = el('textarea', 'check-codes-text');
  area.id = 'check-class-codes';
  area.rows = 3;
  area.spellcheck = false;
  area.setAttribute('aria-describedby', describedBy);
  label.htmlFor = area.id;
  const add = button(t('checkClass.add'), () => {
    onCodes(area.value);
    area.value = '';
  });
  wrap.append(label, area, add);
  return wrap;
}

export function classView(): ClassView {
  const records: ResultRecord[] = [];
  const known = new Set<string>();
  const element = el('details', 'check-class');
  element.append(el('summary', undefined, t('checkClass.title')));
  const help = el('p', 'field-notice', t('checkClass.help'));
  const message = el('p', 'field-error');
  message.id = 'check-class-message';
  message.setAttribute('aria-live', 'polite');
  const summaryBox = el('div');
  const render = () => summaryBox.replaceChildren(classSummary(records));
  const take = (entries: Entry[]) => {
    const batch = readBatch(entries, known, MAX_RECORDS - records.length);
    records.push(...batch.added);
    const added = batch.added.length ? `${t('checkClass.added', { count: batch.added.length })} ` : '';
    setText(message, batch.problems.length ? t('checkClass.notAdded', { added, problems: batch.problems.join(' ') }) : '');
    render();
  };
  const addFiles = async (files: readonly File[]) => take(await Promise.all(files.map(fileEntry)));
  const onCodes = (text: string) =>
    take(text.split(/\r?\n/).map((line) => line.trim()).filter(Boolean).map((code, i) => ({ label: t('checkClass.codeLabel', { n: i + 1 }), text: code })));
  const row = el('div', 'check-row');
  row.append(
    button(t('checkClass.csv'), () => download('gimbal-lab-class.csv', 'text/csv', classCsv(records))),
    button(t('checkClass.clear'), () => {
      records.length = 0;
      known.clear();
      setText(message, '');
      render();
    }),
  );
  element.append(help, dropZone((files) => void addFiles(files), message.id), codeField(onCodes, message.id), message, summaryBox, row);
  render();
  return { element, addFiles };
}
