import { readdirSync } from 'node:fs';
import { resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import katex from 'katex';
import { LESSONS } from '../../../src/lessons/catalogue';
import { questionRandom } from '../../../src/lessons/random';
import { splitInlineMath } from '../../../src/lessons/text';
import type { Block, Lesson } from '../../../src/lessons/types';
import { defaultScene, keyRange } from '../../../src/model/scene';
import { applySceneInput } from '../../../src/model/sceneInput';

/** The lessons folder: one document per lesson (the catalogue is read from it, never listed by hand), and its translations (<id>.<locale>.md). */
const DOCUMENT_FILES = readdirSync(resolve(__dirname, '../../../src/lessons/documents')).filter((name) => /^[a-z0-9-]+\.md$/.test(name));

/** The lecture's slides each lesson follows: in teaching order, the first slide never goes back. */
function firstSlide(lesson: Lesson): number {
  return Number(/(\d+)/.exec(lesson.slides)![1]);
}

function texOf(blocks: readonly Block[]): string[] {
  const tex: string[] = [];
  for (const block of blocks) {
    if (block.kind === 'math') tex.push(block.tex);
    const texts = block.kind === 'p' ? [block.text] : block.kind === 'list' ? block.items : [];
    for (const text of texts) {
      const parts = splitInlineMath(text);
      expect(parts.length % 2, `unbalanced $ in: ${text}`).toBe(1);
      tex.push(...parts.filter((_, i) => i % 2 === 1));
    }
  }
  return tex;
}

const each = LESSONS.map((l) => [l.id, l] as const);

describe('the lesson catalogue', () => {
  it('has every lesson of the documents folder in the lecture\'s order, with unique slug ids and titles', () => {
    expect(LESSONS.map((l) => `${l.id}.md`).sort()).toEqual([...DOCUMENT_FILES].sort());
    expect(new Set(LESSONS.map((l) => l.title)).size).toBe(LESSONS.length);
    const ids = LESSONS.map((l) => l.id);
    expect(new Set(ids).size).toBe(ids.length);
    for (const id of ids) expect(id).toMatch(/^[a-z0-9-]{1,40}$/);
    const slides = LESSONS.map(firstSlide);
    for (let i = 1; i < slides.length; i++) expect(slides[i], LESSONS[i]!.id).toBeGreaterThanOrEqual(slides[i - 1]!);
  });

  it('keeps the header labels short', () => {
    for (const lesson of LESSONS) expect(lesson.short.length).toBeLessThanOrEqual(7);
  });

  it.each(each)('%s: every formula of the text typesets with KaTeX', (_id, lesson) => {
    const tex = texOf(lesson.text);
    expect(tex.length).toBeGreaterThan(0);
    for (const t of tex) expect(() => katex.renderToString(t, { throwOnError: true }), t).not.toThrow();
  });

  it.each(each)('%s: has at least one figure of its own inside the text', (_id, lesson) => {
    expect(lesson.text.some((b) => b.kind === 'figure')).toBe(true);
  });

  it.each(each)('%s: every question\'s formulas typeset too', (_id, lesson) => {
    for (let attempt = 0; attempt < 20; attempt++) {
      for (let round = 0; round < lesson.task.rounds; round++) {
        const challenge = lesson.task.make(questionRandom(attempt, lesson.id), round);
        for (const t of texOf(challenge.question)) expect(() => katex.renderToString(t, { throwOnError: true }), t).not.toThrow();
      }
    }
  });

  it.each(each)('%s: the preset is a valid scene, it opens on step 1, and every step lies on its timeline', (_id, lesson) => {
    const { scene, session } = applySceneInput({ ...lesson.preset, lesson: lesson.id }, defaultScene(), 0);
    expect(session.lesson).toBe(lesson.id);
    expect(lesson.preset.time).toBe(lesson.steps[0]!.time);
    const { start, end } = keyRange(scene);
    expect(lesson.steps.length).toBeGreaterThanOrEqual(2);
    for (const step of lesson.steps) {
      expect(step.time).toBeGreaterThanOrEqual(start);
      expect(step.time).toBeLessThanOrEqual(end);
      expect(step.caption.length).toBeGreaterThan(10);
    }
    // One or two views: large enough to read from the back of a room.
    expect(lesson.views.length).toBeGreaterThan(0);
    expect(lesson.views.length).toBeLessThanOrEqual(2);
  });

  it('names the lecture\'s angles a, b, c, never α, β, γ, except where quoting the slides', () => {
    for (const lesson of LESSONS) {
      for (const block of lesson.text) {
        const texts = block.kind === 'p' ? [block.text] : block.kind === 'list' ? block.items : block.kind === 'math' ? [block.tex] : [];
        for (const text of texts) {
          // SLERP's weights are the lecture's α(u), β(u), not Euler angles; slide quotes name the slide.
          if (/\\(gamma)|γ/.test(text)) expect(text, lesson.id).toMatch(/slide|lecture|α, β, γ|\\alpha, \\beta, \\gamma/);
        }
      }
    }
  });
});
