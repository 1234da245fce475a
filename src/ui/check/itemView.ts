// One item of the concept check while it is being taken: the prompt as the legend of a radio
// group (so the group and each option have accessible names), its picture or code, and the
// options in this attempt's shuffled order. Nothing here says which option is right: the
// elements carry option ids only, and no verdict is shown until the check is finished.
import { t } from '../../i18n';
import { el } from '../../dom/el';
import type { CheckItem, CheckOption } from '../../check/items';
import { drawPicture } from './pictures';

let groupCounter = 0;

export interface ItemView {
  readonly element: HTMLElement;
  /** Moves focus to the item (its heading), for keyboard users after Next/Previous. */
  focus(): void;
}

/** The radio buttons: arrow keys move between them (native radio-group behaviour). */
function optionList(options: readonly CheckOption[], chosen: string | null, name: string, onChoose: (id: string) => void): HTMLElement {
  const list = el('div', 'check-options');
  for (const option of options) {
    const label = el('label', 'check-option');
    const input = el('input');
    input.type = 'radio';
    input.name = name;
    input.value = option.id;
    input.checked = option.id === chosen;
    input.addEventListener('change', () => {
      if (input.checked) onChoose(option.id);
    });
    label.append(input, el('span', 'check-option-text', option.text));
    list.append(label);
  }
  return list;
}

export function itemView(
  item: CheckItem, position: { index: number; total: number }, options: readonly CheckOption[], chosen: string | null,
  onChoose: (id: string) => void,
): ItemView {
  const element = el('div', 'check-item');
  const heading = el('h3', 'check-item-heading', t('checkItem.heading', { n: position.index + 1, total: position.total }));
  heading.tabIndex = -1;
  const fieldset = el('fieldset', 'check-fieldset');
  const legend = el('legend', 'check-prompt', item.prompt);
  fieldset.append(legend);
  if (item.picture) fieldset.append(drawPicture(item.picture));
  if (item.code) fieldset.append(el('pre', 'check-code', item.code));
  fieldset.append(optionList(options, chosen, `check-item-${++groupCounter}`, onChoose));
  element.append(heading, fieldset);
  return { element, focus: () => heading.focus() };
}
