// Accessible tabs (WAI-ARIA tabs pattern): arrow keys move between tabs, Home/End jump,
// the active tab alone is in the tab order, each panel is labelled by its tab.
export interface TabSpec {
  readonly id: string;
  readonly label: string;
}

/** Takes down what a mount built (its elements, subscriptions and observers). */
export type Unmount = () => void;

export interface Tabs {
  readonly panels: Readonly<Record<string, HTMLElement>>;
  select(id: string): void;
  /** The id of the tab on show. */
  current(): string;
  /**
   * Builds a panel's content when it is first shown (at once if it is showing): what is not
   * on screen costs nothing at start-up. A mount that returns an Unmount is taken down by
   * reset() and built again when its panel is next shown.
   */
  whenShown(id: string, mount: (panel: HTMLElement) => void | Unmount): void;
  /** Back to a fresh page's panels (window.gimbalLab.reset): the first tab, each panel built anew when shown. */
  reset(): void;
  readonly element: HTMLElement;
}

type Mount = (panel: HTMLElement) => void | Unmount;

/** Panels built on first show; those whose mount returned an Unmount are taken down by reset() and wait to be shown again. */
class LazyMounts {
  private readonly pending = new Map<string, Mount>();
  private readonly mounted = new Map<string, { mount: Mount; unmount: Unmount }>();

  /** Registers `mount` for panel `id`; builds it at once into `showing` (the panel, when it is on screen). */
  add(id: string, mount: Mount, showing: HTMLElement | null): void {
    if (showing) this.run(id, mount, showing);
    else this.pending.set(id, mount);
  }

  shown(id: string, panel: HTMLElement): void {
    const mount = this.pending.get(id);
    if (!mount) return;
    this.pending.delete(id);
    this.run(id, mount, panel);
  }

  reset(): void {
    for (const [id, { mount, unmount }] of this.mounted) {
      unmount();
      this.pending.set(id, mount);
    }
    this.mounted.clear();
  }

  private run(id: string, mount: Mount, panel: HTMLElement): void {
    const unmount = mount(panel);
    if (unmount) this.mounted.set(id, { mount, unmount });
  }
}

export function mountTabs(container: HTMLElement, specs: readonly TabSpec[], label: string): Tabs {
  const list = document.createElement('div');
  list.className = 'tab-list';
  list.setAttribute('role', 'tablist');
  list.setAttribute('aria-label', label);
  const panels: Record<string, HTMLElement> = {};
  const buttons: HTMLButtonElement[] = [];
  const lazy = new LazyMounts();
  let selected = '';

  for (const spec of specs) {
    const tab = document.createElement('button');
    tab.type = 'button';
    tab.className = 'tab';
    tab.id = `tab-${spec.id}`;
    tab.textContent = spec.label;
    tab.setAttribute('role', 'tab');
    tab.setAttribute('aria-controls', `panel-${spec.id}`);
    tab.dataset.tab = spec.id;
    tab.addEventListener('click', () => select(spec.id));
    list.append(tab);
    buttons.push(tab);

    const panel = document.createElement('div');
    panel.className = 'tab-panel';
    panel.id = `panel-${spec.id}`;
    panel.setAttribute('role', 'tabpanel');
    panel.setAttribute('aria-labelledby', tab.id);
    panel.tabIndex = 0;
    panels[spec.id] = panel;
  }

  list.addEventListener('keydown', (event) => {
    const index = buttons.findIndex((b) => b === document.activeElement);
    if (index < 0) return;
    let next = index;
    if (event.key === 'ArrowRight' || event.key === 'ArrowDown') next = (index + 1) % buttons.length;
    else if (event.key === 'ArrowLeft' || event.key === 'ArrowUp') next = (index - 1 + buttons.length) % buttons.length;
    else if (event.key === 'Home') next = 0;
    else if (event.key === 'End') next = buttons.length - 1;
    else return;
    event.preventDefault();
    const id = buttons[next]!.dataset.tab!;
    select(id);
    buttons[next]!.focus();
  });

  function select(id: string): void {
    selected = id;
    lazy.shown(id, panels[id]!);
    for (const button of buttons) {
      const on = button.dataset.tab === id;
      button.setAttribute('aria-selected', String(on));
      button.tabIndex = on ? 0 : -1;
      panels[button.dataset.tab!]!.hidden = !on;
    }
  }

  container.append(list, ...Object.values(panels));
  select(specs[0]!.id);
  const whenShown = (id: string, mount: Mount) => lazy.add(id, mount, id === selected ? panels[id]! : null);
  const reset = () => {
    lazy.reset();
    for (const panel of Object.values(panels)) panel.scrollTop = 0;
    select(specs[0]!.id);
  };
  return { panels, select, current: () => selected, whenShown, reset, element: list };
}
