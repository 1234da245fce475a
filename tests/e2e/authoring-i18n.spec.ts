// The lesson editor and "My lessons" in Spanish, tried as a teacher whose browser prefers it:
// every label, button and message in Spanish by its accessible name; a lesson written with a
// task built from a template; bad entries refused in Spanish beside their controls; a language
// switch (which reloads the page) with work typed and not yet saved keeps all of it, in English
// and back; the lesson saved, tried as a student and checked, its task asked in Spanish; axe
// finds nothing on the Spanish editor and list; a broken link is refused in Spanish. One page for all of it (the language is the subject: the page is its own).
import type { Page } from '@playwright/test';
import { angleBetween, fromEuler, type EulerFrame, type EulerOrder } from '../../src/math';
import { expect, runAxe, test } from './fixtures';
import { audit, DESKTOP, problems } from './layoutAudit';

const DEG = Math.PI / 180;
const TITLE = 'Bloqueos a mano';
const TEXT = 'En un bloqueo el anillo central alinea los otros dos: solo queda $a + c$ o $a - c$.\n\n- Los órdenes de Tait–Bryan se bloquean en $b = \\pm 90°$.';
const CAPTION = 'Una leyenda a medio escribir';

async function ready(page: Page): Promise<void> {
  await page.waitForFunction(() => window.gimbalLab !== undefined);
  await page.evaluate(() => window.gimbalLab.ready);
}

/** Chooses a language in the header's menu (named in the page's language) and waits for the page to come back in it. */
async function switchTo(page: Page, menu: string, locale: string): Promise<void> {
  await Promise.all([page.waitForEvent('load'), page.getByRole('combobox', { name: menu }).selectOption(locale)]);
  await ready(page);
  await expect(page.locator('html')).toHaveAttribute('lang', locale);
}

/** The lock question, asked in Spanish, answered from its numbers: the combination that keeps the pose, and its value. */
function lockAnswer(question: string): { combination: string; value: number } {
  const m = /muestra ([XYZ]{3}) (intrínseco|extrínseco) con a = ([-−]?\d+)°, b = ([-−]?\d+)°, c = ([-−]?\d+)°: bloqueado/.exec(question);
  if (!m) throw new Error(`not a lock question in Spanish: ${question}`);
  const [a, b, c] = [m[3]!, m[4]!, m[5]!].map((s) => Number(s.replace('−', '-')));
  const frame: EulerFrame = m[2] === 'intrínseco' ? 'intrinsic' : 'extrinsic';
  const pose = (x: number, y: number, z: number) => fromEuler([x * DEG, y * DEG, z * DEG], m[1] as EulerOrder, frame);
  const sum = angleBetween(pose(a!, b!, c!), pose(a! + 7, b!, c! - 7)) < 1e-9;
  return { combination: sum ? 'a + c' : 'a − c', value: sum ? a! + c! : a! - c! };
}

test.describe('the lesson editor in Spanish', () => {
  test.describe.configure({ timeout: 240_000 });

  test('labels, a task from a template, bad entries refused in Spanish, a language switch keeps the work, saved and tried', async ({ browser }) => {
    const context = await browser.newContext({ locale: 'es-ES', viewport: { width: 1280, height: 720 }, baseURL: test.info().project.use.baseURL });
    const page = await context.newPage();
    const errors: string[] = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto('./');
    await ready(page);
    await expect(page.locator('html')).toHaveAttribute('lang', 'es');

    // My lessons, in Spanish.
    await page.getByRole('tab', { name: 'Lección' }).click();
    const panel = page.getByRole('tabpanel', { name: 'Lección' });
    const mine = panel.getByRole('region', { name: 'Mis lecciones' });
    await expect(mine.getByRole('heading', { name: 'Mis lecciones' })).toBeVisible();
    await expect(mine.getByRole('listitem')).toHaveText(['Todavía ninguna.']);
    await expect(mine.getByLabel('Abrir un archivo de lección o de colección (.lesson.md, .lessons.json), o suéltelo aquí')).toBeAttached();
    await mine.getByRole('button', { name: 'Nueva lección' }).click();

    // The editor: every control found by its Spanish name.
    const form = page.getByRole('region', { name: 'Nueva lección' });
    await expect(form).toBeVisible();
    await expect(form.getByLabel(/^Texto \(Markdown/)).toHaveValue(/^De qué trata esta lección, con \$q = /);
    await form.getByLabel('Título', { exact: true }).fill(TITLE);
    await expect(form.getByLabel('Identificador (en enlaces y progreso)')).toHaveValue('bloqueos-a-mano');
    await expect(form.getByLabel('Identificador (en enlaces y progreso)')).toHaveAccessibleDescription('Letras minúsculas, cifras y guiones.');
    await form.getByLabel(/^Texto \(Markdown/).fill(TEXT);
    await expect(form.getByRole('region', { name: 'Vista previa' })).toContainText('En un bloqueo el anillo central');
    const views = form.getByRole('group', { name: 'Vistas (una o dos)' });
    await expect(views.getByRole('checkbox', { name: 'Cardán' })).toBeChecked();
    await views.getByRole('checkbox', { name: 'Esfera S³' }).uncheck();
    await views.getByRole('checkbox', { name: 'Escenario' }).check();
    await expect(form.getByText(/^Escena inicial: \d+ claves, XYZ intrínseco, comparando /)).toBeVisible();
    const caption = form.getByLabel('Leyenda del paso');
    // A step without its caption is refused in Spanish next to the field.
    await form.getByRole('button', { name: 'Grabar el paso' }).click();
    await expect(caption).toHaveAccessibleDescription(/^Escriba primero la leyenda: lo que la clase debe ver en este momento\./);
    await caption.fill('El cardán en reposo: tres anillos, tres ángulos.');
    await form.getByRole('button', { name: 'Grabar el paso' }).click();
    await page.getByRole('button', { name: /^Ir a K2 en/ }).click();
    await caption.fill('Clave 2: observe qué anillos se alinean.');
    await caption.press('Enter');
    const steps = form.getByRole('list', { name: 'Pasos' }).getByRole('listitem');
    await expect(steps).toHaveText([/\(en 0 s\)/, /\(en 2 s\)/]);
    await expect(form.getByRole('button', { name: 'Quitar el paso 2' })).toBeVisible();
    const template = form.getByLabel('Plantilla de tarea');
    await expect(template.getByRole('option')).toHaveText(['Euler en un instante', 'Combinación en un bloqueo', 'Producto, q v q̄, matriz', 'Pesos de SLERP', 'Orden que se bloquea']);
    await template.selectOption({ label: 'Combinación en un bloqueo' });
    await expect(form.getByText(/^Una postura en bloqueo de cardán; el estudiante dice qué combinación/)).toBeVisible();

    // Bad entries: each refused in Spanish beside its control, the last good task kept.
    const rounds = form.getByLabel('Rondas (respuestas correctas seguidas)');
    await rounds.fill('0');
    await expect(rounds).toHaveAttribute('aria-invalid', 'true');
    await expect(rounds).toHaveAccessibleDescription('Un número entero de 1 a 10.');
    const range = form.getByRole('group', { name: 'Primer y tercer ángulo (a y c) (°): números nuevos entre' });
    await range.getByLabel('Mínimo').fill('-500');
    await expect(range.getByLabel('Mínimo')).toHaveAccessibleDescription(/Manténgalo entre −170 … 170°\./);
    await expect(form.getByRole('status')).toHaveText('Corrija los ajustes de la tarea marcados: mientras tanto, la lección conserva su última tarea válida.');
    await range.getByLabel('Mínimo').fill('-60');
    await range.getByLabel('Máximo').fill('-59');
    await expect(range).toContainText('Deje margen para números nuevos: al menos 5° entre los extremos.');
    await range.getByLabel('Máximo').fill('60');
    await expect(range.locator('.editor-error')).toHaveText(['', '', '']);
    // Work typed and not saved: a caption half written, the rounds still refused.
    await caption.fill(CAPTION);
    expect(await runAxe(page, ['#side'])).toEqual([]);
    // The layout audit on the Spanish editor, its messages on show: at its top and at its task.
    const found: string[] = [];
    for (const part of ['h2.editor-title', '.editor-task']) {
      await form.locator(part).evaluate((e) => e.scrollIntoView({ block: 'start' }));
      found.push(...problems(await audit(page, DESKTOP), `es, the editor at ${part}`));
    }

    // A switch to English reloads the page: the editor comes back with all of it, in English words.
    await switchTo(page, 'Idioma', 'en');
    const english = page.getByRole('region', { name: 'New lesson' });
    await expect(english).toBeVisible();
    await expect(english.getByLabel('Title', { exact: true })).toHaveValue(TITLE);
    await expect(english.getByLabel('Id (in links and progress)')).toHaveValue('bloqueos-a-mano');
    await expect(english.getByLabel(/^Text \(Markdown/)).toHaveValue(TEXT);
    await expect(english.getByRole('checkbox', { name: 'Stage' })).toBeChecked();
    await expect(english.getByRole('checkbox', { name: 'S³ sphere' })).not.toBeChecked();
    await expect(english.getByRole('list', { name: 'Steps' }).getByRole('listitem')).toHaveText([/^El cardán en reposo.*\(at 0 s\)/, /^Clave 2: .*\(at 2 s\)/]);
    await expect(english.getByLabel('Step caption')).toHaveValue(CAPTION);
    await expect(english.getByLabel('Task template')).toHaveValue('lock-combination');
    const enRange = english.getByRole('group', { name: 'First and third angles (a and c) (°): fresh numbers from' });
    await expect(enRange.getByLabel('Lowest')).toHaveValue('-60');
    await expect(english.getByLabel('Rounds (right answers in a row)')).toHaveValue('0');
    await expect(english.getByLabel('Rounds (right answers in a row)')).toHaveAccessibleDescription('A whole number from 1 to 10.');

    // And back to Spanish: still all there.
    await switchTo(page, 'Language', 'es');
    await expect(form).toBeVisible();
    await expect(form.getByLabel('Título', { exact: true })).toHaveValue(TITLE);
    await expect(caption).toHaveValue(CAPTION);
    await expect(steps).toHaveCount(2);
    await expect(rounds).toHaveAccessibleDescription('Un número entero de 1 a 10.');
    await rounds.fill('2');
    await caption.fill('');
    await expect(form.getByRole('status')).toHaveText('Sin errores: la lección está lista para probarla, guardarla o compartirla.');

    // Saved, tried as a student and checked.
    await form.getByRole('button', { name: 'Guardar en mis lecciones' }).click();
    await expect(form.getByRole('status')).toHaveText(`«${TITLE}» guardada en Mis lecciones (en este navegador).`);
    await form.getByRole('button', { name: 'Probar como estudiante' }).click();
    await expect(panel.getByText('Está probando esta lección tal como la recibe un estudiante.')).toBeVisible();
    const task = page.getByRole('region', { name: 'Su tarea' });
    await expect(task).toBeVisible();
    // The task built from the template asks in Spanish (the template's translation).
    await expect(task).toContainText('En un bloqueo de cardán, diga qué combinación del primer y el tercer ángulo sigue contando, y su valor.');
    const { question } = (await page.evaluate(() => window.gimbalLab.getState().task))!;
    const { combination, value } = lockAnswer(question);
    await task.getByRole('group', { name: 'Lo que queda' }).getByRole('radio', { name: combination, exact: true }).check();
    await task.getByLabel('Su valor', { exact: true }).fill(String(value));
    await task.getByRole('button', { name: /^Comprobar/ }).click();
    await expect(task.locator('.task-feedback')).toHaveText(/^Correcto\./);
    await panel.getByRole('button', { name: 'Volver a editar' }).click();
    await form.getByRole('button', { name: 'Cerrar el editor' }).click();
    await expect(mine.locator('.my-lesson-title')).toHaveText([TITLE]);
    for (const verb of ['Abrir', 'Editar', 'Duplicar', 'Eliminar']) await expect(mine.getByRole('button', { name: `${verb} ${TITLE}` })).toBeVisible();
    await expect(mine.getByRole('heading', { name: 'Compartir todas mis lecciones, en orden, como una colección' })).toBeVisible();
    await expect(mine.getByLabel('Título de la colección')).toHaveValue('Mis lecciones');
    await mine.getByRole('button', { name: `Eliminar ${TITLE}` }).click();
    await expect(mine.getByText(`¿Eliminar «${TITLE}»?`)).toBeVisible();
    await mine.getByRole('button', { name: 'Conservarla' }).click();
    expect(await runAxe(page, ['#side'])).toEqual([]);
    await mine.locator('.my-lessons-list').first().evaluate((e) => e.scrollIntoView({ block: 'start' }));
    found.push(...problems(await audit(page, DESKTOP), 'es, My lessons'));
    expect(found).toEqual([]);
    // A broken lesson link says why in Spanish, and nothing is lost.
    await page.evaluate(() => { location.hash = '#lesson=1.abc'; });
    await expect(panel.getByRole('alert')).toHaveText('No se pudo abrir este enlace: el enlace está dañado: debería tener la forma lesson=1.checksum.data. Nada de su escena ni de su progreso ha cambiado.');
    await expect(mine.locator('.my-lesson-title')).toHaveText([TITLE]);
    expect(errors).toEqual([]);
    await context.close();
  });

  test('in the pseudo-locale at 1280×720 (every word about 40 % longer): the editor and My lessons, nothing cut off or on a control', async ({ browser }) => {
    const context = await browser.newContext({ locale: 'en-XA', viewport: { width: 1280, height: 720 }, baseURL: test.info().project.use.baseURL });
    const page = await context.newPage();
    await page.goto('./');
    await ready(page);
    await expect(page.locator('html')).toHaveAttribute('lang', 'en-XA');
    await page.locator('#tab-lesson').click();
    const side = page.locator('#panel-lesson');
    const found: string[] = [];
    await side.locator('.my-lessons').evaluate((e) => e.scrollIntoView({ block: 'start' }));
    found.push(...problems(await audit(page, DESKTOP), 'en-XA, My lessons'));
    await side.locator('.my-lessons-new').click();
    const form = side.locator('.lesson-editor');
    await form.locator('input[type="number"]').last().fill('0');
    await form.locator('fieldset.editor-range input[type="number"]').first().fill('-500');
    for (const part of ['h2.editor-title', '.editor-text', '.editor-views', '.editor-task', '.editor-footer']) {
      await form.locator(part).evaluate((e) => e.scrollIntoView({ block: 'start' }));
      found.push(...problems(await audit(page, DESKTOP), `en-XA, the editor at ${part}`));
    }
    expect(found).toEqual([]);
    await context.close();
  });
});
