// Authoring in the app, around the Lesson panel: "My lessons" (kept in this browser), the
// lesson editor, "Try as a student", sharing a lesson or a collection by link (the document
// inside the URL's hash, ../../lessons/lessonLink.ts) or as a file, opening one from a file or
// a link, and the printed handout. A lesson from a link or a file is untrusted input: the
// format's parser refuses a broken one with the reason next to the control, and the student's
// own scene and progress stay as they were (the scene comes back on leaving the lesson).
// A language switch reloads the page: the editor's work (and a lesson being tried from it) is
// handed over to the new page and opened again there, as typed (deps.handoff).
import { el } from '../../dom/el';
import { t } from '../../i18n';
import { parseCollection, serializeCollection, COLLECTION_EXTENSION, LESSON_EXTENSION, fileStem, type Collection } from '../../lessons/authoring/collection';
import { parseDocument } from '../../lessons/authoring/documents';
import type { DocumentError } from '../../lessons/doc/document';
import { documentErrorLine } from '../../lessons/doc/problem';
import { draftFromDocument, draftText, type LessonDraft } from '../../lessons/authoring/draft';
import {
  dropLesson, freeId, keepLesson, parseSavedLessons, serializeSavedLessons, type LessonOrigin, type SavedLesson,
} from '../../lessons/authoring/savedLessons';
import type { TaskChoice } from '../../lessons/authoring/taskTemplates';
import { decodeLessonLink, encodeLessonLink, lessonLinkKind, MAX_LINK_CHARS, MAX_UNPACKED_CHARS, type LinkProblem } from '../../lessons/lessonLink';
import { addGuestLesson, clearGuestLessons, findLesson, isBuiltIn, removeGuestLesson, setGuestSource } from '../../lessons/library';
import type { Lesson } from '../../lessons/types';
import type { Commands } from '../../model/commands';
import type { Store } from '../../model/store';
import type { LessonController } from '../lessonPanel';
import { printHandout } from './handout';
import { LessonEditor, type EditorHandoff } from './lessonEditor';
import { OpenedBanner } from './openedBanner';
import { MyLessonsList } from './myLessonsList';
import './authoring.css';

export interface LessonStore {
  read(): string | null;
  write(record: string): boolean;
  forget(): void;
}

export interface AuthoringDeps {
  readonly store: Store;
  readonly commands: Commands;
  /** The Lesson tab's panel: the editor and "My lessons" live beside the lesson. */
  readonly panel: HTMLElement;
  readonly storage: LessonStore;
  /** The page's hash at start-up, when it was a lesson or collection link (the URL sync has replaced it since). */
  readonly linkAtStart: string | null;
  /** Hands the editor's work over across a language switch (src/app/language.ts: handoffPart). */
  readonly handoff?: { give(part: () => unknown): void; take(): unknown };
}

/** What the authoring hands over to the page a language switch reloads. */
interface AuthoringHandoff {
  /** The editor's work, when it was open or a lesson from it was being tried. */
  readonly editor: EditorHandoff | null;
  /** The kept lesson the editor edits, or null for a new one. */
  readonly editing: string | null;
  readonly trying: boolean;
  /** The collection's title as typed, or null for the default one. */
  readonly collectionTitle: string | null;
}

function readAuthoringHandoff(value: unknown): AuthoringHandoff | null {
  if (typeof value !== 'object' || value === null) return null;
  const h = value as Record<string, unknown>;
  return {
    editor: (h.editor ?? null) as EditorHandoff | null,
    editing: typeof h.editing === 'string' ? h.editing : null,
    trying: h.trying === true,
    collectionTitle: typeof h.collectionTitle === 'string' ? h.collectionTitle : null,
  };
}

export interface Authoring {
  /** Builds the editor, "My lessons" and the banner into the Lesson panel, once the panel is mounted. */
  attach(lessons: LessonController): void;
  /** Forgets the kept lessons and closes the editor (window.gimbalLab.reset). */
  reset(): void;
}

export type OpenResult = { ok: true; lessons: Lesson[] } | { ok: false; error: string };

/** The largest file a lesson or collection may be: what a link may unpack to. */
const MAX_FILE_BYTES = MAX_UNPACKED_CHARS * 3;

/** A refused document's reason: its first error, where and what, and how many more. */
function reasonOf(errors: readonly DocumentError[]): string {
  const first = errors[0];
  return first ? t('authoring.reason', { error: documentErrorLine(first), more: errors.length - 1 }) : t('authoring.notLesson');
}

/** Why a link cannot be made or read, in the page's language. */
const linkProblem = (problem: LinkProblem): string => t(`authoring.link.${problem.code}`, problem.values);

function download(name: string, text: string, type: string): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = el('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

class AuthoringUi implements Authoring {
  private saved: SavedLesson[];
  /** Why a kept lesson could not be compiled, by its text (each kept text is parsed at most once). */
  private readonly refused = new Map<string, string>();
  private editor!: LessonEditor;
  private list!: MyLessonsList;
  private banner!: OpenedBanner;
  private article!: HTMLElement;
  /** The kept lesson the editor edits (its id before any rename), or null for a new one. */
  private editing: string | null = null;
  private trying = false;

  private lessons!: LessonController;
  /** What a language switch handed over, until attach() opens it. */
  private handed: AuthoringHandoff | null;

  constructor(private readonly deps: AuthoringDeps) {
    // Only the record is read at start-up; each kept lesson is compiled when it is first looked up.
    this.saved = parseSavedLessons(deps.storage.read());
    setGuestSource((id) => this.compileKept(id));
    this.handed = readAuthoringHandoff(deps.handoff?.take());
    // A lesson being tried from the editor is registered again before the Lesson panel opens the handed-over session's lesson.
    const tried = this.handed?.trying ? (this.handed.editor?.draft as LessonDraft | undefined) : undefined;
    if (tried) {
      try {
        if (!this.register(draftText(tried).text)) this.handed = { ...this.handed!, trying: false };
      } catch {
        this.handed = { ...this.handed!, trying: false };
      }
    }
  }

  /** A kept lesson compiled (for the library, when first looked up); undefined when none is kept under the id or it is broken. */
  private compileKept(id: string): Lesson | undefined {
    const entry = this.saved.find((l) => l.id === id);
    if (!entry || this.refused.has(entry.text)) return undefined;
    const parsed = parseDocument(entry.text, `${id}${LESSON_EXTENSION}`);
    if (!parsed.ok) {
      this.refused.set(entry.text, reasonOf(parsed.errors));
      return undefined;
    }
    return { ...parsed.lesson, id };
  }

  /** Why a kept lesson cannot be opened: its first error, or null when it can. */
  private refusal(id: string): string | null {
    if (findLesson(id)) return null;
    const entry = this.saved.find((l) => l.id === id);
    return entry ? this.refused.get(entry.text) ?? t('authoring.notLesson') : t('authoring.notKept');
  }

  /** Builds the editor, "My lessons" and the banner into the Lesson panel (after the panel has built its article). */
  attach(lessons: LessonController): void {
    const { deps } = this;
    this.lessons = lessons;
    this.article = deps.panel.querySelector<HTMLElement>(':scope > article.lesson')!;
    this.editor = new LessonEditor(deps.store, deps.commands, {
      save: (draft, text) => void this.save(draft, text),
      tryAsStudent: (draft, text) => this.tryAsStudent(draft, text),
      shareLink: (draft, text) => this.lessonLink(text, draft.title),
      download: (draft, text) => download(`${fileStem(draft.id)}${LESSON_EXTENSION}`, text, 'text/markdown'),
      print: (_draft, text) => this.printText(text),
      close: () => this.closeEditor(),
    });
    this.banner = new OpenedBanner(deps.store, lessons, {
      backToEditing: () => this.backToEditing(),
      leave: () => {
        this.banner.setCollection(null);
        this.leaveLesson();
      },
      print: (id) => this.printLesson(id),
      isTrying: () => this.trying,
    });
    this.list = new MyLessonsList({
      newLesson: () => this.newLesson(),
      open: (id) => {
        const refusal = this.refusal(id);
        if (refusal === null) lessons.open(id);
        else this.list.say(t('authoring.openFailed', { id, reason: refusal }), true);
      },
      edit: (id) => this.edit(id),
      duplicate: (id) => this.duplicate(id),
      remove: (id) => this.remove(id),
      restore: (entry) => this.restore(entry),
      openFile: (file) => this.openFile(file),
      shareCollection: (title) => this.collectionLink(title),
      downloadCollection: (title) => this.downloadCollection(title),
    });
    deps.panel.prepend(this.banner.element);
    deps.panel.append(this.editor.element, this.list.element);
    this.renderList();
    this.openHandedOver();
    deps.handoff?.give(() => this.handOver());
    if (deps.linkAtStart) void this.openLink(deps.linkAtStart);
    window.addEventListener('hashchange', () => {
      if (lessonLinkKind(location.hash)) void this.openLink(location.hash);
    });
  }

  /** The work to hand over to the page a language switch reloads, or null when there is none. */
  private handOver(): AuthoringHandoff | null {
    const open = !this.editor.element.hidden || this.trying;
    const collectionTitle = this.list.typedCollectionTitle();
    if (!open && collectionTitle === null) return null;
    return { editor: open ? this.editor.handOver() : null, editing: this.editing, trying: this.trying, collectionTitle };
  }

  /** Opens what a language switch handed over: the editor as it was typed, or the lesson being tried from it. */
  private openHandedOver(): void {
    const handed = this.handed;
    this.handed = null;
    if (!handed) return;
    if (handed.collectionTitle !== null) this.list.setCollectionTitle(handed.collectionTitle);
    if (!handed.editor || !this.editor.restore(handed.editor)) return;
    this.editing = handed.editing;
    if (handed.trying && this.deps.store.get().session.lesson !== '') {
      this.trying = true;
      this.banner.render();
    } else {
      this.showEditor(true);
    }
  }

  reset(): void {
    this.deps.storage.forget();
    this.saved = [];
    this.refused.clear();
    clearGuestLessons();
    this.banner.setCollection(null);
    this.trying = false;
    this.editing = null;
    this.showEditor(false);
    this.list.reset();
    this.renderList();
  }

  /** Compiles a document and registers it as a guest lesson under `id` (its own id when absent). */
  private register(text: string, id?: string): Lesson | null {
    const parsed = parseDocument(text, `${id ?? 'lesson'}${LESSON_EXTENSION}`);
    if (!parsed.ok) return null;
    const lesson = id && id !== parsed.lesson.id ? { ...parsed.lesson, id } : parsed.lesson;
    if (isBuiltIn(lesson.id)) return null;
    addGuestLesson(lesson);
    return lesson;
  }

  private store(entries: SavedLesson[]): void {
    this.saved = entries;
    if (!this.deps.storage.write(serializeSavedLessons(entries))) {
      this.list.say(t('authoring.storageFailed'), true);
    }
    this.renderList();
  }

  private renderList(): void {
    this.list.render(this.saved);
  }

  private showEditor(on: boolean): void {
    this.editor.element.hidden = !on;
    this.article.hidden = on;
    this.list.element.hidden = on;
    this.banner.element.hidden = on || !this.banner.hasContent();
  }

  private taken = (id: string): boolean => isBuiltIn(id) || this.saved.some((l) => l.id === id);

  private newLesson(): void {
    this.editing = null;
    this.lessons.showPanel();
    this.editor.startNew(this.taken);
    this.showEditor(true);
    this.editor.focus();
  }

  private edit(id: string): void {
    const entry = this.saved.find((l) => l.id === id);
    const parsed = entry && parseDocument(entry.text, `${id}${LESSON_EXTENSION}`);
    if (!entry || !parsed || !parsed.ok) {
      this.list.say(t('authoring.editFailed', { id, reason: parsed && !parsed.ok ? reasonOf(parsed.errors) : t('authoring.notKept') }), true);
      return;
    }
    this.editing = id;
    this.editor.edit(draftFromDocument({ ...parsed.document, id }, entry.text, entry.task));
    this.showEditor(true);
    this.editor.focus();
  }

  private save(draft: LessonDraft, text: string): boolean {
    if (isBuiltIn(draft.id)) {
      this.editor.setStatus(t('authoring.builtInId', { id: draft.id }));
      return false;
    }
    const clash = this.saved.find((l) => l.id === draft.id && l.id !== this.editing);
    if (clash) {
      this.editor.setStatus(t('authoring.clash', { id: draft.id, title: clash.title }));
      return false;
    }
    const entry: SavedLesson = { id: draft.id, title: draft.title, text, origin: 'mine', savedAt: Date.now(), ...(draft.choice ? { task: draft.choice } : {}) };
    const kept = keepLesson(this.editing ? dropLesson(this.saved, this.editing) : this.saved, entry);
    if (!kept.ok) {
      this.editor.setStatus(kept.error);
      return false;
    }
    this.editing = draft.id;
    this.store(kept.lessons);
    this.register(text);
    this.editor.setStatus(t('authoring.saved', { title: draft.title }));
    return true;
  }

  private tryAsStudent(draft: LessonDraft, text: string): void {
    const lesson = this.register(text);
    if (!lesson) {
      this.editor.setStatus(t('authoring.builtInTry', { id: draft.id }));
      return;
    }
    this.trying = true;
    this.showEditor(false);
    this.lessons.commands.restart(lesson.id);
    this.lessons.showPanel();
    this.banner.render();
    this.banner.focus();
  }

  private backToEditing(): void {
    this.trying = false;
    this.leaveLesson();
    this.showEditor(true);
    this.editor.focus();
  }

  /** Closes the open lesson and brings back the scene from before it. */
  private leaveLesson(): void {
    this.lessons.commands.backToMyScene();
    this.deps.commands.setLesson('');
  }

  private closeEditor(): void {
    this.editing = null;
    this.showEditor(false);
    this.list.focusNew();
  }

  private duplicate(id: string): void {
    const entry = this.saved.find((l) => l.id === id);
    const parsed = entry && parseDocument(entry.text, `${id}${LESSON_EXTENSION}`);
    if (!entry || !parsed?.ok) return;
    const copyId = freeId(`${id}-copy`, this.taken);
    this.editing = null;
    this.editor.edit({ ...draftFromDocument({ ...parsed.document, id: copyId }, entry.text, entry.task), id: copyId, title: t('authoring.copyTitle', { title: entry.title }) });
    this.showEditor(true);
    this.editor.setStatus(t('authoring.copyStatus'));
    this.editor.focus();
  }

  private remove(id: string): SavedLesson | null {
    const entry = this.saved.find((l) => l.id === id) ?? null;
    if (entry) {
      this.store(dropLesson(this.saved, id));
      // A deleted lesson that is not open leaves the library too (Undo registers it again).
      if (this.deps.store.get().session.lesson !== id) removeGuestLesson(id);
    }
    return entry;
  }

  private restore(entry: SavedLesson): void {
    const kept = keepLesson(this.saved, entry);
    if (kept.ok) this.store(kept.lessons);
    this.register(entry.text, entry.id);
  }

  private async lessonLink(text: string, title: string): Promise<string | null> {
    const encoded = await encodeLessonLink('lesson', text, location.href);
    if (!encoded.ok) {
      this.editor.linkMessage(t('authoring.linkTooLong', { error: linkProblem(encoded.problem) }), true);
      return null;
    }
    void navigator.clipboard?.writeText(encoded.link).catch(() => undefined);
    this.editor.linkMessage(t('authoring.linkMade', { title, length: encoded.link.length, max: MAX_LINK_CHARS }), false);
    return encoded.link;
  }

  private collection(title: string): Collection | null {
    const mine = this.saved.filter((l) => l.origin === 'mine');
    if (mine.length === 0) return null;
    return { title, lessons: [...mine].reverse().map((l) => l.text) };
  }

  private async collectionLink(title: string): Promise<string | null> {
    const collection = this.collection(title);
    if (!collection) {
      this.list.say(t('authoring.needOwn'), true);
      return null;
    }
    const encoded = await encodeLessonLink('collection', serializeCollection(collection), location.href);
    if (!encoded.ok) {
      this.list.say(t('authoring.collectionTooLong', { error: linkProblem(encoded.problem) }), true);
      return null;
    }
    this.list.say(t('authoring.collectionLinkMade', { title, count: collection.lessons.length, length: encoded.link.length, max: MAX_LINK_CHARS }), false);
    return encoded.link;
  }

  private downloadCollection(title: string): void {
    const collection = this.collection(title);
    if (!collection) {
      this.list.say(t('authoring.needOwn'), true);
      return;
    }
    download(`${fileStem(title)}${COLLECTION_EXTENSION}`, serializeCollection(collection), 'application/json');
  }

  private async openLink(hash: string): Promise<void> {
    const decoded = await decodeLessonLink(hash);
    const result: OpenResult = decoded.ok
      ? decoded.kind === 'lesson' ? this.openLessonText(decoded.text, t('authoring.fromLink')) : this.openCollectionText(decoded.text)
      : { ok: false, error: linkProblem(decoded.problem) };
    if (!result.ok) {
      this.banner.say(t('authoring.linkFailed', { error: result.error }));
      this.lessons.showPanel();
    }
  }

  private async openFile(file: File): Promise<OpenResult> {
    if (file.size > MAX_FILE_BYTES) return { ok: false, error: t('authoring.fileTooBig', { name: file.name, size: file.size, max: MAX_FILE_BYTES }) };
    const text = await file.text();
    const isCollection = file.name.endsWith('.json') || text.trimStart().startsWith('{');
    return isCollection ? this.openCollectionText(text) : this.openLessonText(text, `"${file.name}"`);
  }

  /** Keeps a lesson from outside under an id of its own (never one of ours, never over a teacher's lesson). */
  private adopt(text: string, file: string, origin: LessonOrigin): { ok: true; lesson: Lesson; entry: SavedLesson } | { ok: false; error: string } {
    const parsed = parseDocument(text, file);
    if (!parsed.ok) return { ok: false, error: reasonOf(parsed.errors) };
    const same = this.saved.find((l) => l.text === text);
    const taken = (id: string) => isBuiltIn(id) || this.saved.some((l) => l.id === id && l.text !== text);
    const id = same?.id ?? freeId(parsed.lesson.id, taken);
    const lesson = { ...parsed.lesson, id };
    return { ok: true, lesson, entry: { id, title: lesson.title, text, origin: same?.origin ?? origin, savedAt: Date.now(), ...(same?.task ? { task: same.task as TaskChoice } : {}) } };
  }

  private openLessonText(text: string, from: string): OpenResult {
    const adopted = this.adopt(text, from, 'opened');
    if (!adopted.ok) return adopted;
    this.keepOpened([adopted.entry]);
    addGuestLesson(adopted.lesson);
    this.banner.setCollection(null);
    this.lessons.open(adopted.lesson.id);
    return { ok: true, lessons: [adopted.lesson] };
  }

  private openCollectionText(text: string): OpenResult {
    const parsed = parseCollection(text);
    if (!parsed.ok) return parsed;
    const lessons: Lesson[] = [];
    const entries: SavedLesson[] = [];
    for (const [i, lessonText] of parsed.collection.lessons.entries()) {
      const adopted = this.adopt(lessonText, t('authoring.collectionLesson', { n: i + 1 }), 'opened');
      if (!adopted.ok) return { ok: false, error: adopted.error };
      if (lessons.some((l) => l.id === adopted.lesson.id)) return { ok: false, error: t('authoring.repeatsId', { n: i + 1, id: adopted.lesson.id }) };
      lessons.push(adopted.lesson);
      entries.push(adopted.entry);
    }
    this.keepOpened(entries);
    for (const lesson of lessons) addGuestLesson(lesson);
    this.banner.setCollection({ title: parsed.collection.title, ids: lessons.map((l) => l.id) });
    this.lessons.open(lessons[0]!.id);
    return { ok: true, lessons };
  }

  private keepOpened(entries: SavedLesson[]): void {
    let list = this.saved;
    for (const entry of entries) {
      const kept = keepLesson(list, entry);
      if (kept.ok) list = kept.lessons;
    }
    this.store(list);
  }

  private printText(text: string): void {
    const parsed = parseDocument(text, 'handout');
    if (parsed.ok) printHandout(parsed.lesson);
  }

  private printLesson(id: string): void {
    const lesson = findLesson(id);
    if (lesson) printHandout(lesson);
  }
}

export function mountAuthoring(deps: AuthoringDeps): Authoring {
  return new AuthoringUi(deps);
}
