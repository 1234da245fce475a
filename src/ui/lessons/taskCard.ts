// A lesson's task: a small state machine. Each question comes from the lesson (task.make)
// with numbers drawn from (scene seed, lesson); the student commits a prediction and presses
// Check; only then is it judged (lessons/judge.ts), the verdict shown, and the lesson's reveal
// applied to the scene together with the next seed (lessons/random.ts, nextSeed), so "Next
// question" has fresh numbers and no reload or undo brings an answered question back. Hints
// escalate with wrong answers (or on request). The task is done after `rounds` right answers
// in a row.
import { button, el, setText } from '../../dom/el';
import { lessonIndex } from '../../lessons/catalogue';
import { judge } from '../../lessons/judge';
import { nextSeed, questionRandom } from '../../lessons/random';
import { blocksToText, fitFormulas, forgetFormulas, renderBlocks } from '../../lessons/text';
import type { Answer, Challenge, Lesson, TaskSnapshot } from '../../lessons/types';
import type { Commands } from '../../model/commands';
import type { Progress } from '../../model/progress';
import type { Store } from '../../model/store';
import { answerControl, type FieldControl } from './answerFields';

const ASK = 'Answer, then press Check.';
const HINT_LEADS = ['Look: ', 'Try: ', 'Then: '] as const;

/** One lesson's task while its panel is open. */
interface TaskRun {
  readonly lesson: Lesson;
  /** The seed of the question on show. */
  seed: number;
  /** After an answer: the seed the scene has moved on to, for the next question. */
  nextSeed: number | null;
  attempt: number;
  streak: number;
  wrong: number;
  hintsShown: number;
  done: boolean;
  phase: 'asking' | 'answered';
  challenge: Challenge;
  feedback: string;
}

function pose(lesson: Lesson, seed: number): TaskRun {
  return {
    lesson, seed, nextSeed: null, attempt: 0, streak: 0, wrong: 0, hintsShown: 0, done: false, phase: 'asking',
    challenge: lesson.task.make(questionRandom(seed, lesson.id), 0), feedback: ASK,
  };
}

export class TaskCard {
  readonly element = el('section', 'lesson-task');
  private readonly status = el('p', 'task-status');
  private readonly prompt = el('p', 'task-prompt');
  private readonly question = el('div', 'task-question');
  private readonly fields = el('div', 'task-fields');
  private readonly check = el('button', 'task-check', 'Check');
  private readonly hint = button('Hint', () => this.moreHints(), { className: 'task-hint' });
  private readonly next = button('Next question', () => this.nextQuestion(), { className: 'task-next' });
  private readonly hints = el('ol', 'task-hints');
  private readonly feedback = el('p', 'task-feedback');
  private controls: FieldControl[] = [];
  private run: TaskRun | null = null;

  constructor(
    private readonly store: Store,
    private readonly commands: Commands,
    private readonly progress: Progress,
    /** A reveal changed the scene: it counts as the lesson's own scene, not the student's. */
    private readonly revealed: () => void,
  ) {
    this.element.setAttribute('aria-labelledby', 'lesson-task-title');
    const head = el('div', 'task-head');
    const title = el('h3', 'task-title', 'Your task');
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
    this.hints.setAttribute('aria-label', 'Hints');
    this.feedback.id = 'lesson-task-feedback';
    this.feedback.setAttribute('aria-live', 'polite');
    this.element.append(head, this.prompt, this.question, form, this.feedback, this.hints);
  }

  /** Asks `lesson`'s question for `seed`, from the start (attempts and streak at zero). */
  start(lesson: Lesson, seed: number): void {
    this.run = pose(lesson, seed);
    this.renderQuestion();
  }

  stop(): void {
    this.run = null;
  }

  /** A seed came from outside (setScene, a link): unless it is the one we moved to, start over with it. */
  seedChanged(seed: number): void {
    const run = this.run;
    if (run && seed !== run.seed && seed !== run.nextSeed) this.start(run.lesson, seed);
  }

  snapshot(): TaskSnapshot | null {
    const run = this.run;
    if (!run) return null;
    return {
      lesson: run.lesson.id, done: run.done, feedback: run.feedback, attempt: run.attempt + 1, streak: run.streak,
      rounds: run.lesson.task.rounds, question: blocksToText(run.challenge.question), phase: run.phase,
    };
  }

  renderStatus(): void {
    const run = this.run;
    if (!run) return;
    const rounds = run.lesson.task.rounds;
    const streak = rounds > 1 ? ` · ${run.streak} of ${rounds} right in a row` : '';
    const before = !run.done && this.progress.isDone(run.lesson.id) ? ' · done before' : '';
    setText(this.status, run.done ? '✓ Done' : `Question ${run.attempt + 1}${streak}${before}`);
    this.status.classList.toggle('is-done', run.done);
  }

  private moreHints(): void {
    if (!this.run) return;
    this.run.hintsShown = Math.min(this.run.challenge.hints.length, this.run.hintsShown + 1);
    this.renderHints();
  }

  private renderHints(): void {
    const run = this.run;
    if (!run) return;
    const shown = run.challenge.hints.slice(0, run.hintsShown);
    this.hints.replaceChildren(...shown.map((h, i) => el('li', undefined, `${HINT_LEADS[Math.min(i, 2)]}${h}`)));
    this.hints.hidden = shown.length === 0;
    this.hint.disabled = run.hintsShown >= run.challenge.hints.length || run.phase === 'answered';
  }

  private renderPhase(): void {
    const run = this.run;
    if (!run) return;
    const asking = run.phase === 'asking';
    for (const c of this.controls) c.setEnabled(asking);
    this.check.hidden = !asking;
    this.next.hidden = asking;
    setText(this.next, run.done ? 'Another question' : 'Next question');
    setText(this.feedback, asking && run.feedback === ASK ? '' : run.feedback);
    this.feedback.classList.toggle('is-right', !asking && run.feedback.startsWith('Right'));
    this.feedback.classList.toggle('is-wrong', !asking && !run.feedback.startsWith('Right'));
    this.renderStatus();
    this.renderHints();
  }

  private renderQuestion(): void {
    const run = this.run;
    if (!run) return;
    setText(this.prompt, run.lesson.task.prompt);
    forgetFormulas(this.question);
    this.question.replaceChildren(renderBlocks(run.challenge.question).fragment);
    this.controls = run.challenge.fields.map(answerControl);
    this.fields.replaceChildren(...this.controls.map((c) => c.element));
    fitFormulas(this.question);
    this.renderPhase();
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
    const run = this.run;
    if (!run || run.phase !== 'asking') return;
    const answer = this.readAnswer();
    if (!answer) return;
    const verdict = judge(run.challenge, answer);
    run.phase = 'answered';
    run.feedback = verdict.feedback;
    if (verdict.correct) {
      run.streak++;
    } else {
      run.streak = 0;
      run.wrong++;
      run.hintsShown = Math.max(run.hintsShown, Math.min(run.wrong, run.challenge.hints.length));
    }
    const justDone = verdict.correct && !run.done && run.streak >= run.lesson.task.rounds;
    if (justDone) run.done = true;
    this.renderPhase();
    this.next.focus();
    this.reveal(run, justDone);
  }

  /** Shows the answer in the scene (with the next seed), and marks the lesson done. */
  private reveal(run: TaskRun, justDone: boolean): void {
    const { reveal, revealView } = run.challenge;
    const number = lessonIndex(run.lesson.id) + 1;
    run.nextSeed = nextSeed(run.seed);
    this.commands.setScene({ ...reveal, seed: run.nextSeed }, reveal ? `Lesson ${number}: the answer shown` : 'Answer checked');
    if (reveal) this.revealed();
    if (revealView) this.commands.setView(revealView);
    if (!justDone) return;
    const everDone = this.progress.isDone(run.lesson.id);
    this.progress.markDone(run.lesson.id);
    if (!everDone) this.commands.notify(`Lesson ${number} done: ${run.lesson.title}`);
  }

  private nextQuestion(): void {
    const run = this.run;
    if (!run) return;
    run.seed = run.nextSeed ?? nextSeed(run.seed);
    run.nextSeed = null;
    // An undo may have taken the scene back to the answered question's seed: move it on again.
    if (this.store.get().scene.seed !== run.seed) this.commands.setScene({ seed: run.seed }, 'Next question');
    run.attempt++;
    run.phase = 'asking';
    run.feedback = ASK;
    run.challenge = run.lesson.task.make(questionRandom(run.seed, run.lesson.id), run.streak);
    // Hints belong to a question; the escalation (how many show at once) carries over.
    run.hintsShown = Math.min(run.wrong, run.challenge.hints.length);
    this.renderQuestion();
    this.controls[0]?.focus();
  }
}
