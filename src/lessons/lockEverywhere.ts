// Lesson 4: no order escapes the lock (after lecture slide 15). Every three-angle order has
// poses where it locks; another order only moves the lock elsewhere. The rule says where:
// which body axis lies along which world axis. A table shows, for one body pose, how far
// each of the 24 order/frame pairs is from its lock.
import { EULER_ORDERS, fromEuler, isProperEuler, toEuler, type EulerFrame, type EulerOrder } from '../math';
import { t } from '../i18n';
import { dataTable, el } from '../dom/el';
import { orientationAtPlayhead } from '../model/sampling';
import type { AppState } from '../model/store';
import { fmt, fmtSeconds } from '../text/format';
import { deg, DEGREE, quatText } from './format';
import { figure, type LessonParts, type LessonWidget } from './types';

/** The preset's key 2, locked in intrinsic XYZ (b = 90°). */
export const KEY2_XYZ: readonly [number, number, number] = [30, 90, 0];
/** How far key 2's middle angle is from the ZYX lock (±90°), in degrees: computed, not written. */
export const KEY2_ZYX_GAP = 90 - Math.abs(deg(toEuler(fromEuler(KEY2_XYZ.map((d) => d * DEGREE) as [number, number, number], 'XYZ'), 'ZYX').angles[1]));

/** Distance (degrees) of the middle angle from the order's singular value(s). */
export function distanceFromLock(order: EulerOrder, middleDeg: number): number {
  return isProperEuler(order) ? Math.min(Math.abs(middleDeg), Math.abs(180 - middleDeg)) : 90 - Math.abs(middleDeg);
}

function lockTable(): LessonWidget {
  const table = dataTable('', [t('figure.lockTable.order'), t('figure.lockTable.intrinsic'), t('figure.lockTable.extrinsic')]);
  const element = el('figure', 'lesson-figure');
  element.append(table.element);
  let shown = '';
  return {
    element,
    update(state: AppState) {
      const q = orientationAtPlayhead(state.scene, 'slerp', state.time);
      const signature = quatText(q, 4);
      if (signature === shown) return;
      shown = signature;
      table.setCaption(t('figure.lockTable.caption', { time: fmtSeconds(state.time) }));
      const cell = (order: EulerOrder, frame: EulerFrame) => {
        const distance = distanceFromLock(order, deg(toEuler(q, order, frame).angles[1]));
        return distance < 0.05 ? t('figure.lockTable.locked') : `${fmt(distance, 1)}°`;
      };
      table.setRows(EULER_ORDERS.map((order) => [order, cell(order, 'intrinsic'), cell(order, 'extrinsic')]));
    },
  };
}

/** What documents/lock-everywhere.md places by name: its figures (with what each holds back) and its question maker. */
export const lockEverywhereParts: LessonParts = {
  figures: {
    'lock-table': figure(lockTable, ['lock-combination']),
  },
};
