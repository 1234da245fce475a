// Other languages: Spanish chosen in the header (the page speaks it, keeps the scene, the undo
// history and the lesson, and the link keeps lang=es), a lesson answered with a decimal comma,
// and the layout audit in Spanish and in the pseudo-locale en-XA (every word accented and about
// 40 % longer) at 1280×720, presenter 1920×1080, on a phone and on a tablet.
import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { audit, DESKTOP, HANDHELD, openLesson, PRESENTER, problems, settled, shoot } from './layoutAudit';
import { LESSONS } from './catalogue';
import { fillAnswer, lockedAnswer, match, solve, type Fill } from './lessonSolvers';
import type { EulerFrame, EulerOrder } from '../../src/math';

// The language is the subject here: it is kept in storage and the link, and switching it reloads
// the page, so a test that switches it, or sets it before the page loads, has a page of its own.
// The rest share the worker's page of their browser's language (the context's locale).

async function ready(page: Page): Promise<void> {
  await page.waitForFunction(() => window.gimbalLab !== undefined);
  await page.evaluate(() => window.gimbalLab.ready);
}

test.describe('Spanish, chosen in the header', () => {
  test.use({ freshPage: true });
  test('the page speaks Spanish, keeps the scene, its history and the lesson, and the link keeps lang=es', async ({ app, page }) => {
    test.setTimeout(120_000);
    await app.open();
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    // Something to keep: a lesson open, and an undoable change of the scene.
    await page.locator('#lessons-nav button').nth(1).click();
    await page.getByRole('tab', { name: 'Keyframes' }).click();
    await page.getByRole('button', { name: /^Add at playhead/ }).click();
    const before = await app.state();
    await expect(page.getByRole('button', { name: 'Undo' })).toHaveAttribute('aria-disabled', 'false');

    // The language menu is a labelled select, used from the keyboard.
    const select = page.getByRole('combobox', { name: 'Language' });
    await select.focus();
    await Promise.all([page.waitForEvent('load'), select.selectOption('es')]);
    await ready(page);

    await expect(page.locator('html')).toHaveAttribute('lang', 'es');
    await expect(page.getByRole('combobox', { name: 'Idioma' })).toHaveValue('es');
    await expect(page.getByRole('tab', { name: 'Lección' })).toBeVisible();
    await expect(page.getByRole('button', { name: 'Reproducir' })).toBeVisible();
    await expect(page.getByRole('heading', { name: 'Cardán', exact: true })).toBeVisible();
    // The tab on show, the scene and the open lesson came through; so did the undo step.
    await expect(page.getByRole('tab', { name: 'Claves' })).toHaveAttribute('aria-selected', 'true');
    const after = await app.state();
    expect(after.keyframes).toEqual(before.keyframes);
    expect(after.time).toBe(before.time);
    expect(after.lesson).toBe(before.lesson);
    expect(after.lesson).not.toBe('');
    // The same question (its seed kept), now asked in Spanish: the same orders, frames and angles.
    const asked = (q: string) => [...q.replace(/\b(intrinsic|intrínseco)\b/g, 'I').replace(/\b(extrinsic|extrínseco)\b/g, 'E').matchAll(/[XYZ]{3}|\b[IE]\b|−?\d+°/g)].map((m) => m[0]);
    expect(before.task?.question).toMatch(/^A pose is given as /);
    expect(after.task?.question).toMatch(/^Una pose viene dada como [XYZ]{3} (intrínseco|extrínseco) con \(a, b, c\) = /);
    expect(asked(after.task!.question).sort()).toEqual(asked(before.task!.question).sort());
    const undo = page.getByRole('button', { name: 'Deshacer' });
    await expect(undo).toHaveAttribute('aria-disabled', 'false');
    // Numbers follow the locale: a decimal comma in the time readout.
    await expect(page.locator('.tl-end')).toHaveText(/\d,\d\d s/);

    // The address bar and the Link box keep the language.
    await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/&lang=es$/);
    await page.getByRole('tab', { name: 'Compartir' }).click();
    const link = page.locator('#panel-share').getByRole('textbox').first();
    await expect(link).toHaveValue(/&lang=es$/);
    // Undo still works, with its words in Spanish.
    await undo.click();
    await expect(page.locator('#status')).toHaveText(/^Deshecho: /);
    expect((await app.state()).keyframes.length).toBe(before.keyframes.length - 1);
  });

  test('a link with lang=es opens in Spanish; the choice is remembered for the next visit', async ({ app, page, context }) => {
    // Three page loads.
    test.setTimeout(180_000);
    await app.open();
    const hash = await page.evaluate(() => location.hash.replace(/&lang=[^&]*/, ''));
    const shared = await context.newPage();
    await shared.goto(`./${hash}&lang=es`);
    await ready(shared);
    await expect(shared.locator('html')).toHaveAttribute('lang', 'es');
    await expect(shared.getByRole('tab', { name: 'Lección' })).toBeVisible();
    await Promise.all([shared.waitForEvent('load'), shared.getByRole('combobox', { name: 'Idioma' }).selectOption('en-XA')]);
    await ready(shared);
    await expect(shared.locator('html')).toHaveAttribute('lang', 'en-XA');
    await shared.close();
    // A visit without a language in its link speaks the one chosen last.
    const next = await context.newPage();
    await next.goto('./');
    await ready(next);
    await expect(next.locator('html')).toHaveAttribute('lang', 'en-XA');
    await expect(next.locator('#tab-lesson')).toHaveText(/^\[Ļéšš/);
    await next.close();
  });
});

test.describe('a browser that prefers Spanish', () => {
  test.use({ locale: 'es-ES' });

  test('a lesson is answered with a decimal comma, judged, and completed', async ({ app, page }) => {
    test.setTimeout(120_000);
    await app.open();
    await expect(page.locator('html')).toHaveAttribute('lang', 'es');
    await openLesson(page, 0);
    const task = page.getByRole('region', { name: 'Su tarea' });
    await expect(task.getByRole('button', { name: 'Comprobar' })).toBeVisible();
    // In English "0,5" is refused with a message; in Spanish it is 0.5. Grouping is never guessed.
    const height = task.getByLabel('Altura de la pelota y', { exact: true });
    await height.fill('1.234,5');
    await task.getByRole('button', { name: 'Comprobar' }).click();
    await expect(task.locator('.field-error').first()).toContainText('separador de miles');
    for (let round = 0; round < 10; round++) {
      const { task: snapshot } = await app.state();
      if (snapshot!.done) break;
      const question = snapshot!.question.replace(/−/g, '-');
      // The question's numbers are written the Spanish way (a decimal comma).
      expect(question).toMatch(/^Un TimeSensor con cycleInterval .* ¿a qué altura está la pelota, y cuánto ha girado el cuerpo desde su primera clave\?$/);
      const m = question.match(/cycleInterval ([\d,]+) s.*En t = ([\d,]+) s/);
      expect(m, question).not.toBeNull();
      const cycle = Number(m![1]!.replace(',', '.'));
      const at = Number(m![2]!.replace(',', '.'));
      const f = (at % cycle) / cycle;
      const y = f <= 0.5 ? 4 * f : 4 * (1 - f);
      const comma = (v: number, digits: number) => v.toFixed(digits).replace('.', ',');
      const turned = task.getByLabel('Giro del cuerpo', { exact: true });
      if (round === 0) {
        // The typical slip first (the fraction held at the last key): its feedback is Spanish too.
        await height.fill('0');
        await turned.fill('90');
        await task.getByRole('button', { name: 'Comprobar' }).click();
        await expect(task.locator('.task-feedback')).toContainText('Esa es la última clave, mantenida');
      }
      await height.fill(comma(y, 4));
      await turned.fill(comma(90 * f, 2));
      await task.getByRole('button', { name: 'Comprobar' }).click();
      await expect(task.locator('.task-feedback')).toHaveText(/^Correcto\./);
      if ((await app.state()).task!.done) break;
      await task.getByRole('button', { name: /Siguiente pregunta|Otra pregunta/ }).click();
    }
    expect((await app.state()).task!.done).toBe(true);
    await expect(task.locator('.task-status')).toHaveText('✓ Hecha');
  });
});

/** The lessons the layout is audited on in each language: the first, the gimbal lock, SLERP against Euler. */
const AUDITED_LESSONS = [0, 2, 7];

for (const locale of ['es', 'en-XA'] as const) {
  test.describe(`layout in ${locale}`, () => {
    // A browser that speaks it (the app follows navigator.languages).
    test.use({ locale: locale === 'es' ? 'es-ES' : locale });

    test('1280×720: lessons and panels, text at least 13 px, nothing cut off or on a control', async ({ app, page }, testInfo) => {
      // Three lessons and five panels, each audited: slow on a loaded machine.
      test.setTimeout(360_000);
      await app.open();
      await expect(page.locator('html')).toHaveAttribute('lang', locale);
      const found: string[] = [];
      for (const i of AUDITED_LESSONS) {
        await openLesson(page, i);
        await shoot(page, testInfo, `${locale}-desktop-lesson-${i + 1}`);
        found.push(...problems(await audit(page, DESKTOP), `${locale}, lesson ${i + 1}`));
      }
      await page.evaluate(() => window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [-30, 90, 10] }, { time: 1, euler: [30, 90, -170] }], time: 0 }));
      for (const tab of ['rig', 'keys', 'readouts', 'share', 'check']) {
        await page.locator(`#tab-${tab}`).click();
        if (tab === 'keys') await page.locator('#ke-list').getByRole('option').first().click();
        await settled(page);
        await shoot(page, testInfo, `${locale}-desktop-panel-${tab}`);
        found.push(...problems(await audit(page, DESKTOP), `${locale}, the ${tab} panel`));
      }
      expect(found).toEqual([]);
    });

    test('1280×720: the plots\' legend and numbers leave the charts their room', async ({ app, page }) => {
      await app.open();
      await expect(page.locator('html')).toHaveAttribute('lang', locale);
      await settled(page);
      // The legend beside the charts, the Describe button beside the title: in en-XA the charts had
      // 48 and 108 px, now 50 and 116 (Spanish 53 and 133, English 59 and 148), and nothing scrolls.
      const [speed, angle] = await page.locator('.plot-box').evaluateAll((boxes) => boxes.map((b) => b.getBoundingClientRect().height));
      expect(speed).toBeGreaterThanOrEqual(45);
      expect(angle).toBeGreaterThanOrEqual(112);
      const overflow = await page.getByTestId('view-plots').evaluate((view) => view.scrollHeight - view.clientHeight);
      expect(overflow).toBeLessThanOrEqual(0);
    });

    test('presenter mode at 1920×1080: text at least 20 px, nothing cut off', async ({ app, page }, testInfo) => {
      test.setTimeout(240_000);
      await page.setViewportSize({ width: 1920, height: 1080 });
      await app.open();
      await page.keyboard.press('p');
      await expect(page.locator('html')).toHaveClass(/presenter/);
      const found: string[] = [];
      for (const i of AUDITED_LESSONS) {
        await openLesson(page, i);
        await shoot(page, testInfo, `${locale}-presenter-lesson-${i + 1}`);
        found.push(...problems(await audit(page, PRESENTER), `${locale}, presenter, lesson ${i + 1}`));
      }
      expect(found).toEqual([]);
    });

    for (const [device, width, height] of [['phone', 390, 844], ['tablet', 1024, 768]] as const) {
      test.describe(`on a ${device} (${width}×${height})`, () => {
        test.use({ viewport: { width, height }, hasTouch: true, isMobile: true });

        test('lessons and the key list fit the width, nothing cut off or on a control', async ({ app, page }, testInfo) => {
          test.setTimeout(240_000);
          await app.open();
          const found: string[] = [];
          for (const i of AUDITED_LESSONS) {
            await openLesson(page, i);
            await shoot(page, testInfo, `${locale}-${device}-lesson-${i + 1}`, true);
            found.push(...problems(await audit(page, HANDHELD), `${locale}, ${device}, lesson ${i + 1}`));
          }
          // The key list, its widest: three keys in gimbal lock (each with its lock badge), long angles.
          await page.evaluate(() => window.gimbalLab.setScene({
            keyframes: [{ time: 0, euler: [-30, 90, 10] }, { time: 1, euler: [30, 90, -170] }, { time: 12.5, euler: [-130.5, -90, -170.25] }], time: 0,
          }));
          await page.locator('#tab-keys').click();
          await page.locator('#ke-list').getByRole('option').first().click();
          await settled(page);
          await shoot(page, testInfo, `${locale}-${device}-panel-keys`, true);
          found.push(...problems(await audit(page, HANDHELD), `${locale}, ${device}, the keys panel`));
          expect(found).toEqual([]);
        });
      });
    }
  });
}

test.describe('a lesson in its Spanish words', () => {
  test.use({ locale: 'es-ES', freshPage: true });

  test('gimbal lock: the prose and the task in Spanish, completed with a decimal comma; English prose again after switching back', async ({ app, page }) => {
    test.setTimeout(180_000);
    await app.open();
    await expect(page.locator('html')).toHaveAttribute('lang', 'es');
    await openLesson(page, LESSONS.findIndex((l) => l.id === 'gimbal-lock'));
    const panel = page.locator('#panel-lesson');
    await expect(page.getByRole('heading', { name: 'Bloqueo de cardán', level: 2 })).toBeVisible();
    await expect(panel).toContainText('Un cardán son tres anillos anidados, uno por cada ángulo de Euler.');
    await expect(panel).toContainText('Los órdenes de Euler propios (XYX, XZX, YXY, YZY, ZXZ, ZYZ) se bloquean en');
    await expect(panel).not.toContainText('A gimbal is three nested rings');
    await expect(panel.locator('.katex').first()).toBeVisible();

    const task = page.getByRole('region', { name: 'Su tarea' });
    await expect(task).toContainText('Prediga qué combinación de a y c sobrevive a un bloqueo');
    const check = task.getByRole('button', { name: 'Comprobar' });
    const feedback = task.locator('.task-feedback');
    /** The open question, read in Spanish, and its answer worked out with src/math (lessonSolvers.ts). */
    const answer = async () => {
      const question = (await app.state()).task!.question;
      expect(question).toMatch(/^En la clave 2 \(2 s en la línea de tiempo\) el cardán muestra /);
      const [, order, frame, a, b, c] = match(question, /muestra ([XYZ]{3}) (intrínseco|extrínseco) con a = (-?\d+)°, b = (-?\d+)°, c = (-?\d+)°: bloqueado\./);
      const english = (frame === 'intrínseco' ? 'intrinsic' : 'extrinsic') as EulerFrame;
      return { ...lockedAnswer(english, order as EulerOrder, [Number(a), Number(b), Number(c)]), a: Number(a), c: Number(c) };
    };

    // The other combination first (the typical mistake): it is answered in Spanish, and so is the hint.
    const first = await answer();
    const other = first.sum ? first.a - first.c : first.a + first.c;
    await fillAnswer(page, [{ group: 'Lo que queda', option: first.sum ? 'a − c' : 'a + c' }], task);
    await task.getByLabel('Su valor', { exact: true }).fill(`${other},0`);
    await check.click();
    await expect(feedback).toContainText('Repase la regla');
    await task.getByRole('button', { name: 'Pista' }).click();
    await expect(task).toContainText(/¿El orden es cíclico|Un orden de Euler propio/);

    for (let round = 0; round < 10; round++) {
      const { sum, value } = await answer();
      await fillAnswer(page, [{ group: 'Lo que queda', option: sum ? 'a + c' : 'a − c' }], task);
      // The value with a decimal comma, as a Spanish student writes it.
      await task.getByLabel('Su valor', { exact: true }).fill(`${value},0`);
      await check.click();
      await expect(feedback).toHaveText(/^Correcto\. Con b = .* el eje del anillo interior queda a lo largo del eje del anillo exterior/);
      if ((await app.state()).task!.done) break;
      await task.getByRole('button', { name: /Siguiente pregunta|Otra pregunta/ }).click();
    }
    expect((await app.state()).task!.done).toBe(true);
    await expect(task.locator('.task-status')).toHaveText('✓ Hecha');

    // Back to English: the same lesson, in its English words.
    const select = page.getByRole('combobox', { name: 'Idioma' });
    await Promise.all([page.waitForEvent('load'), select.selectOption('en')]);
    await ready(page);
    await expect(page.locator('html')).toHaveAttribute('lang', 'en');
    await expect(page.getByRole('heading', { name: 'Gimbal lock', level: 2 })).toBeVisible();
    await expect(panel).toContainText('A gimbal is three nested rings, one per Euler angle.');
    await expect(panel).not.toContainText('Un cardán son tres anillos');
    await expect(page.getByRole('region', { name: 'Your task' })).toContainText('Predict which combination of a and c survives a lock');
  });
});

test.describe('kinds of question in Spanish', () => {
  test.use({ locale: 'es-ES' });

  test('axis-angle: its three rounds (two kinds) asked and answered in Spanish with a decimal comma, the answers worked out by lessonSolvers.ts', async ({ app, page }) => {
    test.setTimeout(180_000);
    await app.open();
    await expect(page.locator('html')).toHaveAttribute('lang', 'es');
    await openLesson(page, LESSONS.findIndex((l) => l.id === 'axis-angle'));
    const task = page.getByRole('region', { name: 'Su tarea' });
    const feedback = task.locator('.task-feedback');
    // The solvers' English labels in Spanish; the numbers typed with a decimal comma.
    const LABELS: Record<string, string> = { 'Axis x': 'Eje x', 'Axis y': 'Eje y', 'Axis z': 'Eje z', Angle: 'Ángulo' };
    const fillSpanish = async (fills: readonly Fill[]) => {
      for (const f of fills) {
        if (!('label' in f)) throw new Error(`axis-angle has number fields only: ${JSON.stringify(f)}`);
        await task.getByLabel(LABELS[f.label] ?? f.label, { exact: true }).fill(String(f.value).replace('.', ','));
      }
    };
    for (let round = 0; round < 3; round++) {
      const question = (await app.state()).task!.question;
      // The solvers read the English question: the same numbers, put back into its words.
      let english: string;
      if (round < 2) {
        const [, s1, a1, x1, s2, a2, x2, about] = match(question, /^El cuerpo gira ([+-])(\d+)° alrededor de ([xyz]) \(el eje del mundo\), después ([+-])(\d+)° alrededor de ([xyz]) \((el eje propio|el eje fijo)/);
        english = `The body turns ${s1}${a1}° about ${x1} (the world axis), then ${s2}${a2}° about ${x2} (${about === 'el eje propio' ? 'the body' : 'the fixed'} axis).`;
        if (round === 0) {
          await task.getByRole('button', { name: 'Pista' }).click();
          await expect(task).toContainText('Siga los ejes del cuerpo');
        }
      } else {
        expect(question).toMatch(/^Un giro de θ = .* Descomponga v en v∥ a lo largo del eje y v⊥ perpendicular a él: ¿cuánto vale v∥, y adónde va v, R\(v\)\?$/);
        const [, theta, axis, v] = match(question, /θ = (-?\d+)° alrededor del eje a lo largo de (\([^)]*\)).*aplicado a v = (\([^)]*\))/);
        english = `A turn by θ = ${theta}° about the axis along ${axis!.replace(/;/g, ',')}, applied to v = ${v!.replace(/;/g, ',')}. Split v into v∥ along the axis.`;
      }
      await fillSpanish(solve('axis-angle', english));
      await task.getByRole('button', { name: 'Comprobar' }).click();
      await expect(feedback).toHaveText(/^Correcto\. (El eje es la única dirección|v∥ = \(n·v\) n con el n unitario)/);
      if ((await app.state()).task!.done) break;
      await task.getByRole('button', { name: /Siguiente pregunta|Otra pregunta/ }).click();
    }
    expect((await app.state()).task!.done).toBe(true);
    await expect(task.locator('.task-status')).toHaveText('✓ Hecha');
  });

  test('quaternion-matrix: a matrix, a half turn, then slide 26\'s false line among «Línea k» options built by the draw, answered in Spanish with a decimal comma', async ({ app, page }) => {
    test.setTimeout(180_000);
    await app.open();
    await expect(page.locator('html')).toHaveAttribute('lang', 'es');
    await openLesson(page, LESSONS.findIndex((l) => l.id === 'quaternion-matrix'));
    const task = page.getByRole('region', { name: 'Su tarea' });
    const feedback = task.locator('.task-feedback');
    // The solvers' English labels and options in Spanish.
    const words = (text: string) => ({ 'First wrong line': 'Primera línea errónea', 'Corrected x': 'x corregida' })[text] ?? text.replace(/^Line (\d+)$/, 'Línea $1');
    for (let round = 0; round < 3; round++) {
      const question = (await app.state()).task!.question;
      expect(question).not.toMatch(/\b(the|and|what|should|Line|so)\b/);
      // The solvers read the English question: the same numbers (TeX's decimal comma is {,}), put back into its words.
      const english = question
        .replace(/\{,\}/g, '.')
        .replace(/;/g, ',')
        .replace(/^La diapositiva 26 lee un cuaternión/, 'Slide 26 reads a quaternion off')
        .replace(/Línea (\d+): /g, 'Line $1: ')
        .replace('¿Cuál es la primera línea que está mal?', 'Which line is the first that is wrong?');
      if (round === 2) expect(question).toMatch(/^La diapositiva 26 lee un cuaternión .* Línea 1: .* Línea 5: .* ¿Cuál es la primera línea que está mal\? ¿Y cuánto debería valer x\?$/);
      for (const f of solve('quaternion-matrix', english)) {
        if ('label' in f) await task.getByLabel(words(f.label), { exact: true }).fill(String(f.value).replace('.', ','));
        else if ('select' in f) await task.getByLabel(words(f.select), { exact: true }).selectOption({ label: words(f.option) });
        else await task.getByRole('group', { name: words(f.group) }).getByRole('radio', { name: words(f.option), exact: true }).check();
      }
      await task.getByRole('button', { name: 'Comprobar' }).click();
      await expect(feedback).toHaveText(/^Correcto\. /);
      if ((await app.state()).task!.done) break;
      await task.getByRole('button', { name: /Siguiente pregunta|Otra pregunta/ }).click();
    }
    expect((await app.state()).task!.done).toBe(true);
    await expect(task.locator('.task-status')).toHaveText('✓ Hecha');
  });
});

test.describe('a template task in Spanish, answered through list boxes', () => {
  test.use({ locale: 'es-ES' });

  test('lock-everywhere: the orders named in Spanish, the list boxes\' words Spanish, the answer worked out by lessonSolvers.ts', async ({ app, page }) => {
    test.setTimeout(120_000);
    await app.open();
    await openLesson(page, LESSONS.findIndex((l) => l.id === 'lock-everywhere'));
    const task = page.getByRole('region', { name: 'Su tarea' });
    const question = (await app.state()).task!.question;
    const [, o1, f1, o2, f2, o3, f3] = match(question, /1\. ([XYZ]{3}) (intrínseco|extrínseco); 2\. ([XYZ]{3}) (intrínseco|extrínseco); 3\. ([XYZ]{3}) (intrínseco|extrínseco)\.$/);
    const frame = (f: string) => (f === 'intrínseco' ? 'intrinsic' : 'extrinsic');
    const english = `1. ${frame(f1!)} ${o1}; 2. ${frame(f2!)} ${o2}; 3. ${frame(f3!)} ${o3}.`;
    const list = task.getByLabel('Orden 1, ' + o1 + ': se bloquea con', { exact: true });
    await expect(list.locator('option').first()).toHaveText('Elija…');
    // The solver's English option, "body y (wing) along world z", as the Spanish list box words it.
    const PART = { x: 'x del cuerpo (morro)', y: 'y del cuerpo (ala)', z: 'z del cuerpo (deriva)' } as const;
    for (const fill of solve('lock-everywhere', english)) {
      if (!('select' in fill)) throw new Error(`lock-everywhere has list boxes only: ${JSON.stringify(fill)}`);
      const [, n, order] = fill.select.match(/^(\d)\. \w+ ([XYZ]{3}) locks with$/)!;
      const [, body, world] = fill.option.match(/^body ([xyz]) \(\w+\) along world ([xyz])$/)!;
      await task.getByLabel(`Orden ${n}, ${order}: se bloquea con`, { exact: true }).selectOption({ label: `${PART[body as 'x' | 'y' | 'z']} a lo largo de ${world} del mundo` });
    }
    await task.getByRole('button', { name: 'Comprobar' }).click();
    await expect(task.locator('.task-feedback')).toHaveText(/^Correcto\. El bloqueo llega cuando el giro central lleva el eje del último giro sobre el del primero\./);
    expect((await app.state()).task!.done).toBe(true);
  });
});

test.describe('a rate in Spanish', () => {
  test.use({ locale: 'es-ES' });

  test('several-keys: the segments said in Spanish with decimal commas and ";", its sign slip answered in Spanish, then completed with a decimal comma', async ({ app, page }) => {
    test.setTimeout(180_000);
    await app.open();
    await openLesson(page, LESSONS.findIndex((l) => l.id === 'several-keys'));
    const task = page.getByRole('region', { name: 'Su tarea' });
    const feedback = task.locator('.task-feedback');
    const check = task.getByRole('button', { name: 'Comprobar' });
    /** The open question, read in Spanish, and its answer worked out by lessonSolvers.ts from the same numbers in its English words. */
    const answer = async () => {
      const question = (await app.state()).task!.question;
      const seg = '(\\d+)° alrededor del eje ([xyz])';
      const [, d1, x1, s1, d2, x2, s2, d3, x3, s3] = match(question, new RegExp(`^Desde el reposo: ${seg} en ([\\d,]+) s; luego ${seg} del cuerpo en ([\\d,]+) s; luego ${seg} del cuerpo en ([\\d,]+) s\\. ¿En qué clave cambia más`));
      const s = (x: string) => x.replace(',', '.');
      const english = `From rest: ${d1}° about ${x1} in ${s(s1!)} s, then ${d2}° about the body's ${x2} in ${s(s2!)} s, then ${d3}° about the body's ${x3} in ${s(s3!)} s.`;
      const [key, change, axis] = solve('several-keys', english) as [Fill & { option: string }, Fill & { value: number }, Fill & { option: string }];
      return { key: key.option.replace('key', 'la clave'), change: change.value, axis: axis.option === 'changes' ? 'cambia' : 'sigue siendo el mismo' };
    };
    const fill = async (a: { key: string; change: number; axis: string }) => {
      await fillAnswer(page, [{ group: 'Cambio mayor en', option: a.key }, { group: 'El eje de giro en esa clave', option: a.axis }], task);
      // The number with a decimal comma, as a Spanish student writes it.
      await task.getByLabel('Cambio de velocidad', { exact: true }).fill(String(a.change).replace('.', ','));
      await check.click();
    };

    // The typical mistake first: before − after, the sign the other way.
    const first = await answer();
    await fill({ ...first, change: -first.change });
    await expect(feedback).toContainText('El tamaño es correcto, el signo no');
    await expect(feedback).not.toContainText(/\b(the|speed|key)\b/);

    for (let round = 0; round < 10; round++) {
      await fill(await answer());
      await expect(feedback).toHaveText(/^Correcto\. Cada tramo de SLERP gira a su propia velocidad constante/);
      if ((await app.state()).task!.done) break;
      await task.getByRole('button', { name: /Siguiente pregunta|Otra pregunta/ }).click();
    }
    expect((await app.state()).task!.done).toBe(true);
    await expect(task.locator('.task-status')).toHaveText('✓ Hecha');
  });
});

test.describe('Spanish beyond the chrome: views in words, errors and the concept check', () => {
  test.use({ locale: 'es-ES' });

  test('a view description, a refused key time, a failed import and a concept-check item and its result, all in Spanish', async ({ app, page }) => {
    test.setTimeout(180_000);
    await app.open();
    await expect(page.locator('html')).toHaveAttribute('lang', 'es');
    await page.evaluate(() =>
      window.gimbalLab.setScene({ order: 'XYZ', frame: 'intrinsic', keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, euler: [90, 60, 0] }, { time: 4, euler: [-30, 10, 170] }], time: 3 }),
    );

    // The views in words: the live description and the full one on demand, numbers with a decimal comma.
    const sphere = page.getByTestId('view-sphere');
    await expect(sphere.locator('.view-live')).toHaveText(/^S³: 3 claves; de clave a clave el cuerpo gira .*El cabezal está entre K2 y K3, al 50 % del tramo \(3,00 s\).*Ángulos de Euler 1,\d\d×; SLERP 1,00×\.$/);
    await expect(page.getByTestId('view-gimbal').locator('.view-live')).toHaveText(/^Cardán, XYZ intrínseco: a -?\d+,\d°; b \d+,\d°; c -?\d+,\d°\. /);
    await page.getByRole('button', { name: 'Describir con palabras la vista de S³' }).click();
    const words = page.getByRole('region', { name: 'La vista de S³ en palabras', exact: true });
    await expect(words).toContainText('La vista S³ proyecta los cuaterniones unitarios estereográficamente desde −1');
    await expect(words).toContainText(/Ángulos de Euler \(naranja\) gira \d+°, un rodeo de 1,\d\d× el camino más corto/);

    // A key time that breaks the order is refused beside the field, in Spanish, and changes nothing.
    const before = await app.state();
    await page.getByRole('tab', { name: 'Claves' }).click();
    await page.getByRole('listbox').getByRole('option').nth(1).click();
    const time = page.getByLabel('Tiempo de K2');
    await time.fill('5');
    await time.press('Enter');
    await expect(time).toHaveAttribute('aria-invalid', 'true');
    await expect(time).toHaveAccessibleDescription(/K2 debe ir antes de K3 \(4 s\): los tiempos de los fotogramas clave deben crecer estrictamente/);
    expect((await app.state()).keyframes).toEqual(before.keyframes);

    // An import that finds nothing to animate: the English result for the API, Spanish beside the text.
    await page.getByRole('tab', { name: 'Compartir' }).click();
    const share = page.getByRole('tabpanel', { name: 'Compartir' });
    const world = '#VRML V2.0 utf8\nTransform { children [] }\n';
    expect(await page.evaluate((text) => window.gimbalLab.importText(text), world)).toMatchObject({ ok: false, error: expect.stringMatching(/^line \d+: expected an OrientationInterpolator/) });
    await share.getByLabel('Texto de interpoladores, mundo, JSON de glTF o BVH').fill(world);
    await share.getByRole('button', { name: 'Importar', exact: true }).click();
    await expect(share.locator('#share-import-error')).toHaveText(/^línea \d+: se esperaba un nodo OrientationInterpolator o PositionInterpolator, pero no hay ninguno$/);
    expect((await app.state()).keyframes).toEqual(before.keyframes);
    // The lecture's example imports, and its report and status are Spanish too.
    await share.getByRole('button', { name: 'Pegar el ejemplo de la clase' }).click();
    await share.getByRole('button', { name: 'Importar', exact: true }).click();
    await expect(share.locator('#share-import-error')).toHaveText('');
    await expect(page.locator('#status')).toHaveText(/^Se importó OrientationInterpolator .* de VRML97: \d+ claves, en 1 s$/);
    await expect(share.getByRole('list', { name: 'Lo que se leyó' })).toContainText('Ángulos de Euler: XYZ intrínseco, el de la escena que estaba abierta');

    // The concept check: an item in Spanish, answered, then its verdict and explanation.
    await page.getByRole('tab', { name: 'Prueba' }).click();
    const panel = page.locator('#panel-check');
    await panel.getByRole('button', { name: 'Saltar la prueba inicial' }).click();
    await panel.getByRole('button', { name: 'Hacer la prueba final' }).click();
    await expect(panel.getByRole('heading', { name: 'Pregunta 1 de 16' })).toBeVisible();
    const group = panel.getByRole('group', { name: /^La caja 1 se gira \d+° en torno al eje [XYZ] del mundo/ });
    await expect(group).toBeVisible();
    await group.getByRole('radio', { name: 'En orientaciones distintas.', exact: true }).check();
    await panel.getByRole('button', { name: 'Terminar la prueba' }).click();
    const results = panel.getByRole('region', { name: 'Sus resultados' });
    await expect(results.getByText('Prueba inicial: — · Prueba final: 6 %')).toBeVisible();
    await expect(results.getByRole('table', { name: 'Su resultado por concepto' }).getByRole('row', { name: /Las rotaciones no conmutan/ })).toBeVisible();
    await results.getByText('Prueba final, pregunta a pregunta, con explicaciones').click();
    await expect(results.getByText('Correcta. Su respuesta: En orientaciones distintas.')).toBeVisible();
    await expect(results.getByText(/^Las rotaciones en torno a ejes distintos no conmutan/)).toBeVisible();
    await expect(results.getByText('Incorrecta. Su respuesta: sin respuesta').first()).toBeVisible();
    expect(await app.axe(['#panel-check'])).toEqual([]);
  });

  test('every lesson\'s figures speak Spanish, with a decimal comma; a parser\'s detail is Spanish beside the import', async ({ app, page }) => {
    test.setTimeout(180_000);
    await app.open();
    await expect(page.locator('html')).toHaveAttribute('lang', 'es');
    // Words any English figure text has, and none of the Spanish catalogue or lessons use.
    const ENGLISH = /\b(the|and|of|is|are|at|to|by|from|with|about|along|turns?|keys?|rings?|locked|inside|outside|show|take|another|numbers|speed|playhead|order|degrees)\b/i;
    const seen: string[] = [];
    for (let i = 0; i < LESSONS.length; i++) {
      await openLesson(page, i);
      const figures = page.locator('.lesson-figure');
      const count = await figures.count();
      for (let k = 0; k < count; k++) {
        const figure = figures.nth(k);
        const text = await figure.evaluate((node) => {
          const copy = node.cloneNode(true) as HTMLElement;
          for (const source of copy.querySelectorAll('annotation')) source.remove();
          const names = [...copy.querySelectorAll('[aria-label], [aria-valuetext]')].map((n) => `${n.getAttribute('aria-label') ?? ''} ${n.getAttribute('aria-valuetext') ?? ''}`);
          return [copy.textContent ?? '', ...names].join(' ');
        });
        seen.push(text);
        expect(text, `${LESSONS[i]!.id}, figure ${k + 1}`).not.toMatch(ENGLISH);
      }
    }
    expect(seen.length).toBeGreaterThanOrEqual(20);
    expect(seen.join(' ')).toMatch(/\d,\d/);

    // A BVH file whose OFFSET has two numbers: the API's error in English, the same problem in Spanish beside the text.
    const bvh = 'HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n';
    expect(await page.evaluate((text) => window.gimbalLab.importText(text), bvh)).toMatchObject({ ok: false, error: 'line 4: OFFSET takes three numbers' });
    await page.getByRole('tab', { name: 'Compartir' }).click();
    const share = page.getByRole('tabpanel', { name: 'Compartir' });
    await share.getByLabel('Texto de interpoladores, mundo, JSON de glTF o BVH').fill(bvh);
    await share.getByRole('button', { name: 'Importar', exact: true }).click();
    await expect(share.locator('#share-import-error')).toHaveText('línea 4: OFFSET lleva tres números');

    // A glTF whose JSON has a comma before "]": where (line and column, found by the app) and what, in Spanish, none of the browser's own text.
    const gltf = '{\n  "asset": { "version": "2.0" },\n  "nodes": [ {}, {}, ],\n  "animations": []\n}\n';
    expect(await page.evaluate((text) => window.gimbalLab.importText(text), gltf)).toMatchObject({ ok: false, line: 3, error: 'line 3: the JSON could not be read at column 22: a comma stands just before “]”: JSON allows none after the last item' });
    await share.getByLabel('Texto de interpoladores, mundo, JSON de glTF o BVH').fill(gltf);
    await share.getByRole('button', { name: 'Importar', exact: true }).click();
    await expect(share.locator('#share-import-error')).toHaveText('línea 3: no se pudo leer el JSON en la columna 22: hay una coma justo antes de “]”: JSON no admite ninguna tras el último elemento');

    // A lesson file that is no lesson, opened in "My lessons": the checker's reason in Spanish next to the file control, its place (file, line, field) as it is.
    await page.getByRole('tab', { name: 'Lección' }).click();
    await page.locator('#my-lessons-file').setInputFiles({ name: 'broken.lesson.md', mimeType: 'text/markdown', buffer: Buffer.from('---\nid: Broken Id\ntitle: 5\n---\nText\n') });
    const fileError = page.locator('#my-lessons-file-error');
    await expect(fileError).toContainText('"broken.lesson.md":2: encabezado: falta el campo short');
    await expect(page.locator('#my-lessons-file')).toHaveAttribute('aria-invalid', 'true');
    await expect(page.locator('#my-lessons-file')).toHaveAccessibleDescription(/falta el campo short/);
    // A lesson file that reads clears the reason (and leaves the shared page as reset() finds it).
    await page.locator('#my-lessons-file').setInputFiles({ name: 'lock.lesson.md', mimeType: 'text/markdown', buffer: readFileSync(new URL('../../src/lessons/templates/lock-combination.md', import.meta.url)) });
    await expect(fileError).toHaveText('');
    await expect(page.locator('#my-lessons-file')).not.toHaveAttribute('aria-invalid', 'true');
  });

  test('a link that cannot be opened says why in Spanish, and keeps the scene', async ({ app, page }) => {
    await app.open('v=2&keys=0:0,0,0:1,0,0,0;1:0,0,0:1,0,0,0');
    await expect(page.locator('html')).toHaveAttribute('lang', 'es');
    await expect(page.getByRole('alert').filter({ hasText: 'no es un enlace de Gimbal Lab de la versión 1' })).toBeVisible();
    expect((await app.state()).keyframes.map((k) => k.euler)).toEqual([[0, 0, 0], [90, 60, 0], [-30, 10, 170]]);
  });
});
