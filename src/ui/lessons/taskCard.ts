// A lesson's task card: it renders the lesson session the store holds (src/model/lessonSession.ts)
// and sends what the student does through the lesson commands (src/lessons/sessionCommands.ts):
// Check, Hint, Next question. The question and its fields are rebuilt only when the question
// changes (lesson, seed, round); what the student typed is the fields' own until then. After a
// first wrong answer the same question stays open for a second try; after the second the worked
// solution is shown; the verdict never states the value before that.
import { button, el, setText } from '../../dom/el';
import { ASK, challengeFor } from '../../lessons/session';
import { findLesson } from '../../lessons/library';
import { fitFormulas, forgetFormulas, renderBlocks, renderInline } from '../../lessons/text';
import type { LessonCommands } from '../../lessons/sessionCommands';
import type { Answer } from '../../lessons/types';
import type { LessonSession } from '../../model/lessonSession';
import type { Progress } from '../../model/progress';
import type { Store } from '../../model/store';
import { t } from '../../i18n';
import { answerControl, type FieldControl } from './answerFields';

export class TaskCard {
  readonly element = el('section', 'lesson-task');
  private readonly status = el('p', 'task-status');
  private readonly prompt = el('p', 'task-prompt');
  private readonly question = el('div', 'task-question');
  private readonly fields = el('div', 'task-fields');
  private readonly check = el('button', 'task-check', t('task.check'));
  private readonly hint: HTMLButtonElement;
  private readonly next: HTMLButtonElement;
  private readonly hints = el('ol', 'task-hints');
  private readonly feedback = el('p', 'task-feedback');
  private readonly solution = el('div', 'task-solution');
  private controls: FieldControl[] = [];
  /** The question on show ("lesson:seed:round"), and the session last rendered. */
  private shownQuestion = '';
  private shown: LessonSession | null = null;

  constructor(
    private readonly store: Store,
    private readonly lessons: LessonCommands,
    private readonly progress: Progress,
  ) {
    this.hint = button(t('task.hint'), () => lessons.moreHints(), { className: 'task-hint' });
    this.next = button(t('task.next'), () => {
      lessons.nextQuestion();
      this.controls[0]?.focus();
    }, { className: 'task-next' });
    this.element.setAttribute('aria-labelledby', 'lesson-task-title');
    const head = el('div', 'task-head');
    const title = el('h3', 'task-title', t('task.title'));
    title.id = 'lesson-task-title';
    head.append(title, this.status);
    const form = el('form', 'task-form');
    form.setAttribute('aria-labelledby', 'lesson-task-title');
    form.noValidate = true;
    this.check.type = 'submit';
    const actions = el('div', 'task-actions');
    actions.append(this.check, this.hint, this.next);
    form.append(this.fields, actions);
    form.addEventListener('submit', (event) => {
      event.preventDefault();
      this.submit();
    });
    this.hints.setAttribute('aria-label', t('task.hints'));
    this.feedback.id = 'lesson-task-feedback';
    this.feedback.setAttribute('aria-live', 'polite');
    this.solution.setAttribute('aria-label', t('task.solution'));
    this.element.append(head, this.prompt, this.question, form, this.feedback, this.solution, this.hints);
  }

  /** Focus on the first answer field (or Next, after an answer). */
  focusFirst(): void {
    if (this.shown?.phase === 'answered') this.next.focus();
    else this.controls[0]?.focus();
  }

  /** Renders the session; cheap when it did not change. */
  render(session: LessonSession): void {
    if (session === this.shown) return;
    const before = this.shown;
    this.shown = session;
    const lesson = findLesson(session.lesson);
    if (!lesson) return;
    const key = `${session.lesson}:${session.seed}:${session.round}`;
    const challenge = challengeFor(lesson, session.seed, session.round);
    if (key !== this.shownQuestion) {
      this.shownQuestion = key;
      setText(this.prompt, lesson.task.prompt);
      forgetFormulas(this.question);
      this.question.replaceChildren(renderBlocks(challenge.question).fragment);
      this.controls = challenge.fields.map(answerControl);
      this.fields.replaceChildren(...this.controls.map((c) => c.element));
      fitFormulas(this.question);
    }
    const asking = session.phase === 'asking';
    for (const c of this.controls) c.setEnabled(asking);
    this.check.hidden = !asking;
    setText(this.check, session.verdict === 'retry' ? t('task.checkAgain') : t('task.check'));
    this.next.hidden = asking;
    setText(this.next, session.done ? t('task.another') : t('task.next'));
    setText(this.feedback, session.feedback === ASK ? '' : session.feedback);
    this.feedback.classList.toggle('is-right', session.verdict === 'right');
    this.feedback.classList.toggle('is-wrong', session.verdict === 'wrong' || session.verdict === 'retry');
    this.solution.replaceChildren();
    if (session.solution) {
      const p = el('p');
      renderInline(p, session.solution);
      this.solution.append(p);
    }
    this.solution.hidden = !session.solution;
    this.renderStatus();
    this.renderHints(challenge.hints, session);
    // Focus follows the verdict: Next after a final one, the first field for a second try.
    // The verdict and what it reveals are brought into view (on a phone, below the pinned view).
    if (before && before.phase === 'asking' && !asking) {
      this.next.focus({ preventScroll: true });
      this.revealInView();
    } else if (before && before.phase === 'asking' && session.verdict === 'retry' && before.feedback !== session.feedback) {
      this.revealInView();
    }
  }

  /** Scrolls the least that shows the verdict, the worked solution and Next together. */
  private revealInView(): void {
    // After this frame's layout: the reveal may still change what sits above the card.
    requestAnimationFrame(() => {
      const end = this.solution.hidden ? this.feedback : this.solution;
      const behavior = matchMedia('(prefers-reduced-motion: reduce)').matches ? 'auto' : 'smooth';
      end.scrollIntoView({ block: 'nearest', behavior });
    });
  }

  renderStatus(): void {
    const session = this.shown;
    const lesson = session && findLesson(session.lesson);
    if (!session || !lesson) return;
    const rounds = lesson.task.rounds;
    const parts = [t('task.question', { n: session.attempt + 1 })];
    if (session.phase === 'asking' && session.tries > 0) parts.push(t('task.secondTry'));
    if (rounds > 1) parts.push(t('task.streak', { streak: session.streak, rounds }));
    if (session.practice) parts.push(t('task.practice'));
    if (!session.done && this.progress.isDone(lesson.id)) parts.push(t('task.doneBefore'));
    setText(this.status, session.done ? t('task.done') : parts.join(' · '));
    this.status.classList.toggle('is-done', session.done);
  }

  private renderHints(all: readonly string[], session: LessonSession): void {
    const shown = all.slice(0, session.hintsShown);
    this.hints.replaceChildren(...shown.map((h, i) => el('li', undefined, t('task.hintLead', { step: String(Math.min(i, 2)), hint: h }))));
    this.hints.hidden = shown.length === 0;
    this.hint.disabled = session.hintsShown >= all.length || session.phase === 'answered';
  }

  /** Every field's value, or null (with the problems shown beside the fields) when one cannot be read. */
  private readAnswer(): Answer | null {
    const answer: Record<string, number | string> = {};
    let firstBad: FieldControl | null = null;
    for (const control of this.controls) {
      const result = control.read();
      if ('error' in result) {
        control.setError(result.error);
        firstBad ??= control;
      } else {
        control.setError('');
        answer[control.field.id] = result.value;
      }
    }
    firstBad?.focus();
    return firstBad ? null : (answer as Answer);
  }

  private submit(): void {
    if (this.store.get().session.phase !== 'asking') return;
    const answer = this.readAnswer();
    if (answer) this.lessons.submit(answer);
  }
}
