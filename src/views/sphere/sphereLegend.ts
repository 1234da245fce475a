// The S³ view's DOM: the legend down its left side (what each mark means, in words as well as
// colours) and its toolbar (projection, −q, reset, a Legend button that folds the legend
// away — folded at first on a phone, where it would cover about 40 % of the view — and the
// view's Describe). Pressing a button asks through ViewIntents; the view re-renders from the state.
import type { Scene } from '../../model/scene';
import type { SphereMode, ViewOptions } from '../../model/store';
import { button, el } from '../../dom/el';
import { METHOD_LABELS } from '../../text/methods';
import { LEGEND_TOGGLE } from '../../text/viewText';
import { t } from '../../i18n';
import { cssVar, methodVar } from '../../theme';
import { toolbar } from '../viewKit';

type MarkKind = 'line' | 'faint' | 'dot' | 'ring';

function mark(kind: MarkKind, color = '#ffffff'): HTMLElement {
  const span = el('span', { line: 'legend-mark', faint: 'legend-mark legend-mark-faint', dot: 'legend-dot', ring: 'legend-ring' }[kind]);
  span.style.setProperty('--mark', color);
  span.setAttribute('aria-hidden', 'true');
  return span;
}

function item(kind: MarkKind, color: string | undefined, text: string): HTMLLIElement {
  const li = el('li');
  li.append(mark(kind, color), document.createTextNode(text));
  return li;
}

export interface LegendContent {
  readonly scene: Scene;
  readonly mode: SphereMode;
  readonly antipodes: boolean;
  /** SLERP's arcs are drawn as a thin reference (neither compared method is SLERP). */
  readonly withReference: boolean;
  /** Some key is reached as −K by a path (marked even with the antipodes hidden). */
  readonly reachedAsAntipode: boolean;
}

/** On a screen this narrow (a phone) the legend starts folded: open, it covers about 40 % of the view. */
const FOLDED_BELOW = '(max-width: 699px)';

export interface LegendActions {
  readonly setView: (patch: Partial<ViewOptions>) => void;
  readonly antipodesShown: () => boolean;
  readonly resetView: () => void;
  /** The legend folded or unfolded: the picture may use the space. */
  readonly folded: () => void;
  /** More buttons for the end of the toolbar (Describe). */
  readonly extra: readonly HTMLElement[];
}

export class SphereLegend {
  private readonly list = el('ul', 'view-legend view-legend-left');
  private readonly stereo: HTMLButtonElement;
  private readonly ball: HTMLButtonElement;
  private readonly antipode: HTMLButtonElement;
  private readonly fold: HTMLButtonElement;

  constructor(element: HTMLElement, actions: LegendActions) {
    const { setView, antipodesShown, resetView } = actions;
    this.list.id = 'sphere-legend';
    this.list.hidden = window.matchMedia(FOLDED_BELOW).matches;
    element.append(this.list);
    const bar = toolbar(element, t('sphere.options'));
    this.stereo = button(t('sphere.stereo'), () => setView({ sphereMode: 'stereographic' }), { pressed: true, label: t('sphere.stereoLabel') });
    this.ball = button(t('sphere.ball'), () => setView({ sphereMode: 'ball' }), { pressed: false, label: t('sphere.ballLabel') });
    this.antipode = button(t('sphere.antipodes'), () => setView({ antipodes: !antipodesShown() }), { pressed: false, label: t('sphere.antipodesLabel') });
    this.fold = button(LEGEND_TOGGLE.text, () => this.setFolded(!this.list.hidden, actions.folded), {
      pressed: !this.list.hidden, label: LEGEND_TOGGLE.label,
    });
    this.fold.setAttribute('aria-controls', this.list.id);
    bar.append(this.stereo, this.ball, this.antipode, button(t('view.reset'), resetView, { label: t('sphere.resetLabel') }), this.fold, ...actions.extra);
  }

  /** Folded or not as on a fresh page (window.gimbalLab.reset); true if that changed it. */
  reset(): boolean {
    const folded = window.matchMedia(FOLDED_BELOW).matches;
    if (this.list.hidden === folded) return false;
    this.list.hidden = folded;
    this.fold.setAttribute('aria-pressed', String(!folded));
    return true;
  }

  private setFolded(folded: boolean, done: () => void): void {
    this.list.hidden = folded;
    this.fold.setAttribute('aria-pressed', String(!folded));
    done();
  }

  /** What the legend shows now, so a drag (a new scene every step, the same legend) rebuilds nothing. */
  private shown = '';

  show({ scene, mode, antipodes, withReference, reachedAsAntipode }: LegendContent): void {
    const [m0, m1] = scene.compare;
    const stereographic = mode === 'stereographic';
    const shown = [m0, m1, mode, antipodes, withReference, reachedAsAntipode, scene.keyframes.length].join(' ');
    if (shown === this.shown) return;
    this.shown = shown;
    this.list.replaceChildren(
      item('line', methodVar(m0), t('sphere.legend.path', { method: METHOD_LABELS[m0] })),
      item('line', methodVar(m1), t('sphere.legend.path', { method: METHOD_LABELS[m1] })),
      ...(withReference ? [item('faint', methodVar('slerp'), t('sphere.legend.arcs'))] : []),
      item('dot', undefined, t('sphere.legend.keys', { count: scene.keyframes.length })),
      item('dot', methodVar(m0), t('sphere.legend.now')),
      ...(stereographic
        ? [item('ring', undefined, t('sphere.legend.sphere')), item('dot', cssVar('gl-key'), t('sphere.legend.centre'))]
        : [item('ring', undefined, t('sphere.legend.ball')), item('ring', undefined, t('sphere.legend.rim'))]),
      ...(antipodes ? [item('faint', cssVar('view-line'), stereographic ? t('sphere.legend.faintSame') : t('sphere.legend.faintReflected'))] : []),
      ...(!antipodes && stereographic && reachedAsAntipode ? [item('dot', cssVar('gl-antipode-key'), t('sphere.legend.reached'))] : []),
    );
    this.stereo.setAttribute('aria-pressed', String(stereographic));
    this.ball.setAttribute('aria-pressed', String(!stereographic));
    this.antipode.setAttribute('aria-pressed', String(antipodes));
  }
}
