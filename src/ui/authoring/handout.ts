// A lesson printed as a handout: its title, text and formulas, the task's prompt and one of
// its questions (fresh numbers) with a blank line per answer field — no app chrome. The
// handout is built into its own element outside the app; the print stylesheet shows only it.
import { el } from '../../dom/el';
import { loadTex } from '../../dom/tex';
import { t } from '../../i18n';
import { freshSeed, questionRandom } from '../../lessons/random';
import { renderBlocks } from '../../lessons/text';
import type { Lesson } from '../../lessons/types';

const HANDOUT_ID = 'lesson-handout';

/** Builds the handout of `lesson` (replacing any earlier one); the page prints only it. */
export function buildHandout(lesson: Lesson, seed = freshSeed()): HTMLElement {
  document.getElementById(HANDOUT_ID)?.remove();
  const sheet = el('article', 'lesson-handout');
  sheet.id = HANDOUT_ID;
  sheet.setAttribute('aria-hidden', 'true');
  const challenge = lesson.task.make(questionRandom(seed, lesson.id), 0);
  const task = el('section', 'handout-task');
  const answers = el('ol', 'handout-answers');
  for (const field of challenge.fields) {
    const li = el('li');
    const options = field.kind === 'choice' ? ` (${field.options.map((o) => o.label).join(' / ')})` : field.unit ? ` (${field.unit})` : '';
    li.append(el('span', 'handout-label', `${field.label}${options}:`), el('span', 'handout-line'));
    answers.append(li);
  }
  task.append(el('h2', undefined, t('authoring.handout.task')), el('p', 'handout-prompt', lesson.task.prompt), renderBlocks(challenge.question).fragment, answers);
  sheet.append(el('h1', undefined, lesson.title), renderBlocks(lesson.text).fragment, task);
  document.body.append(sheet);
  return sheet;
}

/** Builds the handout and opens the browser's print dialog once its formulas are typeset. */
export function printHandout(lesson: Lesson): void {
  buildHandout(lesson);
  void loadTex().then(() => requestAnimationFrame(() => window.print()));
}
