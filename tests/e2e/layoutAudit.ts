// A layout audit run inside the page: the type sizes of every visible text, controls cut off
// by a box that does not scroll, selects too narrow for their chosen option, boxes whose
// content overflows sideways, text lying on a control or on other text, and controls lying on
// each other. It returns findings in words, so a failing test says what and where. With it, the
// helpers the layout specs share (layout.spec.ts, i18n.spec.ts): the sizes audited, opening a
// lesson in any language, waiting for the views, and screenshots.
import type { Page, TestInfo } from '@playwright/test';
import { expect } from './fixtures';

export interface AuditOptions {
  /** Smallest font size (px) allowed for any visible text. */
  readonly minPx: number;
  /** Smallest font size (px) for text in the views (labels, legends, toolbars, plots) and the presenter caption. */
  readonly viewMinPx: number;
}

export interface AuditResult {
  /** The smallest font size seen, and where. */
  readonly smallest: { px: number; where: string };
  readonly smallestInViews: { px: number; where: string };
  readonly small: string[];
  readonly clipped: string[];
  readonly overflowing: string[];
  readonly textOnControl: string[];
  readonly textOnText: string[];
  readonly controlOnControl: string[];
}

export function audit(page: Page, options: AuditOptions): Promise<AuditResult> {
  return page.evaluate(runAudit, options);
}

/** 1280×720: nothing under 13 px. */
export const DESKTOP: AuditOptions = { minPx: 13, viewMinPx: 13 };
/** Presenter mode at 1920×1080: nothing under 20 px. */
export const PRESENTER: AuditOptions = { minPx: 20, viewMinPx: 20 };
/** Phones and tablets: the same 13 px as a laptop (they are held closer). */
export const HANDHELD: AuditOptions = { minPx: 13, viewMinPx: 13 };

/** Everything an audit found, as one list of sentences (empty when the layout is clean). */
export function problems(result: AuditResult, where: string): string[] {
  return [
    ...result.small.map((p) => `${where}: small text ${p}`),
    ...result.clipped.map((p) => `${where}: ${p}`),
    ...result.overflowing.map((p) => `${where}: overflows: ${p}`),
    ...result.textOnControl.map((p) => `${where}: ${p}`),
    ...result.textOnText.map((p) => `${where}: ${p}`),
    ...result.controlOnControl.map((p) => `${where}: ${p}`),
  ];
}

/** Every view has drawn the newest state, and every formula is typeset. */
export async function settled(page: Page): Promise<void> {
  await expect(page.locator('[aria-busy="true"]')).toHaveCount(0);
  await page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve()))));
}

/** A screenshot, attached to the test and written to its output folder. */
async function shoot(page: Page, testInfo: TestInfo, name: string, fullPage = false): Promise<void> {
  const path = testInfo.outputPath(`${name}.png`);
  await page.screenshot({ path, fullPage });
  await testInfo.attach(name, { path, contentType: 'image/png' });
}

/** E2E_SHOTS=1: a screenshot of every page the layout specs audit, not only of those with a finding. */
const EVERY_SHOT = Boolean(process.env.E2E_SHOTS);

/**
 * Audits the page and returns the result with its findings in words (`where` begins each). The
 * page is screenshot as `shot` (the whole page with `fullPage`) where the audit found something,
 * so a failure shows what it found, and every page with E2E_SHOTS=1: a screenshot costs about
 * 0.1–0.2 s of CPU here, and the layout sweeps audit about a hundred pages.
 */
export async function auditScreen(page: Page, testInfo: TestInfo, options: AuditOptions, where: string, shot: string, fullPage = false): Promise<{ result: AuditResult; found: string[] }> {
  // A whole page (a phone's, a tablet's) is audited from its top, as its screenshot shows it: where
  // a lesson opened scrolls the page, the views pinned at the top cover what scrolled beneath them,
  // which the audit would count as lying on them.
  if (fullPage) await page.evaluate(() => window.scrollTo(0, 0));
  const result = await audit(page, options);
  const found = problems(result, where);
  if (found.length > 0 || EVERY_SHOT) await shoot(page, testInfo, shot, fullPage);
  return { result, found };
}

/** The header's lesson buttons, found by their place (their words change with the language). */
const lessonButtons = (page: Page) => page.locator('#lessons-nav button');

/** Folds the Lessons menu open where the header folds the lessons into one. */
export async function showLessons(page: Page): Promise<void> {
  const menu = page.locator('.lessons-menu-toggle');
  if ((await menu.isVisible()) && (await menu.getAttribute('aria-expanded')) !== 'true') await menu.click();
}

/** How many lessons the header lists. */
export async function lessonCount(page: Page): Promise<number> {
  const count = await lessonButtons(page).count();
  expect(count, 'the Lessons navigation lists the lessons').toBeGreaterThanOrEqual(10);
  return count;
}

/**
 * Opens lesson `index` from the header (through its menu where the header folds it; pressed
 * where it is hidden, as at the projector) and waits for the views; returns the lesson's name.
 */
export async function openLesson(page: Page, index: number): Promise<string> {
  await showLessons(page);
  const button = lessonButtons(page).nth(index);
  const name = (await button.getAttribute('aria-label')) ?? (await button.innerText());
  if (await button.isVisible()) await button.click();
  else await button.evaluate((b: HTMLButtonElement) => b.click());
  // The menu folds away again on a phone: follow the button by its place, shown or not.
  await expect(button).toHaveAttribute('aria-current', 'true');
  await settled(page);
  return name;
}

/** Runs in the page: self-contained (no imports, no closures over test code). */
function runAudit({ minPx, viewMinPx }: AuditOptions): AuditResult {
  /** The views and the presenter caption: the larger minimum applies there. */
  const VIEW_TEXT = '.views, .presenter-caption';
  /**
   * The 3D views' CSS2D labels: where they sit is the views' label layout (its own spec checks
   * that they do not collide); here they count for type size only.
   */
  const SCENE_LABELS = '.view-labels, .rig-labels';
  /** Boxes meant to scroll sideways: formulas (with a scroll cue). */
  const SCROLLS_SIDEWAYS = '.scroll-cue, .lesson-math, .katex-display';
  /** 3D content may reach past a view's edge (the views frame it); not a layout overflow. */
  const MAY_OVERFLOW = '.view:not(.view-plots), .view-labels, .rig-labels, .gl-canvas';
  const CONTROLS = 'button, select, input, textarea, a[href], summary, [role="tab"], [role="slider"]';
  /** Off the screen until focused, on purpose. */
  const OFF_SCREEN = '.skip-link:not(:focus)';

  const describe = (el: Element): string => {
    const id = el.id ? `#${el.id}` : '';
    const cls = typeof el.className === 'string' && el.className ? `.${el.className.trim().split(/\s+/).join('.')}` : '';
    const text = (el.getAttribute('aria-label') ?? el.textContent ?? '').trim().replace(/\s+/g, ' ').slice(0, 40);
    return `${el.tagName.toLowerCase()}${id}${cls} "${text}"`;
  };

  interface Box { left: number; top: number; right: number; bottom: number }
  const area = (b: Box) => Math.max(0, b.right - b.left) * Math.max(0, b.bottom - b.top);
  const intersect = (a: Box, b: Box): Box => ({
    left: Math.max(a.left, b.left), top: Math.max(a.top, b.top), right: Math.min(a.right, b.right), bottom: Math.min(a.bottom, b.bottom),
  });
  /** area(intersect(a, b)), without making the box (the overlap checks below ask it for every pair). */
  const overlap = (a: Box, b: Box) =>
    Math.max(0, Math.min(a.right, b.right) - Math.max(a.left, b.left)) * Math.max(0, Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top));
  // The layout viewport: a phone browser may zoom out to show a page that is too wide, so innerWidth would grow with it.
  const width = document.documentElement.clientWidth;
  const viewport: Box = { left: 0, top: 0, right: width, bottom: document.documentElement.clientHeight };
  const pageScrolls = document.documentElement.scrollHeight > document.documentElement.clientHeight + 1;

  /**
   * What an ancestor does to the boxes inside it: null when it clips nothing, else its box and
   * whether it scrolls. Asked for every text and control inside it, so each is worked out once
   * (the page does not change during the audit; selectNeeds's copies are gone before).
   */
  const clips = new Map<Element, { rect: Box; scrolls: boolean } | null>();
  const clipOf = (parent: Element) => {
    let clip = clips.get(parent);
    if (clip === undefined) {
      const style = getComputedStyle(parent);
      if (style.overflowX === 'visible' && style.overflowY === 'visible') clip = null;
      else {
        // A box that scrolls in a direction does not hide what it cuts there: it can be scrolled to.
        const scrollsX = /auto|scroll/.test(style.overflowX) && parent.scrollWidth > parent.clientWidth;
        const scrollsY = /auto|scroll/.test(style.overflowY) && parent.scrollHeight > parent.clientHeight;
        clip = { rect: parent.getBoundingClientRect(), scrolls: scrollsX || scrollsY };
      }
      clips.set(parent, clip);
    }
    return clip;
  };

  /** The part of `box` left visible by the element's clipping ancestors (and the viewport, when the page does not scroll). */
  const visiblePart = (el: Element, box: Box): { box: Box; clippedBy: Element | null } => {
    let visible = box;
    let clippedBy: Element | null = null;
    for (let parent = el.parentElement; parent; parent = parent.parentElement) {
      const clip = clipOf(parent);
      if (clip === null) continue;
      const before = area(visible);
      visible = intersect(visible, clip.rect);
      // Cut by a box that does not scroll in that direction: truly hidden.
      if (area(visible) < before - 1 && !clip.scrolls && !clippedBy) clippedBy = parent;
    }
    if (!pageScrolls) {
      const before = area(visible);
      visible = intersect(visible, viewport);
      if (area(visible) < before - 1 && !clippedBy) clippedBy = document.documentElement;
    }
    return { box: visible, clippedBy };
  };

  const isShown = (el: Element): boolean => {
    if (!el.checkVisibility({ checkOpacity: true, checkVisibilityCSS: true })) return false;
    const r = el.getBoundingClientRect();
    if (r.width <= 1 || r.height <= 1) return false; // visually hidden text for screen readers
    const style = getComputedStyle(el);
    return !(style.clipPath !== 'none' || style.clip.startsWith('rect'));
  };

  /** The size text is drawn at: SVG text is scaled with its drawing. */
  const drawnSize = (el: Element): number => {
    const px = parseFloat(getComputedStyle(el).fontSize);
    if (el instanceof SVGGraphicsElement) {
      const m = el.getScreenCTM();
      if (m) return px * Math.hypot(m.a, m.b);
    }
    return px;
  };

  /**
   * The width each select needs to show its chosen option whole (text, padding, border and the
   * arrow): a copy holding only that option, free of the width it was given, laid out beside it
   * (so it has the same font and styles) and measured. Every copy is put in, measured and taken
   * out together, before anything else is measured: one layout for them all, and the page as it
   * was for the rest of the audit.
   */
  const selectNeeds = (() => {
    const copies = new Map<HTMLSelectElement, HTMLSelectElement>();
    for (const select of document.querySelectorAll('select')) {
      const chosen = select.selectedOptions[0];
      if (!chosen) continue;
      const copy = select.cloneNode(false) as HTMLSelectElement;
      copy.removeAttribute('id');
      copy.append(chosen.cloneNode(true));
      copy.style.cssText += ';position:absolute;visibility:hidden;width:auto;min-width:0;max-width:none;flex:none;field-sizing:content;';
      select.after(copy);
      copies.set(select, copy);
    }
    const needs = new Map([...copies].map(([select, copy]) => [select, copy.getBoundingClientRect().width]));
    for (const copy of copies.values()) copy.remove();
    return (select: HTMLSelectElement): number => needs.get(select) ?? 0;
  })();

  const small: string[] = [];
  const clipped: string[] = [];
  const overflowing: string[] = [];
  const textOnControl: string[] = [];
  const textOnText: string[] = [];
  const controlOnControl: string[] = [];
  let smallest = { px: Infinity, where: '' };
  let smallestInViews = { px: Infinity, where: '' };

  // ---- type sizes, and the text boxes for the overlap check ----------------------------
  const textBoxes: { el: Element; box: Box }[] = [];
  const all = Array.from(document.body.querySelectorAll('*'));
  for (const el of all) {
    if (el.closest('.katex-mathml, script, style, noscript, option')) continue;
    // KaTeX: the formula's own size counts; its sub- and superscripts are smaller by design.
    const inKatex = el.closest('.katex');
    if (inKatex && inKatex !== el) continue;
    const ownText = Array.from(el.childNodes).some((n) => n.nodeType === Node.TEXT_NODE && n.textContent!.trim() !== '');
    const isField = el.matches('input:not([type="range"]):not([type="checkbox"]):not([type="radio"]):not([type="file"]), select, textarea');
    if (!(ownText || isField || el === inKatex)) continue;
    if (!isShown(el)) continue;
    const px = drawnSize(el);
    const inViews = el.closest(VIEW_TEXT) !== null;
    const need = inViews ? viewMinPx : minPx;
    const where = describe(el);
    if (px < smallest.px) smallest = { px, where };
    if (inViews && px < smallestInViews.px) smallestInViews = { px, where };
    if (px < need - 0.01) small.push(`${px.toFixed(1)} px < ${need} px: ${where}`);
    if (el.closest(SCENE_LABELS) || !ownText) continue;
    for (const node of Array.from(el.childNodes)) {
      if (node.nodeType !== Node.TEXT_NODE || node.textContent!.trim() === '') continue;
      const range = document.createRange();
      range.selectNodeContents(node);
      for (const r of Array.from(range.getClientRects())) {
        const { box } = visiblePart(el, r);
        if (area(box) > 1) textBoxes.push({ el, box });
      }
    }
  }

  // ---- controls: cut off, content overflowing, lying on text or on each other ------------
  const controls = Array.from(document.querySelectorAll(CONTROLS)).filter(
    (c) => isShown(c) && !c.closest(SCENE_LABELS) && !c.matches(`input[type="file"], ${OFF_SCREEN}`),
  );
  const controlBoxes: { el: Element; box: Box; content: Box }[] = [];
  for (const control of controls) {
    const rect = control.getBoundingClientRect();
    const { box, clippedBy } = visiblePart(control, rect);
    if (clippedBy) clipped.push(`${describe(control)} is cut off by ${describe(clippedBy)}`);
    if (control.matches('button, [role="tab"], summary') && control.scrollWidth > control.clientWidth + 1) {
      clipped.push(`${describe(control)}: its text does not fit (${control.scrollWidth} px in ${control.clientWidth} px)`);
    }
    if (control instanceof HTMLSelectElement) {
      const need = selectNeeds(control);
      if (need > rect.width + 1) clipped.push(`${describe(control)}: its choice "${control.selectedOptions[0]?.text ?? ''}" does not fit (${Math.ceil(need)} px in ${Math.round(rect.width)} px)`);
    }
    const style = getComputedStyle(control);
    const inset = (side: 'Left' | 'Top' | 'Right' | 'Bottom') =>
      parseFloat(style.getPropertyValue(`padding-${side.toLowerCase()}`)) + parseFloat(style.getPropertyValue(`border-${side.toLowerCase()}-width`));
    const content: Box = { left: rect.left + inset('Left'), top: rect.top + inset('Top'), right: rect.right - inset('Right'), bottom: rect.bottom - inset('Bottom') };
    if (area(box) > 1) controlBoxes.push({ el: control, box, content });
  }
  // Every pair is first asked whether it overlaps at all (most do not), then what the elements are.
  for (const text of textBoxes) {
    for (const control of controlBoxes) {
      const shared = overlap(text.box, control.box);
      if (shared <= 2) continue;
      if (control.el.contains(text.el) || text.el.contains(control.el)) continue;
      // A label wrapping its own field, or text inside a control's own label.
      if (text.el.closest('label')?.contains(control.el)) continue;
      // A unit or mark drawn in a field's own padding (beside its value, not on it).
      const inPadding = shared >= area(text.box) - 1 && overlap(text.box, control.content) <= 2;
      if (inPadding) continue;
      textOnControl.push(`text of ${describe(text.el)} lies on ${describe(control.el)}`);
    }
  }
  for (let i = 0; i < textBoxes.length; i++) {
    for (let j = i + 1; j < textBoxes.length; j++) {
      const a = textBoxes[i]!, b = textBoxes[j]!;
      if (overlap(a.box, b.box) > 2 && a.el !== b.el) textOnText.push(`text of ${describe(a.el)} lies on text of ${describe(b.el)}`);
    }
  }
  for (let i = 0; i < controlBoxes.length; i++) {
    for (let j = i + 1; j < controlBoxes.length; j++) {
      const a = controlBoxes[i]!, b = controlBoxes[j]!;
      if (overlap(a.box, b.box) > 2 && !a.el.contains(b.el) && !b.el.contains(a.el)) controlOnControl.push(`${describe(a.el)} lies on ${describe(b.el)}`);
    }
  }

  // ---- boxes whose content overflows sideways (text cut off, or a row that does not fit) ---
  for (const el of all) {
    const style = getComputedStyle(el);
    if (style.overflowX === 'visible' || el.matches(SCROLLS_SIDEWAYS) || el.matches(MAY_OVERFLOW)) continue;
    if (el.closest('.katex') || !isShown(el)) continue;
    if (el.matches('input, textarea, select')) continue; // typed text scrolls in its field
    if (el.scrollWidth > el.clientWidth + 1) overflowing.push(`${describe(el)}: content ${el.scrollWidth} px wide in ${el.clientWidth} px`);
  }
  if (document.documentElement.scrollWidth > width + 1) {
    overflowing.push(`the page is ${document.documentElement.scrollWidth} px wide in a ${width} px window`);
  }

  return {
    smallest: { px: Math.round(smallest.px * 10) / 10, where: smallest.where },
    smallestInViews: { px: Math.round(smallestInViews.px * 10) / 10, where: smallestInViews.where },
    small, clipped, overflowing, textOnControl, textOnText, controlOnControl,
  };
}
