// The timeline bar: play/pause, step key to key, the scrubber over the key range with a
// marker per key, the time readout, loop and speed, and the pair of compared methods.
// Keyboard, page-wide (unless a control owns the key): Space play/pause, ←/→ step (Shift:
// bigger), Home/End first/last key. PageUp/PageDown are left to presenter mode.
import type { Method } from '../math';
import type { Commands } from '../model/commands';
import { keyRange, METHODS, type SlerpPath } from '../model/scene';
import { METHOD_LABELS } from '../text/methods';
import type { AppState, Store } from '../model/store';
import { isFreeForShortcut } from './keyboard';
import { el, setAttr, setText } from '../dom/el';
import { fmtSeconds } from '../text/format';
import { t } from '../i18n';
import './timeline.css';

/** ←/→ move the playhead by this fraction of the key range: 30 presses cross it. */
const STEP_FRACTION = 1 / 30;
/** Shift+←/→ move by this fraction: 6 presses cross the range. */
const BIG_STEP_FRACTION = 1 / 6;
/** The playhead counts as "on" a key within this many seconds (float noise of seeks). */
const ON_KEY_S = 1e-9;
/** Key labels on the scrubber are shown only when markers are at least this far apart, in label type sizes ("K10" and a gap). */
const MIN_LABEL_SPACING_EM = 2.6;
/** The label type size (px) when the stylesheet's --text-xs cannot be read. */
const FALLBACK_LABEL_PX = 13;

const SPEEDS: readonly number[] = [0.25, 0.5, 1, 2, 4];

const PATH_LABELS: Readonly<Record<SlerpPath, string>> = {
  get shortest() {
    return t('timeline.path.shortest');
  },
  get direct() {
    return t('timeline.path.direct');
  },
};

function formatSpeed(speed: number): string {
  return t('timeline.speedValue', { speed });
}

/** Where the playhead goes for ←/→ (a fraction of the range) or to the previous/next key. */
function keyIndexFrom(times: readonly number[], time: number, direction: -1 | 1): number {
  if (direction < 0) {
    let index = 0;
    times.forEach((at, i) => {
      if (at < time - ON_KEY_S) index = i;
    });
    return index;
  }
  const index = times.findIndex((at) => at > time + ON_KEY_S);
  return index < 0 ? times.length - 1 : index;
}

class Timeline {
  private readonly play = el('button', 'tl-button tl-play');
  private readonly playIcon = el('span', 'tl-icon');
  private readonly playLabel = el('span', 'tl-play-label');
  private readonly scrub = el('div', 'tl-scrub');
  private readonly markers = el('div', 'tl-markers');
  /** The scrubber's width and the labels' size in px, as last laid out (0 until then: every key labelled). */
  private scrubWidth = 0;
  private labelPx = 0;
  /** The key times the markers were last made for. */
  private markerTimes = '';
  private readonly range = el('input', 'tl-range');
  private readonly now = el('span', 'tl-now');
  private readonly end = el('span', 'tl-end');
  private readonly loop = el('button', 'tl-button tl-loop');
  private readonly speed = select(t('timeline.speed'), SPEEDS.map((s) => [String(s), formatSpeed(s)]));
  private readonly first = select(t('timeline.firstMethod'), METHODS.map((m) => [m, METHOD_LABELS[m]]));
  private readonly second = select(t('timeline.secondMethod'), METHODS.map((m) => [m, METHOD_LABELS[m]]));
  private readonly path = select(t('timeline.path'), (['shortest', 'direct'] as const).map((p) => [p, PATH_LABELS[p]]));

  constructor(container: HTMLElement, private readonly store: Store, private readonly commands: Commands) {
    container.classList.add('tl');
    container.append(this.transport(), this.scrubber(), this.readout(), this.playback(), this.methods());
    document.addEventListener('keydown', (event) => {
      if (!['ArrowLeft', 'ArrowRight', 'Home', 'End', ' '].includes(event.key)) return;
      if (!isFreeForShortcut(event)) return;
      if (this.handleKey(event.key, event.shiftKey)) event.preventDefault();
    });
    store.subscribe((state, previous) => this.render(state, previous));
    this.render(store.get(), null);
    // Label density depends on the scrubber's width and the type scale, read here, when the
    // layout is fresh anyway (the observer runs once at start and on each resize), never on a
    // scene change, where reading it would force a layout in the middle of a drag.
    new ResizeObserver(() => {
      this.scrubWidth = this.scrub.clientWidth;
      // The labels grow with the type scale (styles.css; a registered length, so it reads in px).
      this.labelPx = parseFloat(getComputedStyle(this.markers).getPropertyValue('--text-xs')) || FALLBACK_LABEL_PX;
      this.renderMarkers(store.get());
    }).observe(this.scrub);
  }

  /** Play/pause, previous key, next key. */
  private transport(): HTMLElement {
    this.play.type = 'button';
    this.play.id = 'tl-play';
    // The page's first skip link (index.html) leads here: focus moves, the address bar (the scene) stays.
    document.getElementById('skip-to-playback')?.addEventListener('click', (event) => {
      event.preventDefault();
      this.play.focus();
    });
    this.playIcon.setAttribute('aria-hidden', 'true');
    this.play.append(this.playIcon, this.playLabel);
    const prev = iconButton(ICONS.prev, t('timeline.previousKey'));
    const next = iconButton(ICONS.next, t('timeline.nextKey'));
    this.play.addEventListener('click', () => this.togglePlay());
    prev.addEventListener('click', () => this.stepKey(-1));
    next.addEventListener('click', () => this.stepKey(1));
    const transport = el('div', 'tl-transport');
    transport.append(this.play, prev, next);
    return transport;
  }

  /** The scrubber, with key markers above its track. */
  private scrubber(): HTMLElement {
    const range = this.range;
    range.type = 'range';
    range.step = 'any';
    range.setAttribute('aria-label', t('timeline.playhead'));
    range.addEventListener('input', () => this.commands.seek(Number(range.value)));
    range.addEventListener('keydown', (event) => {
      if (event.altKey || event.ctrlKey || event.metaKey) return;
      // Up/Down behave as Right/Left, as on any slider; PageUp/PageDown stay native.
      const key = event.key === 'ArrowUp' ? 'ArrowRight' : event.key === 'ArrowDown' ? 'ArrowLeft' : event.key;
      if (key === ' ') return; // the page-wide listener toggles playback
      if (this.handleKey(key, event.shiftKey)) event.preventDefault();
    });
    this.markers.addEventListener('click', (event) => {
      const marker = (event.target as Element).closest<HTMLElement>('.tl-marker');
      if (marker?.dataset.index !== undefined) this.goToKey(Number(marker.dataset.index));
    });
    this.scrub.append(this.markers, range);
    return this.scrub;
  }

  private readout(): HTMLElement {
    const readout = el('div', 'tl-time');
    readout.append(this.now, this.end);
    readout.setAttribute('aria-hidden', 'true');
    return readout;
  }

  private playback(): HTMLElement {
    this.loop.type = 'button';
    const loopIcon = el('span', 'tl-icon', '⟲');
    loopIcon.setAttribute('aria-hidden', 'true');
    this.loop.append(loopIcon, ` ${t('timeline.loop')}`);
    this.loop.addEventListener('click', () => this.commands.setLoop(!this.store.get().loop));
    this.speed.select.classList.add('tl-speed');
    this.speed.select.addEventListener('change', () => this.commands.setSpeed(Number(this.speed.select.value)));
    const playback = el('div', 'tl-playback');
    playback.append(this.loop, this.speed.label);
    return playback;
  }

  private methods(): HTMLElement {
    const { first, second, path, commands, store } = this;
    path.label.classList.add('tl-path');
    path.select.title = t('timeline.path.title');
    first.select.addEventListener('change', () => commands.setCompare(first.select.value as Method, store.get().scene.compare[1]));
    second.select.addEventListener('change', () => commands.setCompare(store.get().scene.compare[0], second.select.value as Method));
    path.select.addEventListener('change', () => commands.setSlerpPath(path.select.value as SlerpPath));
    const versus = el('span', 'tl-vs', t('timeline.versus'));
    versus.setAttribute('aria-hidden', 'true');
    const methods = el('div', 'tl-methods');
    methods.setAttribute('role', 'group');
    methods.setAttribute('aria-label', t('timeline.comparedMethods'));
    methods.append(first.label, versus, second.label, path.label);
    return methods;
  }

  // ---- actions -------------------------------------------------------------------------

  private togglePlay(): void {
    if (this.store.get().playing) this.commands.pause();
    else this.commands.play();
  }

  private goToKey(index: number): void {
    const key = this.store.get().scene.keyframes[index];
    if (!key) return;
    this.commands.seek(key.time);
    this.commands.select(index);
  }

  /** To the previous (-1) or next (+1) key, selecting it. */
  private stepKey(direction: -1 | 1): void {
    const { scene, time } = this.store.get();
    this.goToKey(keyIndexFrom(scene.keyframes.map((k) => k.time), time, direction));
  }

  private stepTime(direction: -1 | 1, big: boolean): void {
    const { scene, time } = this.store.get();
    const { start, end } = keyRange(scene);
    const delta = (end - start) * (big ? BIG_STEP_FRACTION : STEP_FRACTION);
    this.commands.seek(Math.min(end, Math.max(start, time + direction * delta)));
  }

  /** Space, ←/→ and Home/End; returns whether the key was used. */
  private handleKey(key: string, shift: boolean): boolean {
    switch (key) {
      case ' ':
        this.togglePlay();
        return true;
      case 'ArrowLeft':
        this.stepTime(-1, shift);
        return true;
      case 'ArrowRight':
        this.stepTime(1, shift);
        return true;
      case 'Home':
        this.goToKey(0);
        return true;
      case 'End':
        this.goToKey(this.store.get().scene.keyframes.length - 1);
        return true;
      default:
        return false;
    }
  }

  // ---- rendering -----------------------------------------------------------------------

  private renderMarkers(state: AppState): void {
    const { scene } = state;
    this.markerTimes = scene.keyframes.map((key) => key.time).join(' ');
    const { start, end } = keyRange(scene);
    const span = end - start;
    const spacing = this.scrubWidth / Math.max(1, scene.keyframes.length - 1);
    // Where the labels would run together, every stride-th key keeps its label and the
    // others show as a tick (each keeps its accessible name).
    const stride = spacing > 0 ? Math.max(1, Math.ceil((MIN_LABEL_SPACING_EM * this.labelPx) / spacing)) : 1;
    this.markers.replaceChildren(
      ...scene.keyframes.map((key, i) => {
        const labelled = i % stride === 0;
        const marker = labelled ? el('button', 'tl-marker', t('key.short', { n: i + 1 })) : el('button', 'tl-marker tl-marker-tick');
        marker.type = 'button';
        // The previous/next buttons and the key list reach every key by keyboard; markers
        // are a pointer shortcut and stay out of the tab order so Tab is not 32 stops long.
        marker.tabIndex = -1;
        marker.dataset.index = String(i);
        marker.style.setProperty('--at', String(span > 0 ? (key.time - start) / span : 0));
        marker.setAttribute('aria-label', t('timeline.goToKey', { n: i + 1, time: fmtSeconds(key.time) }));
        return marker;
      }),
    );
    this.renderSelection(state);
  }

  private renderSelection(state: AppState): void {
    for (const marker of this.markers.children) {
      marker.classList.toggle('tl-marker-selected', Number((marker as HTMLElement).dataset.index) === state.selected);
    }
  }

  private renderScene(state: AppState): void {
    const { scene } = state;
    const { start, end } = keyRange(scene);
    // Written only when changed: a ring drag changes the scene every step, seldom its time range.
    setAttr(this.range, 'min', String(start));
    setAttr(this.range, 'max', String(end));
    setText(this.end, ` / ${fmtSeconds(end)}`);
    this.first.select.value = scene.compare[0];
    this.second.select.value = scene.compare[1];
    this.first.label.style.setProperty('--method', `var(--m-${scene.compare[0]})`);
    this.second.label.style.setProperty('--method', `var(--m-${scene.compare[1]})`);
    this.path.select.value = scene.slerpPath;
    // The markers say only the keys' times: a key turned (a ring drag) leaves them as they are.
    const times = scene.keyframes.map((key) => key.time).join(' ');
    if (times !== this.markerTimes) this.renderMarkers(state);
  }

  private renderTime(state: AppState): void {
    const { start, end } = keyRange(state.scene);
    this.range.value = String(state.time);
    setAttr(this.range, 'aria-valuetext', fmtSeconds(state.time));
    setText(this.now, fmtSeconds(state.time));
    this.scrub.style.setProperty('--progress', String(end > start ? (state.time - start) / (end - start) : 0));
  }

  private render(state: AppState, previous: AppState | null): void {
    const sceneChanged = !previous || state.scene !== previous.scene;
    if (sceneChanged) this.renderScene(state);
    if (sceneChanged || state.time !== previous.time) this.renderTime(state);
    if (!previous || state.playing !== previous.playing) {
      this.playIcon.replaceChildren(svgIcon(state.playing ? ICONS.pause : ICONS.play));
      this.playLabel.textContent = state.playing ? t('timeline.pause') : t('timeline.play');
      this.play.classList.toggle('tl-playing', state.playing);
    }
    if (!previous || state.loop !== previous.loop) this.loop.setAttribute('aria-pressed', String(state.loop));
    if (!previous || state.speed !== previous.speed) this.speed.select.value = String(state.speed);
    if (previous && state.selected !== previous.selected) this.renderSelection(state);
  }
}

export function mountTimeline(container: HTMLElement, store: Store, commands: Commands): void {
  new Timeline(container, store, commands);
}

/** SVG path data on a 16×16 grid (font glyphs for these symbols are missing on many systems). */
const ICONS = {
  play: 'M4 2.5v11l9.5-5.5z',
  pause: 'M3.5 2.5h3v11h-3zM9.5 2.5h3v11h-3z',
  prev: 'M2.5 2.5h2v11h-2zM14 2.5v11L5.5 8z',
  next: 'M11.5 2.5h2v11h-2zM2 2.5v11L10.5 8z',
} as const;

function svgIcon(path: string): SVGSVGElement {
  const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');
  svg.setAttribute('viewBox', '0 0 16 16');
  svg.setAttribute('width', '16');
  svg.setAttribute('height', '16');
  svg.setAttribute('aria-hidden', 'true');
  svg.setAttribute('focusable', 'false');
  const shape = document.createElementNS('http://www.w3.org/2000/svg', 'path');
  shape.setAttribute('d', path);
  shape.setAttribute('fill', 'currentColor');
  svg.append(shape);
  return svg;
}

function iconButton(path: string, label: string): HTMLButtonElement {
  const button = el('button', 'tl-button tl-icon-button');
  button.type = 'button';
  button.setAttribute('aria-label', label);
  button.title = label;
  button.append(svgIcon(path));
  return button;
}

/** A select with a small visible caption above it (the caption is its label). */
function select(caption: string, options: readonly (readonly [string, string])[]): { label: HTMLLabelElement; select: HTMLSelectElement } {
  const label = el('label', 'tl-field');
  const text = el('span', 'tl-caption');
  text.textContent = caption;
  const control = el('select', 'tl-select');
  for (const [value, name] of options) {
    const option = document.createElement('option');
    option.value = value;
    option.textContent = name;
    control.append(option);
  }
  label.append(text, control);
  return { label, select: control };
}
