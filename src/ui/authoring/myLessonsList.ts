// "My lessons" in the Lesson panel: New lesson, opening a lesson or collection file (picker or
// drop), the lessons kept in this browser (open, edit, duplicate, delete with undo), and
// sharing one's own lessons as a collection. Lessons a student opened from links and files are
// listed apart.
import { button, el, setText } from '../../dom/el';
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
  private readonly openedHead = el('h3', undefined, 'Opened from links and files');
  private readonly message = el('p', 'editor-status');
  private readonly fileError = el('p', 'editor-error');
  private readonly fileInput = el('input');
  private readonly collectionTitle = el('input');
  private readonly collectionLink = el('input');
  private readonly collectionBox = el('div', 'my-lessons-collection');

  constructor(private readonly actions: MyLessonsActions) {
    const head = el('h2', undefined, 'My lessons');
    head.id = 'my-lessons-title';
    this.element.setAttribute('aria-labelledby', head.id);
    this.newButton = button('New lesson', () => actions.newLesson(), { className: 'my-lessons-new' });
    this.message.setAttribute('role', 'status');
    this.element.append(
      head,
      el('p', 'editor-hint', 'Write a lesson of your own, starting from the scene on show; it is kept in this browser, and you can share it as a link or a file.'),
      this.newButton, this.fileRow(), this.message, this.mine, this.collectionSection(), this.openedHead, this.opened,
    );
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
    const label = el('label', undefined, 'Open a lesson or collection file (.lesson.md, .lessons.json), or drop it here');
    label.htmlFor = this.fileInput.id;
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
    setText(this.fileError, result.ok ? '' : `"${file.name}" could not be opened: ${result.error}. Nothing of your scene or progress changed.`);
    if (result.ok) this.fileInput.removeAttribute('aria-invalid');
    else this.fileInput.setAttribute('aria-invalid', 'true');
  }

  private collectionSection(): HTMLElement {
    const title = el('label', undefined, 'Collection title');
    this.collectionTitle.type = 'text';
    this.collectionTitle.id = 'my-lessons-collection-title';
    this.collectionTitle.value = 'My lessons';
    this.collectionTitle.maxLength = 80;
    title.htmlFor = this.collectionTitle.id;
    const linkLabel = el('label', undefined, 'Link to the collection');
    this.collectionLink.type = 'text';
    this.collectionLink.readOnly = true;
    this.collectionLink.id = 'my-lessons-collection-link';
    linkLabel.htmlFor = this.collectionLink.id;
    const linkRow = el('div', 'editor-row');
    linkRow.append(linkLabel, this.collectionLink);
    linkRow.hidden = true;
    const titleText = () => this.collectionTitle.value.trim() || 'My lessons';
    const share = button('Make a collection link', async () => {
      const link = await this.actions.shareCollection(titleText());
      linkRow.hidden = link === null;
      this.collectionLink.value = link ?? '';
      if (link) this.collectionLink.select();
    });
    const file = button('Download collection', () => this.actions.downloadCollection(titleText()));
    const head = el('h3', undefined, 'Share all my lessons, in order, as one collection');
    this.collectionBox.append(head, title, this.collectionTitle, share, file, linkRow);
    return this.collectionBox;
  }

  render(lessons: readonly SavedLesson[]): void {
    const mine = lessons.filter((l) => l.origin === 'mine');
    const opened = lessons.filter((l) => l.origin === 'opened');
    this.mine.replaceChildren(...mine.map((l) => this.item(l, true)));
    if (mine.length === 0) this.mine.append(el('li', 'editor-hint', 'None yet.'));
    this.collectionBox.hidden = mine.length === 0;
    this.opened.replaceChildren(...opened.map((l) => this.item(l, false)));
    this.openedHead.hidden = opened.length === 0;
  }

  private item(lesson: SavedLesson, own: boolean): HTMLElement {
    const li = el('li', 'my-lesson');
    const name = el('span', 'my-lesson-title', lesson.title);
    const row = el('span', 'my-lesson-actions');
    const named = (verb: string) => ({ label: `${verb} ${lesson.title}` });
    row.append(button('Open', () => this.actions.open(lesson.id), named('Open')));
    if (own) {
      row.append(button('Edit', () => this.actions.edit(lesson.id), named('Edit')), button('Duplicate', () => this.actions.duplicate(lesson.id), named('Duplicate')));
    }
    row.append(button('Delete', () => this.confirmDelete(lesson, li), named('Delete')));
    li.append(name, row);
    return li;
  }

  /** Asks first; a deleted lesson can be brought back with Undo until the next change. */
  private confirmDelete(lesson: SavedLesson, li: HTMLElement): void {
    const ask = el('span', 'my-lesson-confirm', `Delete "${lesson.title}"? `);
    const no = button('Keep it', () => {
      ask.remove();
      yes.closest('li')?.querySelector<HTMLButtonElement>('button')?.focus();
    });
    const yes = button('Yes, delete', () => {
      const removed = this.actions.remove(lesson.id);
      if (!removed) return;
      this.say(`Deleted "${removed.title}".`, false);
      const undo = button('Undo', () => {
        this.actions.restore(removed);
        this.say(`"${removed.title}" is back.`, false);
      });
      this.message.append(' ', undo);
      undo.focus();
    });
    ask.append(yes, ' ', no);
    li.append(ask);
    yes.focus();
  }
}
