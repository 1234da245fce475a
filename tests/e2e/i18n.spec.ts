// Other languages: Spanish chosen in the header (the page speaks it, keeps the scene, the undo
// history and the lesson, and the link keeps lang=es), the views, errors and the concept check in
// Spanish, and the layout audit in Spanish and in the pseudo-locale en-XA (every word accented and about
// 40 % longer) at 1280×720, presenter 1920×1080, on a phone and on a tablet. Each kind of lesson
// question in Spanish: i18n-lessons.spec.ts.
import { readFileSync } from 'node:fs';
import { appReady as ready, test, expect } from './fixtures';
import { auditScreen, DESKTOP, HANDHELD, openLesson, PRESENTER, settled } from './layoutAudit';
import { LESSONS } from './catalogue';

// The language is the subject here: it is kept in storage and the link, and switching it reloads
// the page, so a test that switches it, or sets it before the page loads, has a page of its own.
// The rest share the worker's page of their browser's language (the context's locale).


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
        found.push(...(await auditScreen(page, testInfo, DESKTOP, `${locale}, lesson ${i + 1}`, `${locale}-desktop-lesson-${i + 1}`)).found);
      }
      await page.evaluate(() => window.gimbalLab.setScene({ keyframes: [{ time: 0, euler: [-30, 90, 10] }, { time: 1, euler: [30, 90, -170] }], time: 0 }));
      for (const tab of ['rig', 'keys', 'readouts', 'share', 'check']) {
        await page.locator(`#tab-${tab}`).click();
        if (tab === 'keys') await page.locator('#ke-list').getByRole('option').first().click();
        await settled(page);
        found.push(...(await auditScreen(page, testInfo, DESKTOP, `${locale}, the ${tab} panel`, `${locale}-desktop-panel-${tab}`)).found);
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
        found.push(...(await auditScreen(page, testInfo, PRESENTER, `${locale}, presenter, lesson ${i + 1}`, `${locale}-presenter-lesson-${i + 1}`)).found);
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
            found.push(...(await auditScreen(page, testInfo, HANDHELD, `${locale}, ${device}, lesson ${i + 1}`, `${locale}-${device}-lesson-${i + 1}`, true)).found);
          }
          // The key list, its widest: three keys in gimbal lock (each with its lock badge), long angles.
          await page.evaluate(() => window.gimbalLab.setScene({
            keyframes: [{ time: 0, euler: [-30, 90, 10] }, { time: 1, euler: [30, 90, -170] }, { time: 12.5, euler: [-130.5, -90, -170.25] }], time: 0,
          }));
          await page.locator('#tab-keys').click();
          await page.locator('#ke-list').getByRole('option').first().click();
          await settled(page);
          found.push(...(await auditScreen(page, testInfo, HANDHELD, `${locale}, ${device}, the keys panel`, `${locale}-${device}-panel-keys`, true)).found);
          expect(found).toEqual([]);
        });
      });
    }
  });
}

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
