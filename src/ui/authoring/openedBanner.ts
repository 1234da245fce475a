// Above the lesson: while a teacher tries a lesson as a student, "Back to editing"; for a
// lesson opened from a link or a file, "Leave this lesson" (the student's own scene comes
// back) and "Print handout"; for a collection, its title and the lessons in order; and why a
// link could not be opened.
import { button, el, setText } from '../../dom/el';
import { t } from '../../i18n';
import { findLesson, isBuiltIn } from '../../lessons/library';
import type { Store } from '../../model/store';
import type { LessonController } from '../lessonPanel';

export interface BannerActions {
  backToEditing(): void;
  /** Closes the lesson and brings back the student's own scene. */
  leave(): void;
  print(id: string): void;
  isTrying(): boolean;
}

export interface OpenCollection {
  readonly title: string;
  readonly ids: readonly string[];
}

export class OpenedBanner {
  readonly element = el('div', 'lesson-banner');
  private readonly message = el('p', 'lesson-banner-message');
  private readonly body = el('div', 'lesson-banner-body');
  private collection: OpenCollection | null = null;
  private shown = '';

  constructor(private readonly store: Store, private readonly lessons: LessonController, private readonly actions: BannerActions) {
    this.message.setAttribute('role', 'alert');
    this.element.append(this.message, this.body);
    this.element.hidden = true;
    store.select((state) => state.session.lesson, () => this.render());
    // A page that comes back to a guest lesson (a reload) has it open before the banner is built.
    this.render();
  }

  setCollection(collection: OpenCollection | null): void {
    this.collection = collection;
    this.shown = '';
    this.render();
  }

  say(text: string): void {
    setText(this.message, text);
    this.element.hidden = !this.hasContent();
  }

  hasContent(): boolean {
    return this.message.textContent !== '' || this.body.childElementCount > 0;
  }

  focus(): void {
    this.body.querySelector<HTMLButtonElement>('button')?.focus();
  }

  render(): void {
    const id = this.store.get().session.lesson;
    const key = `${id}|${this.actions.isTrying()}`;
    if (key === this.shown) return;
    this.shown = key;
    if (id !== '') setText(this.message, '');
    const guest = id !== '' && !isBuiltIn(id) && findLesson(id) !== undefined;
    const parts: HTMLElement[] = [];
    if (guest && this.actions.isTrying()) {
      parts.push(el('p', undefined, t('authoring.banner.trying')), button(t('authoring.banner.back'), () => this.actions.backToEditing(), { className: 'editor-try' }));
    } else if (guest) {
      parts.push(
        button(t('authoring.banner.leave'), () => this.actions.leave(), { title: t('authoring.banner.leaveTitle') }),
        button(t('authoring.print'), () => this.actions.print(id)),
      );
    }
    if (this.collection && (id === '' || this.collection.ids.includes(id))) parts.push(this.collectionNav(this.collection, id));
    this.body.replaceChildren(...parts);
    this.element.hidden = !this.hasContent();
  }

  private collectionNav(collection: OpenCollection, current: string): HTMLElement {
    const nav = el('nav', 'lesson-collection');
    nav.setAttribute('aria-label', t('authoring.banner.collection', { title: collection.title }));
    const at = collection.ids.indexOf(current);
    const head = el('p', 'lesson-collection-title', at >= 0 ? t('authoring.banner.at', { title: collection.title, n: at + 1, count: collection.ids.length }) : collection.title);
    const ol = el('ol');
    collection.ids.forEach((id, i) => {
      const lesson = findLesson(id);
      if (!lesson) return;
      const li = el('li');
      const b = button(lesson.title, () => this.lessons.open(id), { className: 'lesson-collection-item' });
      if (i === at) b.setAttribute('aria-current', 'true');
      li.append(b);
      ol.append(li);
    });
    const next = collection.ids[at + 1];
    nav.append(head, ol);
    if (at >= 0 && next) nav.append(button(t('authoring.banner.next', { title: findLesson(next)?.title ?? '' }), () => this.lessons.open(next), { className: 'lesson-collection-next' }));
    return nav;
  }
}
