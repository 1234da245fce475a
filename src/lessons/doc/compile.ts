// A checked lesson document made into the Lesson the lesson panel, the session and the
// presenter use (src/lessons/types.ts): references to other lessons get their computed
// numbers, figures come from the registry with what they hold back, and the task is the
// registered question maker or the template's.
import type { WithheldFact } from '../../model/lessonSession';
import type { Block, Lesson, Preset } from '../types';
import type { LessonDocument } from './document';
import { resolveRefs } from './markdown';
import type { Registry } from './registry';
import { presetKeys } from './schema';
import { kindsMaker, templateBase, templateMaker } from './template';
import { t } from '../../i18n';

/** What a reference to another lesson reads: its number (rank in the catalogue) and title. */
export type LessonRef = (id: string) => { readonly number: number; readonly title: string } | undefined;

/**
 * "[](lesson:id)" reads "lesson 7: Title" (in the page's language); a label of its own has # for the number. A lesson
 * outside the catalogue (number 0: opened from a file or a link) is named by its title alone.
 */
export function refText(ref: LessonRef): (id: string, label: string) => string {
  return (id, label) => {
    const found = ref(id);
    if (!found) return label === '' ? `lesson ${id}` : label.replace(/#/g, '?');
    if (found.number === 0) return label === '' ? `“${found.title}”` : label.replace(/lesson #|#/g, `“${found.title}”`);
    if (label === '') return t('lesson.ref', { n: found.number, title: found.title });
    return label.replace(/#/g, String(found.number));
  };
}

export function presetOf(document: LessonDocument): Preset {
  const p = document.preset;
  return {
    order: p.order!,
    frame: p.frame!,
    keyframes: p.keyframes!,
    compare: p.compare!,
    slerpPath: p.slerpPath ?? 'shortest',
    time: p.time ?? 0,
  };
}

export function compileLessonDocument(document: LessonDocument, registry: Registry, ref: LessonRef): Lesson {
  const name = refText(ref);
  const text: Block[] = document.text.map((b): Block => {
    switch (b.kind) {
      case 'p':
        return { kind: 'p', text: resolveRefs(b.text, name) };
      case 'list':
        return { kind: 'list', items: b.items.map((item) => resolveRefs(item, name)) };
      case 'math':
        return b;
      case 'figure': {
        const spec = registry.figures.get(b.name);
        if (!spec) throw new RangeError(`there is no figure called ${b.name}`);
        const extra = (b.params.holds ?? '').split(',').filter((h) => h !== '') as WithheldFact[];
        const holds = [...new Set([...spec.holds(b.params), ...extra])];
        return { kind: 'figure', make: (context) => spec.make(context, b.params), holds };
      }
    }
  });
  const preset = presetOf(document);
  const { task } = document;
  let make: Lesson['task']['make'];
  const base = templateBase(presetKeys(document.preset));
  if (task.template) make = templateMaker(task.template, base);
  else if (task.kinds) make = kindsMaker(task.kinds, base);
  else {
    const maker = registry.makers.get(task.generator!);
    if (!maker) throw new RangeError(`there is no question maker called ${task.generator}`);
    make = (random, round) => maker(random, round, preset);
  }
  return {
    id: document.id,
    title: document.title,
    short: document.short,
    slides: document.slides,
    text,
    preset,
    views: document.views,
    steps: document.steps.map((s) => ({ ...s })),
    task: { prompt: task.prompt, withhold: task.withhold, rounds: task.rounds, make },
    ...(document.view ? { view: document.view } : {}),
  };
}
