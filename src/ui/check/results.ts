// The concept check's results, shown once a check is finished: scores and the gain, bars per
// concept, the lessons to revisit, each item with the student's answer and its explanation,
// and the export (a JSON file, a short code to send a teacher).
import { t } from '../../i18n';
import { button, el, setText } from '../../dom/el';
import { ITEMS } from '../../check/items';
import { parseName, recordCode, recordJson } from '../../check/record';
import { lessonsToRevisit, summarise, type Attempt, type ResultRecord } from '../../check/scoring';
import { LESSONS } from '../../lessons/catalogue';
import { download } from '../share/section';
import { conceptBars, gainText, percentText } from './bars';

export interface ResultsDeps {
  readonly record: ResultRecord;
  openLesson(id: string): void;
  /** Saves a new (validated) name into the record. */
  setName(name: string): void;
}

function summary(record: ResultRecord): HTMLElement {
  const s = summarise(record);
  const box = el('div', 'check-summary');
  box.append(
    el('p', 'check-score', t('checkResults.scores', { before: percentText(s.pre), after: percentText(s.post) })),
    el('p', 'check-gain', gainText(s.pre, s.post, s.gain)),
    conceptBars(t('checkResults.perConcept'), s.perConcept),
  );
  return box;
}

/** The lessons of the items missed in the latest check, in teaching order, each with a button. */
function revisit(record: ResultRecord, openLesson: (id: string) => void): HTMLElement {
  const latest = record.after ?? record.before;
  const box = el('section', 'check-revisit');
  const heading = el('h3', undefined, t('checkResults.revisit'));
  heading.id = 'check-revisit-title';
  box.setAttribute('aria-labelledby', heading.id);
  box.append(heading);
  const ids = new Set(latest ? lessonsToRevisit(latest) : []);
  const lessons = LESSONS.map((lesson, index) => ({ lesson, index })).filter(({ lesson }) => ids.has(lesson.id));
  if (lessons.length === 0) {
    box.append(el('p', undefined, t('checkResults.noneMissed')));
    return box;
  }
  const list = el('ul', 'check-revisit-list');
  for (const { lesson, index } of lessons) {
    const item = el('li');
    item.append(button(t('checkResults.openLesson', { n: index + 1, title: lesson.title }), () => openLesson(lesson.id)));
    list.append(item);
  }
  box.append(list);
  return box;
}

/** Every item of an attempt: the student's answer, the right one, and why. */
function review(attempt: Attempt, title: string): HTMLElement {
  const details = el('details', 'check-review');
  details.append(el('summary', undefined, title));
  const list = el('ol', 'check-review-list');
  ITEMS[attempt.form].forEach((item, slot) => {
    const chosen = attempt.answers[slot] ?? null;
    const right = chosen === item.key;
    const entry = el('li', right ? 'is-right' : 'is-wrong');
    const yours = item.options.find((o) => o.id === chosen)?.text ?? t('checkResults.noAnswer');
    entry.append(
      el('p', 'check-review-prompt', item.prompt),
      el('p', 'check-review-verdict', t('checkResults.verdict', { right: right ? 'yes' : 'no', answer: yours })),
      ...(right ? [] : [el('p', 'check-review-key', t('checkResults.key', { answer: item.options.find((o) => o.id === item.key)!.text }))]),
      el('p', 'check-review-explanation', item.explanation),
    );
    list.append(entry);
  });
  details.append(list);
  return details;
}

/** The name field, the file download and the short code with its copy button. */
function exportSection(deps: ResultsDeps): HTMLElement {
  const box = el('section', 'check-export');
  const heading = el('h3', undefined, t('checkResults.send'));
  heading.id = 'check-export-title';
  box.setAttribute('aria-labelledby', heading.id);
  const nameLabel = el('label', 'check-label', t('checkResults.name'));
  const name = el('input', 'check-name');
  name.id = 'check-name';
  name.value = deps.record.name;
  name.autocomplete = 'off';
  nameLabel.htmlFor = name.id;
  const message = el('p', 'field-error');
  message.id = 'check-export-message';
  message.setAttribute('aria-live', 'polite');
  name.setAttribute('aria-describedby', message.id);
  const codeLabel = el('label', 'check-label', t('checkResults.code'));
  const code = el('input', 'check-code-field');
  code.id = 'check-result-code';
  code.readOnly = true;
  codeLabel.htmlFor = code.id;
  const current = (): ResultRecord | null => {
    const parsed = parseName(name.value);
    name.setAttribute('aria-invalid', String(!parsed.ok));
    setText(message, parsed.ok ? '' : t('checkResults.notSaved', { error: parsed.error }));
    return parsed.ok ? { ...deps.record, name: parsed.value } : null;
  };
  const mail = el('a', 'check-mail', t('checkResults.mail'));
  const refresh = () => {
    const record = current();
    if (!record) return;
    code.value = recordCode(record);
    // A mailto link opens the student's own mail program with the code filled in; nothing goes through a server of ours.
    mail.href = `mailto:?subject=${encodeURIComponent(t('checkResults.mailSubject'))}&body=${encodeURIComponent(t('checkResults.mailBody', { code: code.value }))}`;
  };
  name.addEventListener('change', () => {
    const record = current();
    if (record) deps.setName(record.name);
  });
  name.addEventListener('input', refresh);
  refresh();
  const row = el('div', 'check-row');
  row.append(
    button(t('checkResults.download'), () => {
      const record = current();
      if (record) download(`gimbal-lab-check${record.name ? `-${record.name.replace(/[^\p{L}\p{N}_-]+/gu, '-')}` : ''}.json`, 'application/json', recordJson(record));
    }),
    button(t('checkResults.copy'), () => {
      const refused = () => setText(message, t('checkResults.copyRefused'));
      if (navigator.clipboard) navigator.clipboard.writeText(code.value).then(() => setText(message, t('checkResults.copied')), refused);
      else refused();
    }),
  );
  row.append(mail);
  box.append(heading, nameLabel, name, message, codeLabel, code, row);
  return box;
}

export function resultsView(deps: ResultsDeps): HTMLElement {
  const box = el('section', 'check-results');
  const heading = el('h3', undefined, t('checkResults.title'));
  heading.id = 'check-results-title';
  heading.tabIndex = -1;
  box.setAttribute('aria-labelledby', heading.id);
  box.append(heading, summary(deps.record), revisit(deps.record, deps.openLesson));
  // The before-check's answers wait for the after-check: its items are the twins of these, so
  // showing the keys now would measure the reading of explanations rather than the lessons.
  if (deps.record.before && !deps.record.after) {
    box.append(el('p', 'field-notice', t('checkResults.beforeHidden')));
  }
  if (deps.record.before && deps.record.after) box.append(review(deps.record.before, t('checkResults.review', { phase: 'before' })));
  if (deps.record.after) box.append(review(deps.record.after, t('checkResults.review', { phase: 'after' })));
  box.append(exportSection(deps));
  return box;
}
