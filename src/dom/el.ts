// Small DOM builders shared by the panels, the lessons and the views' overlays. Text is
// always set with textContent: nothing built here parses HTML.

/** An element with an optional class and text. */
export function el<K extends keyof HTMLElementTagNameMap>(tag: K, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (className) node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

export interface ButtonOptions {
  readonly className?: string;
  /** The accessible name, when the visible text is short or symbolic. */
  readonly label?: string;
  /** A toggle button's state (aria-pressed). */
  readonly pressed?: boolean;
  readonly title?: string;
}

/** A plain button (type="button", so it never submits a form). */
export function button(text: string, onClick?: (event: MouseEvent) => void, options: ButtonOptions = {}): HTMLButtonElement {
  const b = el('button', options.className, text);
  b.type = 'button';
  if (options.label !== undefined) b.setAttribute('aria-label', options.label);
  if (options.pressed !== undefined) b.setAttribute('aria-pressed', String(options.pressed));
  if (options.title !== undefined) b.title = options.title;
  if (onClick) b.addEventListener('click', onClick);
  return b;
}

/** Sets textContent only when it changed (keeps live regions quiet and layout untouched). */
export function setText(element: Element, text: string): void {
  if (element.textContent !== text) element.textContent = text;
}

/** Sets an attribute only when it changed (a drag redraws every frame; an unchanged write still invalidates style). */
export function setAttr(element: Element, name: string, value: string): void {
  if (element.getAttribute(name) !== value) element.setAttribute(name, value);
}

/** The inline style values setStyle wrote last, as given (the browser reads them back in its own spelling). */
const styled = new WeakMap<HTMLElement, Map<string, string>>();

/** Sets one inline style property only when it differs from what setStyle wrote there last. */
export function setStyle(element: HTMLElement, property: string, value: string): void {
  let written = styled.get(element);
  if (!written) styled.set(element, (written = new Map()));
  if (written.get(property) === value) return;
  written.set(property, value);
  element.style.setProperty(property, value);
}

const SVG_NS = 'http://www.w3.org/2000/svg';

/** An SVG element with attributes. */
export function svg<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Record<string, string | number> = {}): SVGElementTagNameMap[K] {
  const node = document.createElementNS(SVG_NS, tag);
  for (const [name, value] of Object.entries(attrs)) node.setAttribute(name, String(value));
  return node;
}

export interface DataTable {
  readonly element: HTMLTableElement;
  /** Replaces the body: each row starts with its header cell (scope="row"); a one-cell row is a note across the table. */
  setRows(rows: readonly (readonly string[])[]): void;
  setCaption(text: string): void;
}

/** A table with a caption, column headers (scope="col") and an empty body. */
export function tableShell(caption: string, columns: readonly string[], className: string) {
  const element = el('table', className);
  const captionElement = el('caption', undefined, caption);
  const head = el('tr');
  for (const text of columns) {
    const th = el('th', undefined, text);
    th.scope = 'col';
    head.append(th);
  }
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  element.append(captionElement, thead, body);
  return { element, captionElement, body };
}

/** A table with a caption and column headers; rows are replaced as a whole. */
export function dataTable(caption: string, columns: readonly string[], className = 'lesson-table'): DataTable {
  const { element, captionElement, body } = tableShell(caption, columns, className);
  return {
    element,
    setCaption: (text) => setText(captionElement, text),
    setRows(rows) {
      body.replaceChildren(
        ...rows.map(([first = '', ...rest]) => {
          const row = el('tr');
          if (rest.length === 0) {
            const note = el('td', undefined, first);
            note.colSpan = columns.length;
            row.append(note);
            return row;
          }
          const th = el('th', undefined, first);
          th.scope = 'row';
          row.append(th, ...rest.map((text) => el('td', undefined, text)));
          return row;
        }),
      );
    },
  };
}
