// Figure widgets the lessons share.
import { dataTable, el } from '../dom/el';
import type { Scene } from '../model/scene';
import type { AppState } from '../model/store';
import type { LessonWidget } from './types';

/** A figure holding a table whose rows are worked out from the scene, again whenever it changes. */
export function sceneTable(caption: string, columns: readonly string[], rows: (scene: Scene) => readonly (readonly string[])[]): LessonWidget {
  const table = dataTable(caption, columns);
  const element = el('figure', 'lesson-figure');
  element.append(table.element);
  let shown: Scene | null = null;
  return {
    element,
    update(state: AppState) {
      if (state.scene === shown) return;
      shown = state.scene;
      table.setRows(rows(state.scene));
    },
  };
}
