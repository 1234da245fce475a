// A keyframe editor mounted in a fresh document's panel, with its store and commands (happy-dom tests).
import { createCommands } from '../../../src/model/commands';
import { initialState, Store } from '../../../src/model/store';
import { mountKeyframeEditor } from '../../../src/ui/keyframeEditor';

export function mountEditorPanel() {
  document.body.replaceChildren();
  const panel = document.createElement('div');
  document.body.append(panel);
  const store = new Store(initialState());
  const commands = createCommands(store);
  const unmount = mountKeyframeEditor(panel, store, commands);
  return { panel, store, commands, unmount };
}
