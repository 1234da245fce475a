// @vitest-environment happy-dom
// Panels built on first show can be taken down (window.gimbalLab.reset): their elements go and
// they stop following the store, so a shared page does not pile up panels that still listen.
import { describe, expect, it } from 'vitest';
import { initialState } from '../../../src/model/store';
import { mountEditorPanel } from './editorPanel';

describe('the keyframe editor', () => {
  it('is taken down by the function its mount returns, and stops following the store', () => {
    const { panel, store, commands, unmount } = mountEditorPanel();
    const list = panel.querySelector('[role="listbox"]')!;
    expect(list.querySelectorAll('[role="option"]').length).toBe(store.get().scene.keyframes.length);
    unmount();
    expect(panel.childElementCount).toBe(0);
    // A change after it is gone reaches no detached editor (one still subscribed would list the new key, then the reset three).
    commands.addKeyframe(1);
    const before = list.innerHTML;
    store.reset(initialState());
    expect(list.innerHTML).toBe(before);
  });
});
