// The words a view shows on a touch screen where the page scrolls (views/touchGestures.ts):
// one finger scrolls the page, two fingers turn what the view lets a student turn.
export const TWO_FINGER_HINT = {
  camera: 'Two fingers turn the view',
  rig: 'Two fingers turn a ring or the view',
} as const;
