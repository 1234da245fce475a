// A titled section of the Share panel.
import { el } from '../../dom/el';

export function section(title: string, id: string): HTMLElement {
  const s = el('section', 'share-section');
  s.setAttribute('aria-labelledby', id);
  const h = el('h3', undefined, title);
  h.id = id;
  s.append(h);
  return s;
}

/** Offers `data` as a file download named `name`. */
export function download(name: string, type: string, data: BlobPart): void {
  const url = URL.createObjectURL(new Blob([data], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}
