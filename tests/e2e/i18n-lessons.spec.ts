// Lessons in Spanish: a browser that prefers it gets each kind of question in Spanish words,
// answered with a decimal comma (a field, list boxes, a rate, a matrix, trap options built by
// the draw) and judged, and the lesson's prose in Spanish. The answers are worked out by
// lessonSolvers.ts. These are the lesson panel's, so this spec runs in the panels project,
// without the 3D views (playwright.config.ts); i18n.spec.ts has the page as a whole in Spanish
// and the pseudo-locale (the header, the layout audit, the views in words).
import { appReady as ready, test, expect } from './fixtures';
import { openLesson } from './layoutAudit';
import { LESSONS } from './catalogue';
import { fillAnswer, lockedAnswer, match, solve, type Fill } from './lessonSolvers';
import type { EulerFrame, EulerOrder } from '../../src/math';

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
