// Undo and redo: two header buttons whose titles name the step, and the usual shortcuts
// (Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y; Cmd on a Mac). Inside a text field the browser's own undo
// applies instead, so typing is never undone by the scene's history.
import type { Commands } from '../model/commands';
import type { Store } from '../model/store';
import { setAttr } from '../dom/el';
import { t } from '../i18n';
import { isTextEntry } from './keyboard';
import './undoRedo.css';

export function mountUndoRedo(container: HTMLElement, store: Store, commands: Commands): void {
  const group = document.createElement('div');
  group.className = 'undo-redo';
  group.setAttribute('role', 'group');
  group.setAttribute('aria-label', t('history.group'));

  const undo = makeButton(t('history.undo'), '↶');
  const redo = makeButton(t('history.redo'), '↷');
  undo.addEventListener('click', () => commands.undo());
  redo.addEventListener('click', () => commands.redo());
  group.append(undo, redo);
  container.append(group);

  const render = () => {
    const undoLabel = store.undoLabel();
    const redoLabel = store.redoLabel();
    setEnabled(undo, store.canUndo(), undoLabel ? t('history.undoTitle', { label: undoLabel }) : t('history.nothingToUndo'));
    setEnabled(redo, store.canRedo(), redoLabel ? t('history.redoTitle', { label: redoLabel }) : t('history.nothingToRedo'));
  };
  store.subscribe((state, previous) => {
    if (state.scene !== previous.scene) render();
  });
  render();

  document.addEventListener('keydown', (event) => {
    if (event.defaultPrevented || event.altKey || !(event.ctrlKey || event.metaKey)) return;
    if (isTextEntry(event.target)) return;
    const key = event.key.toLowerCase();
    const isUndo = key === 'z' && !event.shiftKey;
    const isRedo = (key === 'z' && event.shiftKey) || (key === 'y' && !event.shiftKey);
    if (!isUndo && !isRedo) return;
    event.preventDefault();
    if (isUndo) commands.undo();
    else commands.redo();
  });
}

function makeButton(label: string, icon: string): HTMLButtonElement {
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'undo-redo-button';
  const mark = document.createElement('span');
  mark.setAttribute('aria-hidden', 'true');
  mark.textContent = icon;
  // The word is hidden on narrower screens (undoRedo.css) but stays the accessible name.
  const word = document.createElement('span');
  word.className = 'undo-redo-word';
  word.textContent = ` ${label}`;
  button.append(mark, word);
  return button;
}

/** aria-disabled rather than disabled: the button stays focusable and its title readable. */
function setEnabled(button: HTMLButtonElement, enabled: boolean, title: string): void {
  // Written only when changed: a drag changes the scene (and renders these) every step.
  setAttr(button, 'aria-disabled', String(!enabled));
  setAttr(button, 'title', title);
}
