// @vitest-environment happy-dom
// A refusal stays said: the editor renders in the next frame, so a delete refused before the
// frame that shows the delete before it must not be wiped by that frame (a second Delete pressed
// quickly at two keys said nothing on a loaded machine).
import { describe, expect, it } from 'vitest';
import { mountEditorPanel } from './editorPanel';

const frames = () => new Promise((resolve) => setTimeout(resolve, 100));

describe('the keyframe editor', () => {
  it('keeps a refused delete\'s reason when the frame of the change before it comes after', async () => {
    const { panel, store, commands, unmount } = mountEditorPanel();
    await frames();
    while (store.get().scene.keyframes.length > 3) commands.deleteKeyframe(0);
    commands.select(0);
    await frames();
    const list = panel.querySelector<HTMLElement>('[role="listbox"]')!;
    const press = () => list.dispatchEvent(new KeyboardEvent('keydown', { key: 'Delete', bubbles: true }));
    press();
    press();
    // Both before any frame: the first deleted a key, the second was refused at two keys.
    expect(store.get().scene.keyframes).toHaveLength(2);
    press();
    await frames();
    expect(store.get().scene.keyframes).toHaveLength(2);
    const note = panel.querySelector('.ke-note')!;
    expect(note.textContent).toMatch(/at least 2 keyframes/);
    expect(note.classList.contains('field-error')).toBe(true);
    // A change after the refusal clears it.
    commands.select(1);
    await frames();
    expect(note.textContent).not.toMatch(/keyframes/);
    unmount();
  });
});
