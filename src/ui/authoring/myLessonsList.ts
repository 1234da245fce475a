// "My lessons" in the Lesson panel: New lesson, opening a lesson or collection file (picker or
// drop), the lessons kept in this browser (open, edit, duplicate, delete with undo), and
// sharing one's own lessons as a collection. Lessons a student opened from links and files are
// listed apart.
import { button, el, setText } from '../../dom/el';
import { t } from '../../i18n';
import type { SavedLesson } from '../../lessons/authoring/savedLessons';
import type { OpenResult } from './authoring';

export interface MyLessonsActions {
  newLesson(): void;
  open(id: string): void;
  edit(id: string): void;
  duplicate(id: string): void;
  /** Deletes the kept lesson; returns it, for Undo. */
  remove(id: string): SavedLesson | null;
  restore(entry: SavedLesson): void;
  openFile(file: File): Promise<OpenResult>;
  shareCollection(title: string): Promise<string | null>;
  downloadCollection(title: string): void;
}

export class MyLessonsList {
  readonly element = el('section', 'my-lessons');
  private readonly newButton: HTMLButtonElement;
  private readonly mine = el('ul', 'my-lessons-list');
  private readonly opened = el('ul', 'my-lessons-list');
  private readonly openedHead = el('h3', undefined, t('authoring.list.opened'));
  private readonly message = el('p', 'editor-status');
  private readonly fileError = el('p', 'editor-error');
  private readonly fileInput = el('input');
  private readonly collectionTitle = el('input');
  private readonly collectionLink = el('input');
  private readonly collectionBox = el('div', 'my-lessons-collection');
  private readonly collectionLinkRow = el('div', 'editor-row');

  constructor(private readonly actions: MyLessonsActions) {
    const head = el('h2', undefined, t('authoring.list.title'));
    head.id = 'my-lessons-title';
    this.element.setAttribute('aria-labelledby', head.id);
    this.newButton = button(t('authoring.list.new'), () => actions.newLesson(), { className: 'my-lessons-new' });
    this.message.setAttribute('role', 'status');
    this.element.append(
      head,
      el('p', 'editor-hint', t('authoring.list.intro')),
      this.newButton, this.fileRow(), this.message, this.mine, this.collectionSection(), this.openedHead, this.opened,
    );
  }

  /** The collection's title as typed, or null while it is the default one (for the page a language switch reloads). */
  typedCollectionTitle(): string | null {
    return this.collectionTitle.value === t('authoring.list.defaultCollection') ? null : this.collectionTitle.value;
  }

  setCollectionTitle(title: string): void {
    this.collectionTitle.value = title;
  }

  focusNew(): void {
    this.newButton.focus();
  }

  say(text: string, isError: boolean): void {
    setText(this.message, text);
    this.message.classList.toggle('is-error', isError);
  }

  private fileRow(): HTMLElement {
    const row = el('div', 'my-lessons-file');
    this.fileInput.type = 'file';
    this.fileInput.accept = '.md,.json,text/markdown,application/json';
    this.fileInput.id = 'my-lessons-file';
    this.fileError.id = 'my-lessons-file-error';
    this.fileError.setAttribute('aria-live', 'polite');
    this.fileInput.setAttribute('aria-describedby', this.fileError.id);
    const label = el('label', undefined, t('authoring.list.file'));
    label.htmlFor = this.fileInput.id;
    // The browser's own file button speaks the browser's language, not the page's: the input is
    // kept (focusable, named by the label) out of sight, and the label shows a button of the page's words.
    this.fileInput.className = 'visually-hidden';
    const pick = el('span', 'my-lessons-pick', t('authoring.list.choose'));
    pick.setAttribute('aria-hidden', 'true');
    label.append(' ', pick);
    this.fileInput.addEventListener('change', () => {
      const file = this.fileInput.files?.[0];
      if (file) void this.openFile(file);
      this.fileInput.value = '';
    });
    row.append(label, this.fileInput, this.fileError);
    row.addEventListener('dragover', (event) => {
      event.preventDefault();
      row.classList.add('is-dropping');
    });
    row.addEventListener('dragleave', () => row.classList.remove('is-dropping'));
    row.addEventListener('drop', (event) => {
      event.preventDefault();
      row.classList.remove('is-dropping');
      const file = event.dataTransfer?.files[0];
      if (file) void this.openFile(file);
    });
    return row;
  }

  private async openFile(file: File): Promise<void> {
    const result = await this.actions.openFile(file);
    this.showFileError(result.ok ? '' : t('authoring.list.fileFailed', { name: file.name, error: result.error }));
  }

  /** Why a file was refused, next to the picker, which is marked invalid while it says so ('': none). */
  private showFileError(message: string): void {
    setText(this.fileError, message);
    if (message) this.fileInput.setAttribute('aria-invalid', 'true');
    else this.fileInput.removeAttribute('aria-invalid');
  }

  /** The collection's link, shown under its buttons (null: none, the row hidden). */
  private showCollectionLink(link: string | null): void {
    this.collectionLinkRow.hidden = link === null;
    this.collectionLink.value = link ?? '';
  }

  private collectionSection(): HTMLElement {
    const title = el('label', undefined, t('authoring.list.collectionTitle'));
    this.collectionTitle.type = 'text';
    this.collectionTitle.id = 'my-lessons-collection-title';
    this.collectionTitle.value = t('authoring.list.defaultCollection');
    this.collectionTitle.maxLength = 80;
    title.htmlFor = this.collectionTitle.id;
    const linkLabel = el('label', undefined, t('authoring.list.collectionLink'));
    this.collectionLink.type = 'text';
    this.collectionLink.readOnly = true;
    this.collectionLink.id = 'my-lessons-collection-link';
    linkLabel.htmlFor = this.collectionLink.id;
    this.collectionLinkRow.append(linkLabel, this.collectionLink);
    this.collectionLinkRow.hidden = true;
    const titleText = () => this.collectionTitle.value.trim() || t('authoring.list.defaultCollection');
    const share = button(t('authoring.list.makeCollectionLink'), async () => {
      const link = await this.actions.shareCollection(titleText());
      this.showCollectionLink(link);
      if (link) this.collectionLink.select();
    });
    const file = button(t('authoring.list.downloadCollection'), () => this.actions.downloadCollection(titleText()));
    const head = el('h3', undefined, t('authoring.list.shareHead'));
    this.collectionBox.append(head, title, this.collectionTitle, share, file, this.collectionLinkRow);
    return this.collectionBox;
  }

  /** As a fresh page shows it (window.gimbalLab.reset): no message, no refused file, the default collection title, no link. */
  reset(): void {
    this.say('', false);
    this.showFileError('');
    this.collectionTitle.value = t('authoring.list.defaultCollection');
    this.showCollectionLink(null);
  }

  render(lessons: readonly SavedLesson[]): void {
    const mine = lessons.filter((l) => l.origin === 'mine');
    const opened = lessons.filter((l) => l.origin === 'opened');
    this.mine.replaceChildren(...mine.map((l) => this.item(l, true)));
    if (mine.length === 0) this.mine.append(el('li', 'editor-hint', t('authoring.list.none')));
    this.collectionBox.hidden = mine.length === 0;
    this.opened.replaceChildren(...opened.map((l) => this.item(l, false)));
    this.openedHead.hidden = opened.length === 0;
  }

  private item(lesson: SavedLesson, own: boolean): HTMLElement {
    const li = el('li', 'my-lesson');
    const name = el('span', 'my-lesson-title', lesson.title);
    const row = el('span', 'my-lesson-actions');
    const title = lesson.title;
    row.append(button(t('authoring.list.open'), () => this.actions.open(lesson.id), { label: t('authoring.list.openNamed', { title }) }));
    if (own) {
      row.append(
        button(t('authoring.list.edit'), () => this.actions.edit(lesson.id), { label: t('authoring.list.editNamed', { title }) }),
        button(t('authoring.list.duplicate'), () => this.actions.duplicate(lesson.id), { label: t('authoring.list.duplicateNamed', { title }) }),
      );
    }
    row.append(button(t('authoring.list.delete'), () => this.confirmDelete(lesson, li), { label: t('authoring.list.deleteNamed', { title }) }));
    li.append(name, row);
    return li;
  }

  /** Asks first; a deleted lesson can be brought back with Undo until the next change. */
  private confirmDelete(lesson: SavedLesson, li: HTMLElement): void {
    const ask = el('span', 'my-lesson-confirm', `${t('authoring.list.confirmDelete', { title: lesson.title })} `);
    const no = button(t('authoring.list.keep'), () => {
      ask.remove();
      yes.closest('li')?.querySelector<HTMLButtonElement>('button')?.focus();
    });
    const yes = button(t('authoring.list.yesDelete'), () => {
      const removed = this.actions.remove(lesson.id);
      if (!removed) return;
      this.say(t('authoring.list.deleted', { title: removed.title }), false);
      const undo = button(t('authoring.list.undo'), () => {
        this.actions.restore(removed);
        this.say(t('authoring.list.back', { title: removed.title }), false);
      });
      this.message.append(' ', undo);
      undo.focus();
    });
    ask.append(yes, ' ', no);
    li.append(ask);
    yes.focus();
  }
}
