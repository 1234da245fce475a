// The lesson editor: a teacher writes a lesson in the app, without code. It starts from the
// current scene (its keys, order, frame and methods become the preset); the teacher gives a
// title and id, writes the text (Markdown with $…$ TeX) beside a live preview, picks the
// views, records steps from the playhead, inserts figures from the registry and builds a task
// from a template with ranges for its fresh numbers. Every change is checked by the lesson
// format's parser; each error shows next to the control it names, with its line.
// Every word is the catalogue's (authoring.*), in the page's language; a language switch reloads
// the page, and the editor hands its work over to the new page (handOver(), restore()).
import { button, el, setText } from '../../dom/el';
import { formatNumber, numberLocale, t } from '../../i18n';
import { fitFormulas, forgetFormulas, renderBlocks } from '../../lessons/text';
import { draftFromDocument, draftText, errorText, partOf, presetOf, viewName, type DraftPart, type LessonDraft } from '../../lessons/authoring/draft';
import { figureChoices, parseDocument, type ParsedLesson } from '../../lessons/authoring/documents';
import { readTaskChoice, slugOf } from '../../lessons/authoring/savedLessons';
import { MAX_LINK_CHARS } from '../../lessons/lessonLink';
import {
  ANY_VARIANT, defaultChoice, exampleInPageLanguage, MAX_ROUNDS, MIN_ROUNDS, rangeProblem, rangeQuestions, rangeUsed, TASK_TEMPLATES, templateById, type TaskChoice, type TemplateId,
} from '../../lessons/authoring/taskTemplates';
import { TEMPLATE_FILES } from '../../lessons/templateLibrary';
import type { ViewId } from '../../lessons/types';
import type { Commands } from '../../model/commands';
import type { Store } from '../../model/store';

/** The preview follows the typing after this pause, so each key press does not typeset the page. */
const PREVIEW_DELAY_MS = 250;
const VIEW_IDS: readonly ViewId[] = ['gimbal', 'sphere', 'stage', 'plots'];

/** What the editor hands over to the page a language switch reloads: the draft and every field as typed. */
export interface EditorHandoff {
  readonly draft: LessonDraft;
  /** The heading's kind, and the title it names when editing a kept lesson. */
  readonly heading: { readonly kind: 'new' | 'edit'; readonly title: string };
  readonly idEdited: boolean;
  readonly caption: string;
  readonly rounds: string;
  /** Each range's ends as typed (a range that cannot work is not in the draft yet). */
  readonly ranges: Readonly<Record<string, readonly [string, string]>>;
}

const isText = (value: unknown): value is string => typeof value === 'string';

/** A handed-over editor read back, checked field by field, or null when it is not one (session storage is outside input). */
function readHandoff(value: unknown): EditorHandoff | null {
  if (typeof value !== 'object' || value === null) return null;
  const h = value as Record<string, unknown>;
  const d = h.draft as Record<string, unknown> | null;
  const heading = h.heading as Record<string, unknown> | null;
  if (!d || typeof d !== 'object' || !heading || typeof heading !== 'object') return null;
  if (![d.id, d.title, d.text, heading.title, h.caption, h.rounds].every(isText) || (heading.kind !== 'new' && heading.kind !== 'edit')) return null;
  if (!Array.isArray(d.views) || !d.views.every((v) => VIEW_IDS.includes(v as ViewId)) || !Array.isArray(d.steps)) return null;
  const steps = d.steps.filter((s): s is { caption: string; time: number } => typeof s?.caption === 'string' && Number.isFinite(s?.time));
  const ranges = typeof h.ranges === 'object' && h.ranges !== null ? Object.fromEntries(Object.entries(h.ranges).filter(([, r]) => Array.isArray(r) && r.length === 2 && r.every(isText))) : {};
  const choice = d.choice === null ? null : readTaskChoice(d.choice) ?? null;
  const draft: LessonDraft = {
    id: d.id as string, title: d.title as string, text: d.text as string, views: d.views as ViewId[], steps,
    preset: (typeof d.preset === 'object' && d.preset !== null ? d.preset : {}) as LessonDraft['preset'],
    choice, customTask: choice ? null : (d.customTask as LessonDraft['customTask']) ?? null,
  };
  return { draft, heading: { kind: heading.kind, title: heading.title as string }, idEdited: h.idEdited === true, caption: h.caption as string, rounds: h.rounds as string, ranges: ranges as EditorHandoff['ranges'] };
}

export interface EditorActions {
  save(draft: LessonDraft, text: string): void;
  tryAsStudent(draft: LessonDraft, text: string): void;
  shareLink(draft: LessonDraft, text: string): Promise<string | null>;
  download(draft: LessonDraft, text: string): void;
  print(draft: LessonDraft, text: string): void;
  close(): void;
}

let fieldCount = 0;
const fieldId = (name: string) => `lesson-editor-${name}-${++fieldCount}`;

/** A labelled control with its error line beside it (aria-describedby). */
function labelled<T extends HTMLElement>(text: string, control: T, hint?: string): { row: HTMLElement; control: T; error: HTMLElement } {
  const row = el('div', 'editor-row');
  const id = fieldId('control');
  control.id = id;
  const label = el('label', undefined, text);
  label.htmlFor = id;
  const error = el('p', 'editor-error');
  error.id = `${id}-error`;
  error.setAttribute('aria-live', 'polite');
  const described = [error.id];
  row.append(label);
  if (hint) {
    const hintLine = el('p', 'editor-hint', hint);
    hintLine.id = `${id}-hint`;
    described.push(hintLine.id);
    row.append(hintLine);
  }
  control.setAttribute('aria-describedby', described.join(' '));
  row.append(control, error);
  return { row, control, error };
}

function input(type: string, value = ''): HTMLInputElement {
  const i = el('input');
  i.type = type;
  i.value = value;
  return i;
}

/** `text` with its first letter in capitals, as the page's language writes it. */
const capitalized = (text: string): string => text.charAt(0).toLocaleUpperCase(numberLocale()) + text.slice(1);

function showError(error: HTMLElement, control: HTMLElement | null, message: string): void {
  setText(error, message);
  if (control) {
    if (message) control.setAttribute('aria-invalid', 'true');
    else control.removeAttribute('aria-invalid');
  }
}

export class LessonEditor {
  readonly element = el('section', 'lesson-editor');
  private draft!: LessonDraft;
  private idEdited = false;
  /** Whether a task setting on show cannot be used (the draft keeps its last good task meanwhile). */
  private taskRefused = false;
  private last: ParsedLesson | null = null;
  private lastText = '';
  private previewTimer: ReturnType<typeof setTimeout> | null = null;
  private readonly heading = el('h2', 'editor-title', t('authoring.heading.new'));
  private headingKind: EditorHandoff['heading'] = { kind: 'new', title: '' };
  private readonly title = labelled(t('authoring.title'), input('text'));
  private readonly lessonId = labelled(t('authoring.id'), input('text'), t('authoring.idHint'));
  private readonly text = labelled(t('authoring.text'), el('textarea'), t('authoring.textHint'));
  private readonly preview = el('div', 'editor-preview lesson-body');
  private readonly viewsBox = el('fieldset', 'editor-views');
  private readonly viewsError = el('p', 'editor-error');
  private readonly viewBoxes = new Map<ViewId, HTMLInputElement>();
  private readonly presetLine = el('p', 'editor-preset');
  private readonly presetError = el('p', 'editor-error');
  private readonly caption = labelled(t('authoring.stepCaption'), input('text'), t('authoring.stepCaptionHint'));
  private readonly stepList = el('ol', 'editor-steps');
  private readonly stepsError = el('p', 'editor-error');
  private readonly figure = labelled(t('authoring.figure'), el('select'));
  private readonly figureNote = el('p', 'editor-hint');
  private readonly example = labelled(t('authoring.example'), el('select'), t('authoring.exampleHint'));
  private readonly template = labelled(t('authoring.template'), el('select'));
  private readonly templateNote = el('p', 'editor-hint');
  private readonly variant = labelled(t('authoring.question'), el('select'));
  private readonly rangeBox = el('div', 'editor-ranges');
  private readonly rounds = labelled(t('authoring.rounds'), input('number', '3'));
  private readonly taskError = el('p', 'editor-error');
  private readonly status = el('p', 'editor-status');
  private readonly linkOut = labelled(t('authoring.link'), input('text'), t('authoring.linkHint', { max: MAX_LINK_CHARS }));
  private rangeInputs: { id: string; group: HTMLElement; uses: HTMLElement | null; min: HTMLInputElement; max: HTMLInputElement; error: HTMLElement }[] = [];

  constructor(private readonly store: Store, private readonly commands: Commands, private readonly actions: EditorActions) {
    this.element.setAttribute('aria-labelledby', (this.heading.id = fieldId('heading')));
    this.element.hidden = true;
    this.element.append(this.heading, this.basics(), this.textSection(), this.sceneSection(), this.taskSection(), this.actionBar());
  }

  /** Starts a new lesson from the current scene. */
  startNew(takenId: (id: string) => boolean): void {
    const { scene, time } = this.store.get();
    let id = 'my-lesson';
    for (let i = 2; takenId(id); i++) id = `my-lesson-${i}`;
    this.idEdited = false;
    this.load({
      id, title: '', text: t('authoring.defaultText', { formula: '$q = [\\cos\\frac{\\theta}{2}, \\sin\\frac{\\theta}{2}\\,\\mathbf n]$' }),
      views: ['gimbal', 'sphere'], steps: [], preset: presetOf(scene, time), choice: defaultChoice('lock-combination'), customTask: null,
    }, { kind: 'new', title: '' });
  }

  /** Edits a kept lesson again. */
  edit(draft: LessonDraft): void {
    this.idEdited = true;
    this.load(draft, { kind: 'edit', title: draft.title });
  }

  /** The work in the editor, every field as typed, for the page a language switch reloads. */
  handOver(): EditorHandoff {
    const ranges = Object.fromEntries(this.rangeInputs.map(({ id, min, max }) => [id, [min.value, max.value] as const]));
    return { draft: this.draft, heading: this.headingKind, idEdited: this.idEdited, caption: this.caption.control.value, rounds: this.rounds.control.value, ranges };
  }

  /** Opens the work a language switch handed over, as it was typed; false when it is not usable. */
  restore(value: unknown): boolean {
    const handed = readHandoff(value);
    if (!handed) return false;
    try {
      this.load(handed.draft, handed.heading);
    } catch {
      return false;
    }
    this.idEdited = handed.idEdited;
    this.caption.control.value = handed.caption;
    this.rounds.control.value = handed.rounds;
    let retyped = handed.rounds !== String(handed.draft.choice?.rounds ?? handed.draft.customTask?.rounds ?? 3);
    for (const { id, min, max } of this.rangeInputs) {
      const typed = handed.ranges[id];
      if (!typed || (typed[0] === min.value && typed[1] === max.value)) continue;
      [min.value, max.value] = typed;
      retyped = true;
    }
    // A range or round count that could not be used yet is as typed again, with its message.
    if (retyped) this.readTask();
    return true;
  }

  focus(): void {
    this.title.control.focus();
  }

  private load(draft: LessonDraft, heading: EditorHandoff['heading']): void {
    this.draft = draft;
    this.headingKind = heading;
    setText(this.heading, heading.kind === 'edit' ? t('authoring.heading.edit', { title: heading.title }) : t('authoring.heading.new'));
    this.title.control.value = draft.title;
    this.lessonId.control.value = draft.id;
    this.text.control.value = draft.text;
    for (const [id, box] of this.viewBoxes) box.checked = draft.views.includes(id);
    this.linkOut.control.value = '';
    showError(this.linkOut.error, this.linkOut.control, '');
    this.renderPreset();
    this.renderSteps();
    this.renderTask();
    this.check();
  }

  private basics(): HTMLElement {
    const box = el('div', 'editor-basics');
    this.title.control.maxLength = 80;
    this.title.control.addEventListener('input', () => {
      if (!this.idEdited) this.lessonId.control.value = slugOf(this.title.control.value);
      this.changed();
    });
    this.lessonId.control.maxLength = 40;
    this.lessonId.control.spellcheck = false;
    this.lessonId.control.addEventListener('input', () => {
      this.idEdited = true;
      this.changed();
    });
    // Short names in the pickers, so the chosen one fits the panel in any language; the hint beside says the rest.
    for (const ex of TEMPLATE_FILES) this.example.control.append(new Option(templateById(ex.id)?.name ?? ex.title, ex.id));
    const load = button(t('authoring.loadExample'), () => this.loadExample());
    const row = el('div', 'editor-inline');
    row.append(this.example.row, load);
    box.append(this.title.row, this.lessonId.row, row);
    return box;
  }

  private loadExample(): void {
    const file = TEMPLATE_FILES.find((e) => e.id === this.example.control.value);
    // The example in the page's language, where it is translated.
    const example = file && exampleInPageLanguage(file);
    if (!file || !example) {
      showError(this.example.error, this.example.control, t('authoring.exampleUnreadable'));
      return;
    }
    showError(this.example.error, this.example.control, '');
    const id = this.draft.id;
    // Each example is the document of one of the task templates: its task stays that template, with the document's ranges.
    const template = templateById(file.id);
    const choice = template ? defaultChoice(template.id) : undefined;
    this.load({ ...draftFromDocument(example.document, example.text, choice), id, title: example.document.title }, this.headingKind);
    this.idEdited = true;
    setText(this.status, t('authoring.exampleLoaded', { title: example.document.title }));
  }

  private textSection(): HTMLElement {
    const section = el('section', 'editor-section editor-text');
    const area = this.text.control;
    area.rows = 9;
    area.spellcheck = true;
    area.addEventListener('input', () => this.changed());
    const previewHead = el('h3', undefined, t('authoring.preview'));
    previewHead.id = fieldId('preview');
    this.preview.setAttribute('aria-labelledby', previewHead.id);
    this.preview.setAttribute('role', 'region');
    section.append(el('h3', undefined, t('authoring.textHead')), this.text.row, this.figureRow(), previewHead, this.preview);
    return section;
  }

  private figureRow(): HTMLElement {
    const select = this.figure.control;
    for (const choice of figureChoices()) select.append(new Option(choice.name, choice.name));
    const describe = () => setText(this.figureNote, figureChoices().find((c) => c.name === select.value)?.description ?? '');
    select.addEventListener('change', describe);
    describe();
    // The picker names the figure; what it shows is said below it (and read with it).
    this.figureNote.id = fieldId('figure-note');
    this.figure.row.insertBefore(this.figureNote, this.figure.error);
    select.setAttribute('aria-describedby', `${this.figureNote.id} ${select.getAttribute('aria-describedby') ?? ''}`.trim());
    const insert = button(t('authoring.insertFigure'), () => this.insertFigure());
    const row = el('div', 'editor-inline');
    row.append(this.figure.row, insert);
    return row;
  }

  private insertFigure(): void {
    const choice = figureChoices().find((c) => c.name === this.figure.control.value);
    if (!choice) return;
    const area = this.text.control;
    const at = area.selectionEnd ?? area.value.length;
    const before = area.value.slice(0, at).replace(/\s*$/, '');
    const after = area.value.slice(at).replace(/^\s*/, '');
    const line = `::: figure ${choice.directive}`;
    area.value = `${before}${before ? '\n\n' : ''}${line}\n\n${after}`;
    area.focus();
    const caret = before.length + (before ? 2 : 0) + line.length;
    area.setSelectionRange(caret, caret);
    this.changed();
  }

  private sceneSection(): HTMLElement {
    const section = el('section', 'editor-section');
    const legend = el('legend', undefined, t('authoring.views'));
    this.viewsBox.append(legend);
    for (const id of VIEW_IDS) {
      const label = el('label', 'editor-check');
      const box = input('checkbox');
      box.addEventListener('change', () => this.changed());
      this.viewBoxes.set(id, box);
      label.append(box, ` ${viewName(id)}`);
      this.viewsBox.append(label);
    }
    this.viewsBox.append(this.viewsError);
    const usePreset = button(t('authoring.useScene'), () => {
      const { scene, time } = this.store.get();
      this.draft = { ...this.draft, preset: presetOf(scene, time) };
      this.renderPreset();
      this.changed();
    });
    const record = button(t('authoring.recordStep'), () => this.recordStep());
    this.caption.control.maxLength = 400;
    this.caption.control.addEventListener('keydown', (event) => {
      if (event.key === 'Enter') {
        event.preventDefault();
        this.recordStep();
      }
    });
    const stepsHead = el('h3', undefined, t('authoring.steps'));
    stepsHead.id = fieldId('steps');
    this.stepList.setAttribute('aria-labelledby', stepsHead.id);
    section.append(el('h3', undefined, t('authoring.scene')), this.presetLine, usePreset, this.presetError, this.viewsBox, stepsHead, this.caption.row, record, this.stepList, this.stepsError);
    return section;
  }

  private renderPreset(): void {
    const p = this.draft.preset;
    const methods = new Intl.ListFormat(numberLocale(), { type: 'conjunction' }).format((p.compare ?? []).map((method) => t('authoring.method', { method })));
    setText(this.presetLine, t('authoring.preset', { keys: p.keyframes?.length ?? 0, frame: p.frame ?? 'intrinsic', order: p.order ?? 'XYZ', methods }));
  }

  private recordStep(): void {
    const caption = this.caption.control.value.trim();
    if (caption === '') {
      showError(this.caption.error, this.caption.control, t('authoring.captionFirst'));
      this.caption.control.focus();
      return;
    }
    showError(this.caption.error, this.caption.control, '');
    const time = Number(this.store.get().time.toFixed(3));
    this.draft = { ...this.draft, steps: [...this.draft.steps, { caption, time }] };
    this.caption.control.value = '';
    this.renderSteps();
    this.changed();
    this.commands.notify(t('authoring.stepRecorded', { n: this.draft.steps.length, time: formatNumber(time) }));
  }

  private renderSteps(): void {
    this.stepList.replaceChildren(
      ...this.draft.steps.map((step, i) => {
        const li = el('li');
        const remove = button(t('authoring.remove'), () => {
          this.draft = { ...this.draft, steps: this.draft.steps.filter((_, j) => j !== i) };
          this.renderSteps();
          this.changed();
        }, { label: t('authoring.removeStep', { n: i + 1 }) });
        li.append(el('span', undefined, `${t('authoring.stepAt', { caption: step.caption, time: formatNumber(step.time) })} `), remove);
        return li;
      }),
    );
    if (this.draft.steps.length === 0) this.stepList.append(el('li', 'editor-hint', t('authoring.noSteps')));
  }

  private taskSection(): HTMLElement {
    const section = el('section', 'editor-section editor-task');
    for (const template of TASK_TEMPLATES) this.template.control.append(new Option(template.name, template.id));
    this.template.control.addEventListener('change', () => {
      const rounds = this.draft.choice?.rounds ?? this.draft.customTask?.rounds;
      this.draft = { ...this.draft, choice: defaultChoice(this.template.control.value as TemplateId, rounds), customTask: null };
      this.renderTask();
      this.changed();
    });
    this.variant.control.addEventListener('change', () => this.readTask());
    this.rounds.control.min = String(MIN_ROUNDS);
    this.rounds.control.max = String(MAX_ROUNDS);
    this.rounds.control.addEventListener('input', () => this.readTask());
    section.append(el('h3', undefined, t('authoring.task')), this.template.row, this.templateNote, this.variant.row, this.rangeBox, this.rounds.row, this.taskError);
    return section;
  }

  private renderTask(): void {
    const choice = this.draft.choice;
    const template = choice ? templateById(choice.template) : undefined;
    this.template.control.disabled = false;
    this.taskRefused = false;
    if (!choice || !template) {
      setText(this.templateNote, t('authoring.customTask'));
      this.variant.row.hidden = true;
      this.rangeBox.replaceChildren();
      this.rangeInputs = [];
      this.rounds.control.value = String(this.draft.customTask?.rounds ?? 3);
      return;
    }
    this.template.control.value = template.id;
    setText(this.templateNote, template.description);
    this.variant.row.hidden = !template.variant;
    this.variant.control.replaceChildren(...(template.variant?.choices ?? []).map((c) => new Option(c.label, c.value)));
    if (template.variant) this.variant.control.value = choice.variant;
    this.rounds.control.value = String(choice.rounds);
    this.renderRanges(choice);
  }

  private renderRanges(choice: TaskChoice): void {
    const template = templateById(choice.template)!;
    const groups: HTMLElement[] = [];
    this.rangeInputs = template.ranges.map((spec) => {
      const [lo, hi] = choice.ranges[spec.id] ?? [spec.min, spec.max];
      const group = el('fieldset', 'editor-range');
      group.append(el('legend', undefined, t('authoring.rangeLegend', { label: spec.label, unit: spec.unit, hasUnit: spec.unit ? 'yes' : 'no' })));
      const min = labelled(t('authoring.lowest'), input('number', String(lo)));
      const max = labelled(t('authoring.highest'), input('number', String(hi)));
      const error = el('p', 'editor-error');
      error.setAttribute('aria-live', 'polite');
      error.id = fieldId('range-error');
      for (const field of [min, max]) {
        field.control.step = String(spec.step);
        field.control.addEventListener('input', () => this.readTask());
        field.control.setAttribute('aria-describedby', `${field.error.id} ${error.id}`);
      }
      // A range only some questions draw from says which, while "Any of them" shows it beside the others.
      const questions = rangeQuestions(template, spec);
      const uses = questions.length > 0 ? el('p', 'editor-hint editor-range-uses', t('authoring.drawnFor', { questions: questions.join('; ') })) : null;
      if (uses) {
        uses.id = fieldId('range-uses');
        group.append(uses);
      }
      group.append(min.row, max.row, error);
      groups.push(group);
      return { id: spec.id, group, uses, min: min.control, max: max.control, error };
    });
    this.rangeBox.replaceChildren(...groups);
    this.showUsedRanges(choice.variant);
  }

  /** Hides the ranges the picked question does not draw from (the product's components for q v q̄). */
  private showUsedRanges(variant: string): void {
    const template = this.draft.choice ? templateById(this.draft.choice.template) : undefined;
    for (const { id, group, uses } of this.rangeInputs) {
      const spec = template?.ranges.find((r) => r.id === id);
      group.hidden = spec !== undefined && !rangeUsed(spec, variant);
      // With one question picked, the ranges on show are all its own: which question draws them goes without saying.
      if (uses) {
        uses.hidden = variant !== ANY_VARIANT;
        if (uses.hidden) group.removeAttribute('aria-describedby');
        else group.setAttribute('aria-describedby', uses.id);
      }
    }
  }

  /** Reads the task controls; a range or round count that cannot work keeps the last good task and says why. */
  private readTask(): void {
    const choice = this.draft.choice;
    const rounds = this.rounds.control.valueAsNumber;
    const roundsOk = Number.isInteger(rounds) && rounds >= MIN_ROUNDS && rounds <= MAX_ROUNDS;
    showError(this.rounds.error, this.rounds.control, roundsOk ? '' : t('authoring.roundsRange', { min: MIN_ROUNDS, max: MAX_ROUNDS }));
    if (!choice) {
      this.taskRefused = !roundsOk;
      if (roundsOk && this.draft.customTask) this.draft = { ...this.draft, customTask: { ...this.draft.customTask, rounds } };
      if (roundsOk) this.changed();
      return;
    }
    const template = templateById(choice.template)!;
    const variant = template.variant ? this.variant.control.value : '';
    this.showUsedRanges(variant);
    let ok = true;
    const ranges: Record<string, readonly [number, number]> = {};
    for (const { id, min, max, error } of this.rangeInputs) {
      const spec = template.ranges.find((r) => r.id === id)!;
      const kept = choice.ranges[id] ?? [spec.min, spec.max];
      if (!rangeUsed(spec, variant)) {
        // A range the question does not draw from keeps its last good value, unchecked and out of sight.
        ranges[id] = rangeProblem(spec, [min.valueAsNumber, max.valueAsNumber]) === null ? [min.valueAsNumber, max.valueAsNumber] : kept;
        continue;
      }
      const range = [min.valueAsNumber, max.valueAsNumber] as const;
      const problem = rangeProblem(spec, range);
      setText(error, problem ?? '');
      for (const box of [min, max]) if (problem) box.setAttribute('aria-invalid', 'true'); else box.removeAttribute('aria-invalid');
      if (problem) ok = false;
      else ranges[id] = range;
    }
    this.taskRefused = !ok || !roundsOk;
    if (this.taskRefused) {
      setText(this.status, t('authoring.fixTask'));
      return;
    }
    this.draft = { ...this.draft, choice: { ...choice, ranges, rounds, variant } };
    this.changed();
  }

  private actionBar(): HTMLElement {
    const bar = el('div', 'editor-actions');
    const current = () => ({ draft: this.draft, text: this.lastText });
    const whenValid = (run: (draft: LessonDraft, text: string) => void) => () => {
      this.check();
      if (!this.last?.ok) {
        setText(this.status, t('authoring.hasErrors'));
        return;
      }
      const { draft, text } = current();
      run(draft, text);
    };
    const share = button(t('authoring.makeLink'), whenValid((draft, text) => void this.makeLink(draft, text)));
    this.linkOut.control.readOnly = true;
    this.linkOut.row.hidden = true;
    bar.append(
      button(t('authoring.save'), whenValid(this.actions.save)),
      button(t('authoring.try'), whenValid(this.actions.tryAsStudent), { className: 'editor-try' }),
      share,
      button(t('authoring.download'), whenValid(this.actions.download)),
      button(t('authoring.print'), whenValid(this.actions.print)),
      button(t('authoring.close'), () => this.actions.close()),
    );
    const wrap = el('div', 'editor-footer');
    this.status.setAttribute('role', 'status');
    wrap.append(bar, this.status, this.linkOut.row);
    return wrap;
  }

  private async makeLink(draft: LessonDraft, text: string): Promise<void> {
    this.linkOut.row.hidden = false;
    const link = await this.actions.shareLink(draft, text);
    this.linkOut.control.value = link ?? '';
    if (link) {
      showError(this.linkOut.error, this.linkOut.control, '');
      this.linkOut.control.select();
    }
  }

  /** Said next to the link box (too long, or copied). */
  linkMessage(message: string, isError: boolean): void {
    this.linkOut.row.hidden = false;
    if (isError) showError(this.linkOut.error, this.linkOut.control, message);
    else setText(this.status, message);
  }

  setStatus(message: string): void {
    setText(this.status, message);
  }

  private changed(): void {
    const views = VIEW_IDS.filter((id) => this.viewBoxes.get(id)!.checked);
    this.draft = { ...this.draft, title: this.title.control.value, id: this.lessonId.control.value.trim(), text: this.text.control.value, views };
    if (this.previewTimer !== null) clearTimeout(this.previewTimer);
    this.previewTimer = setTimeout(() => {
      this.previewTimer = null;
      this.check();
    }, PREVIEW_DELAY_MS);
  }

  /** Checks the draft with the format's parser: errors next to their fields, the preview from the compiled lesson. */
  private check(): void {
    if (this.previewTimer !== null) {
      clearTimeout(this.previewTimer);
      this.previewTimer = null;
    }
    const views = this.draft.views;
    const { text, textLine } = draftText(this.draft);
    this.lastText = text;
    const result = parseDocument(text, `${this.draft.id || 'lesson'}.lesson.md`);
    this.last = result;
    const byPart = new Map<DraftPart, string[]>();
    if (!result.ok) for (const e of result.errors) byPart.set(partOf(e, textLine), [...(byPart.get(partOf(e, textLine)) ?? []), errorText(e, textLine)]);
    if (views.length > 2) byPart.set('views', [t('authoring.pickViews'), ...(byPart.get('views') ?? [])]);
    const say = (part: DraftPart) => (byPart.get(part) ?? []).join(' · ');
    showError(this.title.error, this.title.control, say('title'));
    showError(this.lessonId.error, this.lessonId.control, say('id'));
    showError(this.text.error, this.text.control, say('text'));
    setText(this.viewsError, say('views'));
    setText(this.stepsError, say('steps'));
    setText(this.presetError, say('preset'));
    setText(this.taskError, say('task'));
    if (result.ok && views.length <= 2) {
      this.renderPreview(result);
      // A check that follows the typing elsewhere does not hide a task setting still refused.
      setText(this.status, t(this.taskRefused ? 'authoring.fixTask' : 'authoring.noErrors'));
    } else {
      if (result.ok) this.last = { ok: false, errors: [] };
      // The text previews as soon as it reads, while other parts (no steps yet, a range) still need work.
      const textOnly = byPart.has('text') ? null : this.textPreview();
      if (textOnly) this.renderPreview(textOnly);
      const parts = byPart.size === 0 ? [t('authoring.part', { part: 'lesson' })] : [...byPart.keys()].map((part) => t('authoring.part', { part }));
      setText(this.status, t('authoring.seeMessages', { parts: capitalized(parts.join(', ')) }));
    }
  }

  /** The draft's text in a lesson whose other parts are stand-ins that read (one step, one view, a template task), or null when even that fails. */
  private textPreview(): Extract<ParsedLesson, { ok: true }> | null {
    const d = this.draft;
    const stand: LessonDraft = {
      ...d, id: 'preview', title: (d.title.trim() || t('authoring.untitled')).slice(0, 80), views: ['gimbal'],
      steps: [{ caption: 'Preview', time: d.preset.keyframes?.[0]?.time ?? 0 }], choice: defaultChoice('lock-combination'), customTask: null,
    };
    const parsed = parseDocument(draftText(stand).text, 'preview.lesson.md');
    return parsed.ok ? parsed : null;
  }

  private renderPreview(result: Extract<ParsedLesson, { ok: true }>): void {
    forgetFormulas(this.preview);
    const { fragment } = renderBlocks(result.lesson.text, { commands: this.commands });
    this.preview.replaceChildren(el('h4', 'editor-preview-title', result.lesson.title), fragment);
    fitFormulas(this.preview);
  }
}
