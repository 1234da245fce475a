// The link to the scene: "Copy link" in the header, and the Share panel's Link box, which
// always shows the current link (the URL hash holds the whole scene, src/model/urlState.ts).
// Also the notice shown when a link cannot be opened.
import { button, el } from '../../dom/el';
import type { Commands } from '../../model/commands';
import type { AppState, Store } from '../../model/store';
import { getLocale, t } from '../../i18n';
import { stateHash } from '../../model/urlState';
import { section } from './section';

/** While playing, the Link box follows the playhead at most this often. */
const LINK_REFRESH_MS = 250;

export class LinkSection {
  readonly element = section(t('share.linkTitle'), 'share-link-title');
  private readonly field = el('input', 'share-link');
  private readonly notice = el('div', 'link-notice');
  private readonly noticeText = el('p');
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(
    private readonly store: Store,
    private readonly commands: Commands,
    actions: HTMLElement,
    app: HTMLElement,
    private readonly showPanel: () => void,
  ) {
    const copy = button(t('share.copy'), () => void this.copy(), { title: t('share.copyTitle') });
    actions.append(copy);
    const help = el('p', 'share-help', t('share.linkHelp'));
    const label = el('label', 'share-label', t('share.link'));
    this.field.type = 'text';
    this.field.readOnly = true;
    this.field.id = 'share-link-field';
    label.htmlFor = this.field.id;
    this.element.append(help, label, this.field);
    this.field.value = this.link();
    store.subscribe((state, previous) => this.follow(state, previous));
    this.buildNotice(app);
  }

  private link(): string {
    return `${location.href.split('#')[0]}#${stateHash(this.store.get(), getLocale())}`;
  }

  /** Keeps the Link box on the current scene and playhead (throttled while they change quickly). */
  private follow(state: AppState, previous: AppState): void {
    if (state.scene === previous.scene && state.time === previous.time && state.session.lesson === previous.session.lesson && state.session.linkSeed === previous.session.linkSeed) return;
    if (this.timer !== null) return;
    this.timer = setTimeout(() => {
      this.timer = null;
      this.field.value = this.link();
    }, state.playing ? LINK_REFRESH_MS : 0);
  }

  private async copy(): Promise<void> {
    const link = this.link();
    this.field.value = link;
    try {
      await navigator.clipboard.writeText(link);
      this.commands.notify(t('share.copied'));
    } catch {
      // No clipboard (permission, old browser): show the link selected, ready for Ctrl+C.
      this.showPanel();
      this.field.focus();
      this.field.select();
      this.commands.notify(t('share.copyRefused'));
    }
  }

  private buildNotice(app: HTMLElement): void {
    this.notice.setAttribute('role', 'alert');
    this.notice.hidden = true;
    this.notice.append(this.noticeText, button(t('share.dismiss'), () => (this.notice.hidden = true)));
    app.append(this.notice);
  }

  /** Back to a fresh page's: the notice hidden, the field on the current link (window.gimbalLab.reset). */
  reset(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
    this.notice.hidden = true;
    this.noticeText.textContent = '';
    this.field.value = this.link();
  }

  /** A link that could not be opened, in plain words, until dismissed. */
  showNotice(message: string): void {
    this.noticeText.textContent = message;
    this.notice.hidden = false;
  }
}
