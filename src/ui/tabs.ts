// Accessible tabs (WAI-ARIA tabs pattern): arrow keys move between tabs, Home/End jump,
// the active tab alone is in the tab order, each panel is labelled by its tab.
export interface TabSpec {
  readonly id: string;
  readonly label: string;
}

export interface Tabs {
  readonly panels: Readonly<Record<string, HTMLElement>>;
  select(id: string): void;
  /** The id of the tab on show. */
  current(): string;
  /**
   * Builds a panel's content when it is first shown (at once if it is showing): what is not
   * on screen costs nothing at start-up.
   */
  whenShown(id: string, mount: (panel: HTMLElement) => void): void;
  readonly element: HTMLElement;
}

export function mountTabs(container: HTMLElement, specs: readonly TabSpec[], label: string): Tabs {
  const list = document.createElement('div');
  list.className = 'tab-list';
  list.setAttribute('role', 'tablist');
  list.setAttribute('aria-label', label);
  const panels: Record<string, HTMLElement> = {};
  const buttons: HTMLButtonElement[] = [];
  const pending = new Map<string, (panel: HTMLElement) => void>();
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
    const mount = pending.get(id);
    if (mount) {
      pending.delete(id);
      mount(panels[id]!);
    }
    for (const button of buttons) {
      const on = button.dataset.tab === id;
      button.setAttribute('aria-selected', String(on));
      button.tabIndex = on ? 0 : -1;
      panels[button.dataset.tab!]!.hidden = !on;
    }
  }

  container.append(list, ...Object.values(panels));
  select(specs[0]!.id);
  const whenShown = (id: string, mount: (panel: HTMLElement) => void) => {
    if (id === selected) mount(panels[id]!);
    else pending.set(id, mount);
  };
  return { panels, select, current: () => selected, whenShown, element: list };
}
