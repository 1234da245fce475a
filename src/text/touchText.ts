// The words a view shows on a touch screen where the page scrolls (views/touchGestures.ts):
// one finger scrolls the page, two fingers turn what the view lets a student turn.
import { t } from '../i18n';

export const TWO_FINGER_HINT = {
  get camera() {
    return t('touch.camera');
  },
  get rig() {
    return t('touch.rig');
  },
};
