// Authoring in the app, tried as a new user would: a teacher (one browser context) writes a
// lesson with a checked task through the editor's labels and the keyboard, tries it as a
// student, saves it and shares it as a link; a student in another context opens the link,
// works through the task (the answers computed from the question's text with the math
// module) and completes it. Broken links and files are refused with a reason and lose
// nothing; a collection link opens its lessons in order; a kept lesson is edited, saved and
// still changed after a reload (and a deleted one comes back with Undo); a lesson file dropped
// on the app opens (a broken one is refused with its reason); "Try as a student" runs in
// presenter mode as a student gets it; the editor is axe-clean.
import { readFileSync } from 'node:fs';
import type { Browser, BrowserContext, Page } from '@playwright/test';
import { angleBetween, fromEuler, type EulerFrame, type EulerOrder } from '../../src/math';
import { expect, runAxe, test } from './fixtures';

const DEG = Math.PI / 180;
const TITLE = 'Locks by hand';
const TEXT = 'At a lock the middle ring lines up the other two: only $a + c$ or $a - c$ is left.\n\n$$q = [\\cos\\tfrac{\\theta}{2}, \\sin\\tfrac{\\theta}{2}\\,\\mathbf n]$$\n\n- Tait–Bryan orders lock at $b = \\pm 90°$.';

interface Opened { context: BrowserContext; page: Page; errors: string[] }

/** The second person of a test (a student beside the teacher on the worker's page): a browser context and storage of their own. */
async function openApp(browser: Browser, url = './'): Promise<Opened> {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, baseURL: test.info().project.use.baseURL });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.gimbalLab !== undefined);
  await page.evaluate(() => window.gimbalLab.ready);
  return { context, page, errors };
}

const LESSONS_KEY = 'gimbal-lab.lessons.v1';
/** A valid lesson document of our own: the lock example under another id and title. */
const DROPPED = readFileSync(new URL('../../src/lessons/templates/lock-combination.md', import.meta.url), 'utf8')
  .replace(/^id: .*$/m, 'id: dropped-lock')
  .replace(/^title: .*$/m, 'title: A dropped lesson');

const lessonPanel = (page: Page) => page.getByRole('tabpanel', { name: 'Lesson' });
const editor = (page: Page) => page.getByRole('region', { name: /^(New lesson|Edit: )/ });
const taskRegion = (page: Page) => page.getByRole('region', { name: 'Your task' });

/** The lock question answered from its text alone: the combination that keeps the pose, and its value. */
function lockAnswer(question: string): { combination: string; value: number } {
  const m = /shows (intrinsic|extrinsic) ([XYZ]{3}) with a = ([-−]?\d+)°, b = ([-−]?\d+)°, c = ([-−]?\d+)°/.exec(question);
  if (!m) throw new Error(`not a lock question: ${question}`);
  const [a, b, c] = [m[3]!, m[4]!, m[5]!].map((s) => Number(s.replace('−', '-')));
  const pose = (x: number, y: number, z: number) => fromEuler([x * DEG, y * DEG, z * DEG], m[2] as EulerOrder, m[1] as EulerFrame);
  const sum = angleBetween(pose(a!, b!, c!), pose(a! + 7, b!, c! - 7)) < 1e-9;
  return { combination: sum ? 'a + c' : 'a − c', value: sum ? a! + c! : a! - c! };
}

async function answerLock(page: Page, wrong = false): Promise<void> {
  const { question } = (await page.evaluate(() => window.gimbalLab.getState().task))!;
  const { combination, value } = lockAnswer(question);
  const task = taskRegion(page);
  await task.getByRole('group', { name: 'What is left' }).getByRole('radio', { name: combination, exact: true }).check();
  await task.getByLabel('Its value', { exact: true }).fill(String(wrong ? value + 25 : value));
  await task.getByRole('button', { name: /^Check/ }).click();
}

/** Drops a file on the lesson file zone as a user's drag sends it: dragenter, dragover, drop, with the file in a DataTransfer. */
async function dropFile(page: Page, name: string, text: string): Promise<void> {
  const zone = lessonPanel(page).locator('.my-lessons-file');
  const data = await page.evaluateHandle(([n, t]) => {
    const transfer = new DataTransfer();
    transfer.items.add(new File([t], n, { type: 'text/markdown' }));
    return transfer;
  }, [name, text] as const);
  await zone.dispatchEvent('dragenter', { dataTransfer: data });
  await zone.dispatchEvent('dragover', { dataTransfer: data });
  // The zone takes the drag (dragover's default refused, so the browser lets the file drop) and shows it.
  await expect(zone).toHaveClass(/is-dropping/);
  await zone.dispatchEvent('drop', { dataTransfer: data });
  await expect(zone).not.toHaveClass(/is-dropping/);
  await data.dispose();
}

/** Saves the lesson in the editor to My lessons and closes the editor. */
async function saveAndClose(page: Page, title: string): Promise<void> {
  const form = editor(page);
  await form.getByRole('button', { name: 'Save to my lessons' }).click();
  await expect(form.getByRole('status')).toHaveText(`Saved "${title}" to My lessons (kept in this browser).`);
  await form.getByRole('button', { name: 'Close editor' }).click();
}

/** Reloads the page (what the browser keeps stays) and shows the Lesson tab again. */
async function reloadToLessons(page: Page): Promise<void> {
  await page.reload();
  await page.evaluate(() => window.gimbalLab.ready);
  await page.getByRole('tab', { name: 'Lesson' }).click();
}

/** The teacher writes the lesson through the editor's labels (the keyboard for the buttons). */
async function writeLesson(page: Page, title: string, rounds: number): Promise<void> {
  await page.getByRole('tab', { name: 'Lesson' }).click();
  const newLesson = lessonPanel(page).getByRole('button', { name: 'New lesson' });
  await newLesson.focus();
  await page.keyboard.press('Enter');
  const form = editor(page);
  await expect(form).toBeVisible();
  await form.getByLabel('Title').fill(title);
  await form.getByLabel(/^Text/).fill(TEXT);
  await form.getByRole('checkbox', { name: 'S³ sphere' }).uncheck();
  await form.getByRole('checkbox', { name: 'Stage' }).check();
  await form.getByLabel('Step caption').fill('The rig at rest: three rings, three angles.');
  await form.getByRole('button', { name: 'Record step' }).press('Enter');
  await page.getByRole('button', { name: /^Go to K2 at/ }).click();
  await form.getByLabel('Step caption').fill('Key 2: watch which rings line up.');
  await form.getByLabel('Step caption').press('Enter');
  await form.getByLabel('Task template').selectOption({ label: 'Combination at a lock' });
  await form.getByLabel('Rounds (right answers in a row)').fill(String(rounds));
}

test.describe('authoring', () => {
  // Two browser contexts and a lesson written field by field: more than the default minute on a busy machine.
  test.describe.configure({ timeout: 180_000 });

  test('a teacher writes a lesson with a checked task and shares it as a link; a student opens it and completes it', async ({ page, app, browser }) => {
    // The teacher on the worker's page, the student in a browser context of their own.
    await app.open();
    await writeLesson(page, TITLE, 2);
    const form = editor(page);
    await expect(form.getByLabel('Id (in links and progress)')).toHaveValue('locks-by-hand');
    // The live preview renders the text through the lesson renderer (KaTeX for the formulas).
    await expect(form.getByRole('region', { name: 'Preview' }).locator('.katex').first()).toBeVisible();
    await expect(form.getByRole('region', { name: 'Preview' })).toContainText('At a lock the middle ring lines up');
    // Two recorded steps, at the playhead's times.
    await expect(form.getByRole('list', { name: 'Steps' }).getByRole('listitem')).toHaveText([/at 0 s/, /at 2 s/]);
    // A range that cannot work says why next to it, and keeps the last good task.
    const range = form.getByRole('group', { name: /First and third angles/ });
    await range.getByLabel('Highest').fill('999');
    await expect(range).toContainText('Keep it within −170 … 170°.');
    await expect(range.getByLabel('Highest')).toHaveAttribute('aria-invalid', 'true');
    await range.getByLabel('Highest').fill('50');
    await range.getByLabel('Lowest').fill('-50');
    await expect(range.locator('.editor-error')).toHaveText(['', '', '']);
    // An error of the document shows next to the field it names: a title too long for the format.
    await form.getByLabel('Id (in links and progress)').fill('Not an id!');
    await expect(form.getByLabel('Id (in links and progress)')).toHaveAttribute('aria-invalid', 'true');
    await expect(form.locator('.editor-error').filter({ hasText: /line \d+ of the document, id:/ })).toBeVisible();
    await form.getByLabel('Id (in links and progress)').fill('locks-by-hand');
    await expect(form.getByRole('status')).toHaveText(/No errors/);

    // Try as a student: the normal lesson panel, a question with fresh numbers, Check, a second try, then back.
    await form.getByRole('button', { name: 'Try as a student' }).click();
    await expect(lessonPanel(page).getByRole('heading', { name: TITLE, level: 2 })).toBeVisible();
    await expect(taskRegion(page)).toBeVisible();
    await answerLock(page, true);
    await expect.poll(async () => (await page.evaluate(() => window.gimbalLab.getState().task))?.verdict).toBe('retry');
    await answerLock(page);
    await expect(taskRegion(page).locator('.task-feedback')).toHaveText(/^Right\./);
    await lessonPanel(page).getByRole('button', { name: 'Back to editing' }).click();
    await expect(editor(page)).toBeVisible();
    expect((await page.evaluate(() => window.gimbalLab.getState())).lesson).toBe('');

    // Saved in this browser, and shared as a link.
    await form.getByRole('button', { name: 'Save to my lessons' }).click();
    await expect(form.getByRole('status')).toHaveText(/Saved "Locks by hand"/);
    await form.getByRole('button', { name: 'Make a link' }).click();
    const linkBox = form.getByLabel('Link to this lesson');
    await expect(linkBox).toHaveValue(/#lesson=1\.[0-9a-f]{8}\./);
    const link = await linkBox.inputValue();
    expect(link.length).toBeLessThanOrEqual(8000);
    await form.getByRole('button', { name: 'Close editor' }).click();
    await expect(lessonPanel(page).getByRole('region', { name: 'My lessons' }).getByText(TITLE)).toBeVisible();

    // The student, in another browser context, with a scene of their own first.
    const student = await openApp(browser);
    const mine = { order: 'ZYX' as const, keyframes: [{ time: 0, euler: [10, 20, 30] as [number, number, number] }, { time: 3, euler: [40, 50, 60] as [number, number, number] }], time: 1 };
    await student.page.evaluate((scene) => window.gimbalLab.setScene(scene), mine);
    const before = await student.page.evaluate(() => window.gimbalLab.getState().keyframes);
    await student.page.goto(new URL(link).hash ? `./${new URL(link).hash}` : link);
    await student.page.evaluate(() => window.gimbalLab.ready);
    const s = student.page;
    await expect(lessonPanel(s).getByRole('heading', { name: TITLE, level: 2 })).toBeVisible();
    await expect(lessonPanel(s)).toContainText('At a lock the middle ring lines up');
    for (let round = 1; round <= 2; round++) {
      await answerLock(s);
      await expect(taskRegion(s).locator('.task-feedback')).toHaveText(/^Right\./);
      if (round < 2) await taskRegion(s).getByRole('button', { name: /Next question|Another question/ }).click();
    }
    await expect.poll(async () => (await s.evaluate(() => window.gimbalLab.getState().task))?.done).toBe(true);
    // Leaving the lesson brings the student's own scene back.
    await lessonPanel(s).getByRole('button', { name: 'Leave this lesson' }).click();
    await expect.poll(async () => (await s.evaluate(() => window.gimbalLab.getState().keyframes))).toEqual(before);
    expect(student.errors).toEqual([]);
    await student.context.close();
  });

  test('a broken link and a broken file are refused with a reason, and the student loses nothing', async ({ page, app }) => {
    await app.open();
    await page.evaluate(() => window.gimbalLab.setScene({ order: 'YXZ', keyframes: [{ time: 0, euler: [5, 6, 7] }, { time: 2, euler: [50, 60, 70] }], lesson: 'tweening' }));
    const before = await page.evaluate(() => window.gimbalLab.getState());
    await page.evaluate(() => { location.hash = '#lesson=1.0badc0de.AAAAAAAA'; });
    await expect(lessonPanel(page).getByRole('alert')).toHaveText(/This link could not be opened: the link is damaged.*Nothing of your scene or progress changed/);
    const after = await page.evaluate(() => window.gimbalLab.getState());
    expect({ keys: after.keyframes, lesson: after.lesson, progress: after.progress }).toEqual({ keys: before.keyframes, lesson: before.lesson, progress: before.progress });
    // A file that is no lesson: the parser's reason (file, line, field) next to the picker.
    const picker = lessonPanel(page).getByLabel(/Open a lesson or collection file/);
    await picker.setInputFiles({ name: 'broken.lesson.md', mimeType: 'text/markdown', buffer: Buffer.from('---\nid: Broken Id\ntitle: 5\n---\nText\n') });
    await expect(lessonPanel(page).locator('#my-lessons-file-error')).toHaveText(/"broken\.lesson\.md" could not be opened: .*:\d+: .+Nothing of your scene or progress changed/);
    await expect(picker).toHaveAttribute('aria-invalid', 'true');
    const still = await page.evaluate(() => window.gimbalLab.getState());
    expect({ keys: still.keyframes, lesson: still.lesson }).toEqual({ keys: before.keyframes, lesson: before.lesson });
  });

  test('a collection link opens its lessons in order', async ({ page, app, browser }) => {
    // The teacher on the worker's page, the student in a browser context of their own.
    await app.open();
    for (const title of ['First of two', 'Second of two']) {
      await writeLesson(page, title, 1);
      await editor(page).getByRole('button', { name: 'Save to my lessons' }).click();
      await editor(page).getByRole('button', { name: 'Close editor' }).click();
    }
    const mine = lessonPanel(page).getByRole('region', { name: 'My lessons' });
    await mine.getByLabel('Collection title').fill('Week 3');
    await mine.getByRole('button', { name: 'Make a collection link' }).click();
    // The link is packed asynchronously (CompressionStream): it appears once packed.
    await expect(mine.getByLabel('Link to the collection')).toHaveValue(/#collection=1\./);
    const link = await mine.getByLabel('Link to the collection').inputValue();
    const student = await openApp(browser, `./${new URL(link).hash}`);
    const s = student.page;
    const nav = s.getByRole('navigation', { name: 'Collection: Week 3' });
    await expect(nav).toContainText('Week 3: lesson 1 of 2');
    await expect(lessonPanel(s).getByRole('heading', { name: 'First of two', level: 2 })).toBeVisible();
    await nav.getByRole('button', { name: /^Next in the collection/ }).click();
    await expect(lessonPanel(s).getByRole('heading', { name: 'Second of two', level: 2 })).toBeVisible();
    await expect(nav).toContainText('Week 3: lesson 2 of 2');
    // Duplicate, then delete with a confirmation, and Undo brings it back.
    await mine.getByRole('button', { name: 'Duplicate First of two' }).click();
    await expect(editor(page).getByLabel('Title')).toHaveValue('First of two (copy)');
    await expect(editor(page).getByLabel('Id (in links and progress)')).toHaveValue('first-of-two-copy');
    await editor(page).getByRole('button', { name: 'Save to my lessons' }).click();
    await editor(page).getByRole('button', { name: 'Close editor' }).click();
    await expect(mine.locator('.my-lesson-title')).toHaveText(['First of two (copy)', 'Second of two', 'First of two']);
    await mine.getByRole('button', { name: 'Delete First of two (copy)' }).click();
    await mine.getByRole('button', { name: 'Yes, delete' }).click();
    await expect(mine.locator('.my-lesson-title')).toHaveText(['Second of two', 'First of two']);
    await mine.getByRole('button', { name: 'Undo' }).click();
    await expect(mine.locator('.my-lesson-title')).toHaveText(['First of two (copy)', 'Second of two', 'First of two']);
    // reset() forgets the teacher's kept lessons, in the page and in local storage.
    await page.evaluate(() => window.gimbalLab.reset());
    await expect(mine.getByRole('listitem')).toHaveText(['None yet.']);
    expect(await page.evaluate(() => localStorage.getItem('gimbal-lab.lessons.v1'))).toBeNull();
    expect(student.errors).toEqual([]);
    await student.context.close();
  });

  test('a kept lesson is edited, saved and still changed after a reload; Undo brings a deleted one back; a broken one is refused with its reason', async ({ page, app }) => {
    await app.open();
    await writeLesson(page, TITLE, 2);
    await saveAndClose(page, TITLE);

    // After a reload the kept lesson is listed; Edit opens it with its task still a template with its ranges.
    await reloadToLessons(page);
    const mine = lessonPanel(page).getByRole('region', { name: 'My lessons' });
    await mine.getByRole('button', { name: `Edit ${TITLE}` }).click();
    const form = editor(page);
    await expect(form.getByRole('heading', { name: `Edit: ${TITLE}` })).toBeVisible();
    await expect(form.getByLabel('Task template')).toHaveValue('lock-combination');
    await form.getByLabel('Title').fill('Locks by hand, revised');
    // The id stays the kept lesson's (links and progress use it).
    await expect(form.getByLabel('Id (in links and progress)')).toHaveValue('locks-by-hand');
    await form.getByLabel(/^Text/).fill(`${TEXT}\n\nA paragraph added on the second day.`);
    const range = form.getByRole('group', { name: /First and third angles/ });
    await range.getByLabel('Lowest').fill('-40');
    await range.getByLabel('Highest').fill('40');
    await form.getByLabel('Rounds (right answers in a row)').fill('4');
    await expect(form.getByRole('status')).toHaveText(/No errors/);
    await saveAndClose(page, 'Locks by hand, revised');

    await reloadToLessons(page);
    // One lesson, changed (not a second one beside the old).
    await expect(mine.locator('.my-lesson-title')).toHaveText(['Locks by hand, revised']);
    await mine.getByRole('button', { name: 'Edit Locks by hand, revised' }).click();
    await expect(form.getByLabel('Title')).toHaveValue('Locks by hand, revised');
    await expect(form.getByLabel(/^Text/)).toHaveValue(/A paragraph added on the second day\.\s*$/);
    await expect(range.getByLabel('Lowest')).toHaveValue('-40');
    await expect(range.getByLabel('Highest')).toHaveValue('40');
    await expect(form.getByLabel('Rounds (right answers in a row)')).toHaveValue('4');
    await form.getByRole('button', { name: 'Close editor' }).click();
    // Opened, it is the changed lesson, its questions drawn from the new range.
    await mine.getByRole('button', { name: 'Open Locks by hand, revised' }).click();
    await expect(lessonPanel(page).getByRole('heading', { name: 'Locks by hand, revised', level: 2 })).toBeVisible();
    await expect(lessonPanel(page)).toContainText('A paragraph added on the second day.');
    const question = (await page.evaluate(() => window.gimbalLab.getState().task))!.question;
    const [, a, c] = /a = ([-−]?\d+)°, b = [-−]?\d+°, c = ([-−]?\d+)°/.exec(question)!.map((x) => Number(x.replace('−', '-')));
    expect(Math.abs(a!)).toBeLessThanOrEqual(40);
    expect(Math.abs(c!)).toBeLessThanOrEqual(40);
    // A reload comes back to the open kept lesson: compiled when the page asks for it.
    await reloadToLessons(page);
    await expect(lessonPanel(page).getByRole('heading', { name: 'Locks by hand, revised', level: 2 })).toBeVisible();
    await lessonPanel(page).getByRole('button', { name: 'Leave this lesson' }).click();

    // Delete asks first; Undo brings it back, in the list and in storage (it is there after a reload).
    await mine.getByRole('button', { name: 'Delete Locks by hand, revised' }).click();
    await mine.getByRole('button', { name: 'Yes, delete' }).click();
    await expect(mine.getByRole('listitem').first()).toHaveText('None yet.');
    expect(await page.evaluate((key) => JSON.parse(localStorage.getItem(key)!).lessons.length, LESSONS_KEY)).toBe(0);
    await mine.getByRole('button', { name: 'Undo' }).click();
    await expect(mine.locator('.my-lesson-title')).toHaveText(['Locks by hand, revised']);

    // A kept lesson that no longer reads as a lesson (written by hand into storage) is listed, and refused with the parser's reason.
    await page.evaluate((key) => {
      const record = JSON.parse(localStorage.getItem(key)!);
      record.lessons.push({ id: 'broken-one', title: 'Broken one', text: '---\nid: broken-one\ntitle: 5\n---\nText\n', origin: 'mine', savedAt: 1 });
      localStorage.setItem(key, JSON.stringify(record));
    }, LESSONS_KEY);
    await reloadToLessons(page);
    await expect(mine.locator('.my-lesson-title')).toHaveText(['Locks by hand, revised', 'Broken one']);
    const before = await page.evaluate(() => window.gimbalLab.getState());
    await mine.getByRole('button', { name: 'Open Broken one' }).click();
    await expect(mine.getByRole('status')).toHaveText(/The lesson "broken-one" could not be opened: broken-one\.lesson\.md:\d+: \w+: .+/);
    await mine.getByRole('button', { name: 'Edit Broken one' }).click();
    await expect(mine.getByRole('status')).toHaveText(/could not be read for editing: broken-one\.lesson\.md:\d+: /);
    const after = await page.evaluate(() => window.gimbalLab.getState());
    expect({ keys: after.keyframes, lesson: after.lesson }).toEqual({ keys: before.keyframes, lesson: before.lesson });
  });

  test('a lesson file dropped on the app opens; a broken one is refused with its reason and nothing is lost', async ({ page, app }) => {
    await app.open();
    await page.evaluate(() => window.gimbalLab.setScene({ order: 'YXZ', keyframes: [{ time: 0, euler: [5, 6, 7] }, { time: 2, euler: [50, 60, 70] }] }));
    const mine = await page.evaluate(() => window.gimbalLab.getState().keyframes);
    await page.getByRole('tab', { name: 'Lesson' }).click();
    await dropFile(page, 'dropped-lock.lesson.md', DROPPED);
    await expect(lessonPanel(page).getByRole('heading', { name: 'A dropped lesson', level: 2 })).toBeVisible();
    await expect(taskRegion(page)).toBeVisible();
    await expect(lessonPanel(page).locator('#my-lessons-file-error')).toHaveText('');
    const kept = await page.evaluate((key) => localStorage.getItem(key), LESSONS_KEY);
    expect(JSON.parse(kept!).lessons.map((l: { id: string; origin: string }) => `${l.id} ${l.origin}`)).toEqual(['dropped-lock opened']);

    // A broken file: the reason (file, line, field) next to the file control; the open lesson, the scene, progress and kept lessons stay.
    const before = await page.evaluate(() => window.gimbalLab.getState());
    await dropFile(page, 'broken.lesson.md', DROPPED.replace(/^views: .*$/m, 'views: [gimbal, telescope]'));
    await expect(lessonPanel(page).locator('#my-lessons-file-error')).toHaveText(/^"broken\.lesson\.md" could not be opened: .*:\d+: views\[1\]: .+Nothing of your scene or progress changed\.$/);
    await expect(lessonPanel(page).getByLabel(/Open a lesson or collection file/)).toHaveAttribute('aria-invalid', 'true');
    const after = await page.evaluate(() => window.gimbalLab.getState());
    expect({ keys: after.keyframes, lesson: after.lesson, progress: after.progress, task: after.task?.question })
      .toEqual({ keys: before.keyframes, lesson: before.lesson, progress: before.progress, task: before.task?.question });
    expect(await page.evaluate((key) => localStorage.getItem(key), LESSONS_KEY)).toBe(kept);
    // Leaving the dropped lesson gives the student's own scene back.
    await lessonPanel(page).getByRole('button', { name: 'Leave this lesson' }).click();
    await expect.poll(async () => page.evaluate(() => window.gimbalLab.getState().keyframes)).toEqual(mine);
  });

  test.describe(() => {
    // A projector's window: the worker's page opened at 1920×1080.
    test.use({ viewport: { width: 1920, height: 1080 } });

    test('"Try as a student" runs in presenter mode as a student gets it: PageDown and PageUp walk its steps, the task is answered there', async ({ page, app }) => {
      await app.open();
      await writeLesson(page, TITLE, 1);
      await editor(page).getByRole('button', { name: 'Try as a student' }).click();
      await expect(lessonPanel(page).getByRole('heading', { name: TITLE, level: 2 })).toBeVisible();
      // The class sees what a student sees: presenter mode, the lesson's views large, its steps from the start.
      await page.keyboard.press('p');
      await expect.poll(() => page.evaluate(() => document.documentElement.classList.contains('presenter'))).toBe(true);
      const caption = page.locator('.presenter-caption');
      await expect(caption).toHaveText(/^Step 1 of 2: The rig at rest/);
      await expect(page.locator('.presenter-where')).toContainText(TITLE);
      await page.keyboard.press('PageDown');
      await expect(caption).toHaveText(/^Step 2 of 2: Key 2: watch which rings line up\./);
      await expect.poll(async () => (await page.evaluate(() => window.gimbalLab.getState())).time).toBe(2);
      await page.keyboard.press('PageUp');
      await expect(caption).toHaveText(/^Step 1 of 2: /);
      await page.keyboard.press('ArrowRight');
      await expect(caption).toHaveText(/^Step 2 of 2: /);
      // The task stands beside the views on a wide screen; the class answers it there, and PageDown still steps from an answer field.
      const task = taskRegion(page);
      await expect(task).toBeVisible();
      await task.getByLabel('Its value', { exact: true }).focus();
      await page.keyboard.press('PageUp');
      await expect(caption).toHaveText(/^Step 1 of 2: /);
      await page.screenshot({ path: test.info().outputPath('try-presenter-1920.png') });
      await answerLock(page, true);
      await expect.poll(async () => (await page.evaluate(() => window.gimbalLab.getState().task))?.verdict).toBe('retry');
      await answerLock(page);
      await expect(task.locator('.task-feedback')).toHaveText(/^Right\./);
      // Right on the second try does not count as understood: a fresh question, right at once, completes it.
      expect((await page.evaluate(() => window.gimbalLab.getState().task))?.done).toBe(false);
      await task.getByRole('button', { name: /Next question|Another question/ }).click();
      await answerLock(page);
      await expect.poll(async () => (await page.evaluate(() => window.gimbalLab.getState().task))?.done).toBe(true);
      // Escape leaves presenter mode; Back to editing returns to the editor with the scene from before.
      await page.keyboard.press('Escape');
      await expect.poll(() => page.evaluate(() => document.documentElement.classList.contains('presenter'))).toBe(false);
      await lessonPanel(page).getByRole('button', { name: 'Back to editing' }).click();
      await expect(editor(page)).toBeVisible();
      expect((await page.evaluate(() => window.gimbalLab.getState())).lesson).toBe('');
    });
  });

  test('"Any of them": every range any question draws from is shown, says which questions draw it, and is what the student\'s numbers come from', async ({ page, app }) => {
    await app.open();
    await writeLesson(page, 'Algebra by hand', 1);
    const form = editor(page);
    await form.getByLabel('Task template').selectOption({ label: 'Product, q v q̄, matrix' });
    const question = form.getByLabel('Question', { exact: true });
    await expect(question).toHaveValue('any');
    const components = form.getByRole('group', { name: /^Components of a and b/ });
    const angle = form.getByRole('group', { name: /^Turn angle/ });
    const vector = form.getByRole('group', { name: /^Components of v, the vector q v q̄ turns/ });
    // Any of them: the three ranges, each one only some questions use saying which.
    for (const range of [components, angle, vector]) await expect(range).toBeVisible();
    await expect(components).toHaveAccessibleDescription('Drawn for: The product a b.');
    await expect(angle).toHaveAccessibleDescription('Drawn for: A vector turned: q v q̄; An entry of the matrix.');
    await expect(vector).toHaveAccessibleDescription('Drawn for: A vector turned: q v q̄.');
    const set = async (range: typeof vector, lo: number, hi: number) => {
      await range.getByLabel('Lowest').fill(String(lo));
      await range.getByLabel('Highest').fill(String(hi));
    };
    await set(components, 1, 3);
    await set(angle, 60, 90);
    await set(vector, 3, 5);
    await expect(form.getByRole('status')).toHaveText(/No errors/);
    await page.screenshot({ path: test.info().outputPath('any-of-them-ranges-1280.png') });
    expect(await runAxe(page, ['#side'])).toEqual([]);
    // One question picked: only its ranges, with nothing to say about which; the others keep what was typed.
    await question.selectOption({ label: 'A vector turned: q v q̄' });
    await expect(components).toBeHidden();
    await expect(vector).toBeVisible();
    await expect(vector.locator('.editor-range-uses')).toBeHidden();
    await question.selectOption({ label: 'Any of them, at random each time' });
    for (const range of [components, angle, vector]) await expect(range).toBeVisible();
    await expect(vector.getByLabel('Lowest')).toHaveValue('3');
    await expect(components.getByLabel('Highest')).toHaveValue('3');

    // As a student: each kind of question draws its numbers from the teacher's ranges.
    await form.getByRole('button', { name: 'Try as a student' }).click();
    await expect(taskRegion(page)).toBeVisible();
    const seen = new Set<string>();
    const inRange = (text: string, lo: number, hi: number) => text.replace(/−/g, '-').split(', ').map(Number).every((x) => Number.isInteger(x) && x >= lo && x <= hi);
    for (let seed = 1; seed <= 40 && seen.size < 3; seed++) {
      await page.evaluate((s) => window.gimbalLab.setScene({ seed: s }), seed);
      const text = (await page.evaluate(() => window.gimbalLab.getState().task))!.question;
      const product = /Let a = \(([^)]*)\) and b = \(([^)]*)\)/.exec(text);
      const turn = /q turns by (\d+)° about the [xyz] axis\./.exec(text);
      const v = /take v = \(([^)]*)\)/.exec(text);
      if (product) {
        seen.add('product');
        expect(inRange(product[1]!, 1, 3) && inRange(product[2]!, 1, 3), text).toBe(true);
      } else {
        expect(['60', '90'], text).toContain(turn![1]);
        seen.add(v ? 'sandwich' : 'matrix');
        if (v) expect(inRange(v[1]!, 3, 5), text).toBe(true);
      }
    }
    expect([...seen].sort()).toEqual(['matrix', 'product', 'sandwich']);
  });

  test('the preview shows the text as soon as it reads, while other parts still need work', async ({ page, app }) => {
    await app.open();
    await page.getByRole('tab', { name: 'Lesson' }).click();
    await lessonPanel(page).getByRole('button', { name: 'New lesson' }).click();
    const form = editor(page);
    await form.getByLabel(/^Text/).fill(TEXT);
    // No title and no steps yet: those say so next to their fields, and the text previews all the same.
    await expect(form.locator('.editor-error').filter({ hasText: /steps: must hold 1 to 20 items/ })).toBeVisible();
    const preview = form.getByRole('region', { name: 'Preview' });
    await expect(preview).toContainText('At a lock the middle ring lines up');
    await expect(preview.locator('.katex').first()).toBeVisible();
    // Text that does not read keeps its error next to the text, and the preview its last good text.
    await form.getByLabel(/^Text/).fill(`${TEXT}\n\n::: figure no-such-figure`);
    await expect(form.locator('.editor-error').filter({ hasText: /line \d+ of the text, text: .*no-such-figure/ })).toBeVisible();
    await expect(preview).toContainText('At a lock the middle ring lines up');
  });

  test('the editor is axe-clean and looks right at 1280×720, on a phone and as a printed handout', async ({ page, app }) => {
    await app.open();
    await writeLesson(page, TITLE, 2);
    await expect(editor(page).getByRole('status')).toHaveText(/No errors/);
    expect(await runAxe(page, ['#side'])).toEqual([]);
    await page.screenshot({ path: test.info().outputPath('editor-1280.png') });
    await page.setViewportSize({ width: 390, height: 844 });
    await editor(page).getByLabel('Title').scrollIntoViewIfNeeded();
    await page.screenshot({ path: test.info().outputPath('editor-phone.png') });
    await page.setViewportSize({ width: 1280, height: 720 });
    await page.evaluate(() => { window.print = () => undefined; });
    await editor(page).getByRole('button', { name: 'Print handout' }).click();
    await page.emulateMedia({ media: 'print' });
    const handout = page.locator('#lesson-handout');
    await expect(handout).toBeVisible();
    await expect(handout.locator('h1')).toHaveText(TITLE);
    await expect(handout.locator('.handout-line')).toHaveCount(2);
    await expect(page.locator('#app')).toBeHidden();
    await page.screenshot({ path: test.info().outputPath('handout-print.png'), fullPage: true });
  });
});
