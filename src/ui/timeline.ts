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
import { el } from '../dom/el';
import { fmtSeconds } from '../text/format';
import './timeline.css';

/** ←/→ move the playhead by this fraction of the key range: 30 presses cross it. */
const STEP_FRACTION = 1 / 30;
/** Shift+←/→ move by this fraction: 6 presses cross the range. */
const BIG_STEP_FRACTION = 1 / 6;
/** The playhead counts as "on" a key within this many seconds (float noise of seeks). */
const ON_KEY_S = 1e-9;
/** Key labels on the scrubber are shown only when markers are at least this far apart (px). */
const MIN_LABEL_SPACING_PX = 26;

const SPEEDS: readonly number[] = [0.25, 0.5, 1, 2, 4];

const PATH_LABELS: Readonly<Record<SlerpPath, string>> = {
  shortest: 'shortest',
  direct: 'direct, no flip',
};

function formatSpeed(speed: number): string {
  return `${speed}×`;
}

export function mountTimeline(container: HTMLElement, store: Store, commands: Commands): void {
  container.classList.add('tl');

  // Transport: play/pause, previous key, next key.
  const play = el('button', 'tl-button tl-play');
  play.type = 'button';
  const playIcon = el('span', 'tl-icon');
  playIcon.setAttribute('aria-hidden', 'true');
  const playLabel = el('span', 'tl-play-label');
  play.append(playIcon, playLabel);
  const prev = iconButton(ICONS.prev, 'Previous key');
  const next = iconButton(ICONS.next, 'Next key');
  const transport = el('div', 'tl-transport');
  transport.append(play, prev, next);

  // Scrubber with key markers above its track.
  const scrub = el('div', 'tl-scrub');
  const markers = el('div', 'tl-markers');
  const range = el('input', 'tl-range');
  range.type = 'range';
  range.step = 'any';
  range.setAttribute('aria-label', 'Playhead time');
  scrub.append(markers, range);

  const readout = el('div', 'tl-time');
  const now = el('span', 'tl-now');
  const end = el('span', 'tl-end');
  readout.append(now, end);
  readout.setAttribute('aria-hidden', 'true');

  const loop = el('button', 'tl-button tl-loop');
  loop.type = 'button';
  const loopIcon = el('span', 'tl-icon');
  loopIcon.setAttribute('aria-hidden', 'true');
  loopIcon.textContent = '⟲';
  loop.append(loopIcon, ' Loop');

  const speed = select('Speed', SPEEDS.map((s) => [String(s), formatSpeed(s)]));
  speed.select.classList.add('tl-speed');

  const methodOptions = METHODS.map((m) => [m, METHOD_LABELS[m]] as [string, string]);
  const first = select('First method', methodOptions);
  const second = select('Second method', methodOptions);
  const path = select('SLERP path', (['shortest', 'direct'] as const).map((p) => [p, PATH_LABELS[p]]));
  path.label.classList.add('tl-path');
  path.select.title = 'Shortest: flip a key to −q when that is nearer (the usual choice). Direct: no sign flip, so SLERP may take the long way round (the double cover).';
  const versus = el('span', 'tl-vs');
  versus.textContent = 'vs';
  versus.setAttribute('aria-hidden', 'true');
  const methods = el('div', 'tl-methods');
  methods.setAttribute('role', 'group');
  methods.setAttribute('aria-label', 'Compared methods');
  methods.append(first.label, versus, second.label, path.label);

  const playback = el('div', 'tl-playback');
  playback.append(loop, speed.label);

  container.append(transport, scrub, readout, playback, methods);

  // ---- actions -------------------------------------------------------------------------
  const togglePlay = () => (store.get().playing ? commands.pause() : commands.play());

  const goToKey = (index: number) => {
    const key = store.get().scene.keyframes[index];
    if (!key) return;
    commands.seek(key.time);
    commands.select(index);
  };

  /** To the previous (-1) or next (+1) key, selecting it. */
  const stepKey = (direction: -1 | 1) => {
    const { scene, time } = store.get();
    const times = scene.keyframes.map((k) => k.time);
    let index: number;
    if (direction < 0) {
      index = 0;
      times.forEach((t, i) => {
        if (t < time - ON_KEY_S) index = i;
      });
    } else {
      index = times.findIndex((t) => t > time + ON_KEY_S);
      if (index < 0) index = times.length - 1;
    }
    goToKey(index);
  };

  const stepTime = (direction: -1 | 1, big: boolean) => {
    const { scene, time } = store.get();
    const { start, end: last } = keyRange(scene);
    const delta = (last - start) * (big ? BIG_STEP_FRACTION : STEP_FRACTION);
    commands.seek(Math.min(last, Math.max(start, time + direction * delta)));
  };

  /** Space, ←/→ and Home/End; returns whether the key was used. */
  const handleKey = (key: string, shift: boolean): boolean => {
    switch (key) {
      case ' ':
        togglePlay();
        return true;
      case 'ArrowLeft':
        stepTime(-1, shift);
        return true;
      case 'ArrowRight':
        stepTime(1, shift);
        return true;
      case 'Home':
        goToKey(0);
        return true;
      case 'End':
        goToKey(store.get().scene.keyframes.length - 1);
        return true;
      default:
        return false;
    }
  };

  play.addEventListener('click', togglePlay);
  prev.addEventListener('click', () => stepKey(-1));
  next.addEventListener('click', () => stepKey(1));
  loop.addEventListener('click', () => commands.setLoop(!store.get().loop));
  range.addEventListener('input', () => commands.seek(Number(range.value)));
  range.addEventListener('keydown', (event) => {
    if (event.altKey || event.ctrlKey || event.metaKey) return;
    // Up/Down behave as Right/Left, as on any slider; PageUp/PageDown stay native.
    const key = event.key === 'ArrowUp' ? 'ArrowRight' : event.key === 'ArrowDown' ? 'ArrowLeft' : event.key;
    if (key === ' ') return; // the page-wide listener below toggles playback
    if (handleKey(key, event.shiftKey)) event.preventDefault();
  });
  speed.select.addEventListener('change', () => commands.setSpeed(Number(speed.select.value)));
  first.select.addEventListener('change', () => commands.setCompare(first.select.value as Method, store.get().scene.compare[1]));
  second.select.addEventListener('change', () => commands.setCompare(store.get().scene.compare[0], second.select.value as Method));
  path.select.addEventListener('change', () => commands.setSlerpPath(path.select.value as SlerpPath));
  markers.addEventListener('click', (event) => {
    const marker = (event.target as Element).closest<HTMLElement>('.tl-marker');
    if (marker?.dataset.index !== undefined) goToKey(Number(marker.dataset.index));
  });

  document.addEventListener('keydown', (event) => {
    if (!['ArrowLeft', 'ArrowRight', 'Home', 'End', ' '].includes(event.key)) return;
    if (!isFreeForShortcut(event)) return;
    if (handleKey(event.key, event.shiftKey)) event.preventDefault();
  });

  // ---- rendering -----------------------------------------------------------------------
  const renderMarkers = (state: AppState) => {
    const { scene } = state;
    const { start, end: last } = keyRange(scene);
    const span = last - start;
    const spacing = (scrub.clientWidth || 1) / Math.max(1, scene.keyframes.length - 1);
    markers.classList.toggle('tl-markers-dense', spacing < MIN_LABEL_SPACING_PX);
    markers.replaceChildren(
      ...scene.keyframes.map((key, i) => {
        const marker = el('button', 'tl-marker');
        marker.type = 'button';
        // The previous/next buttons and the key list reach every key by keyboard; markers
        // are a pointer shortcut and stay out of the tab order so Tab is not 32 stops long.
        marker.tabIndex = -1;
        marker.dataset.index = String(i);
        marker.style.setProperty('--at', String(span > 0 ? (key.time - start) / span : 0));
        marker.setAttribute('aria-label', `Go to K${i + 1} at ${fmtSeconds(key.time)}`);
        marker.textContent = `K${i + 1}`;
        return marker;
      }),
    );
    renderSelection(state);
  };

  const renderSelection = (state: AppState) => {
    for (const marker of markers.children) {
      marker.classList.toggle('tl-marker-selected', Number((marker as HTMLElement).dataset.index) === state.selected);
    }
  };

  const render = (state: AppState, previous: AppState | null) => {
    const { scene } = state;
    if (!previous || scene !== previous.scene) {
      const { start, end: last } = keyRange(scene);
      range.min = String(start);
      range.max = String(last);
      end.textContent = ` / ${fmtSeconds(last)}`;
      first.select.value = scene.compare[0];
      second.select.value = scene.compare[1];
      first.label.style.setProperty('--method', `var(--m-${scene.compare[0]})`);
      second.label.style.setProperty('--method', `var(--m-${scene.compare[1]})`);
      path.select.value = scene.slerpPath;
      renderMarkers(state);
    }
    if (!previous || scene !== previous.scene || state.time !== previous.time) {
      range.value = String(state.time);
      range.setAttribute('aria-valuetext', fmtSeconds(state.time));
      now.textContent = fmtSeconds(state.time);
      const { start, end: last } = keyRange(scene);
      scrub.style.setProperty('--progress', String(last > start ? (state.time - start) / (last - start) : 0));
    }
    if (!previous || state.playing !== previous.playing) {
      playIcon.replaceChildren(svgIcon(state.playing ? ICONS.pause : ICONS.play));
      playLabel.textContent = state.playing ? 'Pause' : 'Play';
      play.classList.toggle('tl-playing', state.playing);
    }
    if (!previous || state.loop !== previous.loop) loop.setAttribute('aria-pressed', String(state.loop));
    if (!previous || state.speed !== previous.speed) speed.select.value = String(state.speed);
    if (previous && state.selected !== previous.selected) renderSelection(state);
  };

  store.subscribe((state, previous) => render(state, previous));
  render(store.get(), null);
  // Label density depends on the scrubber's width.
  new ResizeObserver(() => renderMarkers(store.get())).observe(scrub);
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
