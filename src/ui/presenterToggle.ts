// The header's Presenter mode button. It is built with the first screen, though presenter mode
// itself (./presenter.ts) comes with the lessons' chunk: a button added then grew the header
// (on a phone it wrapped the header's buttons onto another row) and moved the page below it,
// once, within the first second. The button only asks the store; presenter mode does the rest
// once it is in (a press before then takes effect when it arrives).
import { button } from '../dom/el';
import { t } from '../i18n';
import type { Commands } from '../model/commands';
import type { Store } from '../model/store';

/** Puts the button first among the header's actions (#header-actions) and returns it. */
export function mountPresenterToggle(actions: HTMLElement, store: Store, commands: Commands): HTMLButtonElement {
  const toggle = button(t('header.presenterMode'), () => commands.setView({ presenter: !store.get().view.presenter }), {
    className: 'presenter-toggle', pressed: store.get().view.presenter, title: t('header.presenterModeTitle'),
  });
  toggle.setAttribute('aria-keyshortcuts', 'P');
  store.select((state) => state.view.presenter, (on) => toggle.setAttribute('aria-pressed', String(on)));
  actions.prepend(toggle);
  return toggle;
}
