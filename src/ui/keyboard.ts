// Which element a keystroke belongs to, so that page-wide shortcuts (Space, arrows, Home/End,
// Ctrl+Z) never steal a key from a control that already has a meaning for it.

/** A field the user types into: the browser's own editing keys (and its undo) apply there. */
export function isTextEntry(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  if (target.isContentEditable) return true;
  if (target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement) return true;
  if (target instanceof HTMLInputElement) {
    return !['range', 'checkbox', 'radio', 'button', 'submit', 'reset', 'color', 'file'].includes(target.type);
  }
  return false;
}

/** Controls that Space activates natively (pressing it there must not also toggle playback). */
const SPACE_OWNERS =
  'button, a[href], summary, input:not([type="range"]), select, textarea, [role="button"], [role="tab"], [role="option"], ' +
  '[role="listbox"], [role="checkbox"], [role="radio"], [role="switch"], [role="menuitem"]';

/** Composite widgets that use the arrow keys and Home/End themselves. */
const ARROW_OWNERS =
  'input, select, textarea, [role="tablist"], [role="listbox"], [role="radiogroup"], [role="slider"], ' +
  '[role="menu"], [role="grid"], [role="tree"], [contenteditable="true"]';

/** True when a page-wide shortcut for `event.key` may act: nothing focused owns that key. */
/**
 * True where PageUp/PageDown do something of their own (a multi-line text, a list box, an
 * editable region): a single-line field or a radio button leaves them to a presentation clicker.
 */
export function ownsPageKeys(target: EventTarget | null): boolean {
  if (!(target instanceof HTMLElement)) return false;
  return target.isContentEditable || target instanceof HTMLTextAreaElement || target instanceof HTMLSelectElement;
}

export function isFreeForShortcut(event: KeyboardEvent): boolean {
  if (event.defaultPrevented || event.altKey || event.ctrlKey || event.metaKey) return false;
  const target = event.target instanceof Element ? event.target : null;
  if (!target) return true;
  if (isTextEntry(target)) return false;
  if (event.key === ' ') return target.closest(SPACE_OWNERS) === null;
  return target.closest(ARROW_OWNERS) === null;
}
