// Wires the app: one store, named commands, the browser adapters (playback clock, local
// storage, the URL), the views and the panels. Data flows one way: input → command → store →
// views (docs/architecture.md); views ask for the little they may through ViewIntents.
import './app/startLanguage';
import './styles.css';

performance.mark('gimbal:main');
import { startClock } from './app/clock';
import { lessonStorage } from './app/lessonStorage';
import { handoffPart, switchLocale, takeHandoff } from './app/language';
import { getLocale, laterMessages, t } from './i18n';
import { loadSavedScene, startSaving } from './app/persistence';
import { forgetProgress, storedProgress } from './app/progressStorage';
import { runResetHooks } from './dom/resetHooks';
import { mountUrlSync } from './app/urlSync';
import { createCommands } from './model/commands';
import { defaultScene } from './model/scene';
import { applySceneInput, type SessionInput } from './model/sceneInput';
import { clampTime, initialState, Store, type AppState } from './model/store';
import { loadBuiltInDocuments } from './lessons/builtInDocuments';
import { lessonLinkKind } from './lessons/lessonLink';
import { installTestApi } from './testApi';
import type { Authoring } from './ui/authoring/authoring';
import type { ConceptCheck } from './ui/check/checkPanel';
import type { LessonController } from './ui/lessonPanel';
import { mountLanguageMenu } from './ui/languageMenu';
import { translatePage } from './ui/pageText';
import { mountPresenterToggle } from './ui/presenterToggle';
import { mountLessonsMenu, mountViewSwitcher } from './ui/smallScreens';
import { mountShare } from './ui/sharePanel';
import { mountStatus } from './ui/status';
import { mountTabs } from './ui/tabs';
import { mountTimeline } from './ui/timeline';
import { mountUndoRedo } from './ui/undoRedo';
import { registerOffline } from './offline';
import type { ViewIntents } from './views/intents';
import { mountPlots } from './views/plots/plotsView';
import { RenderHost } from './views/renderHost';
import { mountGimbalRig } from './views/rig/rigView';
import { createSphereProjection } from './views/sphere/sphereView';
import { createStage } from './views/stage/stageView';
import { narrationPending, narrationSettled, resetNarrators, settleNarrationNow } from './views/viewNarrator';
import { webgl2Context } from './views/webglSupport';

const $ = (id: string) => document.getElementById(id) as HTMLElement;
translatePage();

/** The scene (and open lesson) the student left last time, if local storage holds a usable one. */
function restoredState(): { state: AppState; lesson: SessionInput } {
  const saved = loadSavedScene();
  if (saved === null) return { state: initialState(), lesson: {} };
  try {
    const { scene, time, session } = applySceneInput(saved, defaultScene(), 0);
    return { state: { ...initialState(scene), time: clampTime(scene, time) }, lesson: session };
  } catch {
    return { state: initialState(), lesson: {} };
  }
}

// A switch of language reloads the page and hands the state over (app/language.ts).
const handoff = takeHandoff();
const restored = handoff ? { state: handoff.state, lesson: {} } : restoredState();
const store = new Store(restored.state);
if (handoff) store.restoreHistory(handoff.past, handoff.future);
const commands = createCommands(store);
// The saved lesson opens once the lessons are loaded (commands keep it until then).
if (restored.lesson.lesson) commands.setLessonInput(restored.lesson);
/** The commands the views may use, and nothing else. */
const intents: ViewIntents = {
  seek: commands.seek,
  setView: commands.setView,
  beginGesture: commands.beginGesture,
  endGesture: commands.endGesture,
  focusRigKey: commands.focusRigKey,
  setRigAngle: commands.setRigAngle,
};
startClock(store);
const saving = startSaving(store);
const progress = storedProgress();

const tabs = mountTabs(
  $('side'),
  [
    { id: 'lesson', label: t('tabs.lesson') },
    { id: 'rig', label: t('tabs.rig') },
    { id: 'keys', label: t('tabs.keys') },
    { id: 'readouts', label: t('tabs.readouts') },
    { id: 'share', label: t('tabs.share') },
    { id: 'check', label: t('tabs.check') },
  ],
  t('tabs.label'),
);
if (handoff && tabs.panels[handoff.tab]) tabs.select(handoff.tab);
mountStatus($('status'), store);

let host: RenderHost | null = null;
try {
  const canvas = $('gl') as HTMLCanvasElement;
  const context = webgl2Context(canvas);
  if (context) host = new RenderHost(canvas, context, store);
} catch (error) {
  console.warn('WebGL unavailable:', error);
}
if (!host) {
  const message = $('webgl-message');
  message.textContent = t('app.noWebgl');
  message.hidden = false;
}

const firstFrames: Promise<void>[] = [];
/** Each part that `ready` waits for leaves a mark when it is done (gimbal:ready-part-N, for the benchmark). */
const marked = (part: Promise<unknown>, index: number): Promise<void> => part.then(() => void performance.mark(`gimbal:ready-part-${index}`));
if (host) firstFrames.push(host.firstFrame);

// Views and panels mount here, each into its own element.
const header = document.querySelector<HTMLElement>('.app-header')!;
mountLessonsMenu(header, $('lessons-nav'));
const viewSwitcher = mountViewSwitcher($('views'));
const share = mountShare({
  store, commands, panel: tabs.panels.share!, actions: $('header-actions'), app: $('app'),
  showPanel: () => tabs.select('share'), whenShown: (mount) => tabs.whenShown('share', mount), requestRender: host?.requestRender,
});
// A lesson or collection link is opened by the lessons chunk; the URL sync writes the scene's hash over it meanwhile.
const linkAtStart = lessonLinkKind(location.hash) ? location.hash : null;
const urlSync = mountUrlSync(store, commands, {
  onNotice: share.showLinkNotice,
  opensElsewhere: (hash) => lessonLinkKind(hash) !== null,
  onLanguage: (locale) => switchLocale(locale, store, tabs.current()),
});
// What the chunks loaded after start-up say is in the catalogues' later part: each chunk runs once it is in.
const afterMessages = <T>(load: () => Promise<T>): Promise<T> => laterMessages().then(load);
// The built-in lessons' documents (read by the build) come before the chunks that compile them.
const lessonDocuments = loadBuiltInDocuments(getLocale());
const afterLessons = <T>(load: () => Promise<T>): Promise<T> => Promise.all([laterMessages(), lessonDocuments]).then(load);
// The lessons (and presenter mode, which walks them) load right after start-up.
let lessons: LessonController | null = null;
let authoring: Authoring | null = null;
const keptLessons = lessonStorage();
const lessonsLoaded = afterLessons(() => import('./ui/lessonUi')).then(({ mountLessonUi }) => {
  ({ lessons, authoring } = mountLessonUi({
    store, commands, nav: $('lessons-nav'), panel: tabs.panels.lesson!, progress,
    showPanel: () => tabs.select('lesson'), viewSwitcher, toggle: presenterToggle, header, app: $('app'),
    offerCheck: () => tabs.select('check'),
    onUnknownLesson: (id) => share.showLinkNotice(t('app.unknownLesson', { id })),
    lessonStorage: keptLessons, linkAtStart, editorHandoff: handoffPart('lesson-editor'),
  }));
});
const rig = mountGimbalRig($('view-gimbal'), store, intents, host);
if (host) host.add(createSphereProjection($('view-sphere'), intents, host.requestRender));
if (host) host.add(createStage($('view-stage'), host.requestRender));
// The GPU's first-use work for the 3D views goes on while the rest of the page is built.
host?.warmUp();
// Panels that are not on screen are loaded after start-up and built when first shown.
const panels = afterMessages(() => import('./ui/sidePanels'));
type SidePanels = typeof import('./ui/sidePanels');
/** Builds a side panel once its chunk is in; returns what takes it down (reset builds it anew on next show). */
const sidePanel = (mount: (m: SidePanels, panel: HTMLElement) => () => void) => (panel: HTMLElement) => {
  let unmount: (() => void) | null = null;
  let gone = false;
  void panels.then((m) => {
    if (!gone) unmount = mount(m, panel);
  });
  return () => {
    gone = true;
    unmount?.();
  };
};
tabs.whenShown('rig', sidePanel((m, panel) => m.mountRigControls(panel, store, commands, { playTurn: rig.playTurn })));
tabs.whenShown('readouts', sidePanel((m, panel) => m.mountReadouts(panel, store)));
tabs.whenShown('keys', sidePanel((m, panel) => m.mountKeyframeEditor(panel, store, commands)));
// The concept check: a chunk of its own, loaded after start-up, built when its tab is first shown.
let check: ConceptCheck | null = null;
const checkLoaded = afterLessons(() => import('./ui/check/checkPanel')).then(({ createConceptCheck }) => {
  check = createConceptCheck({ openLesson: (id) => lessons?.open(id) });
});
tabs.whenShown('check', (panel) => {
  let unmount: (() => void) | null = null;
  let gone = false;
  void checkLoaded.then(() => {
    if (!gone) unmount = check?.mount(panel) ?? null;
  });
  return () => {
    gone = true;
    unmount?.();
  };
});
mountTimeline($('timeline'), store, commands);
mountUndoRedo($('header-actions'), store, commands);
mountLanguageMenu($('header-actions'), (locale) => switchLocale(locale, store, tabs.current()));
// First among the header's actions, as each prepends itself; the lessons' chunk, in after this, hands it to presenter mode.
const presenterToggle = mountPresenterToggle($('header-actions'), store, commands);
firstFrames.push(mountPlots($('view-plots'), store, intents).firstDraw);

performance.mark('gimbal:mounted');
// Until then the views draw at the display's own ratio; then one sharp frame (still pictures are supersampled).
const startup = Promise.all([...firstFrames, share.loaded, panels, lessonsLoaded, checkLoaded].map(marked));
const ready = startup.then(() => host?.finishStartup());
// A part that cannot load (a chunk while offline on a first visit) ends start-up all the same: the views draw as after it.
startup.catch(() => host?.finishStartup());
// The service worker precaches the whole build: once the first screen is up, so the download does not compete with it.
void ready.then(registerOffline, registerOffline);
installTestApi({
  store,
  commands,
  ready,
  framesRendered: () => host?.framesRendered ?? 0,
  frameCpuMs: () => [...(host?.frameCpuMs ?? [])],
  viewCosts: () => ({ ...(host?.viewCosts ?? {}) }),
  compileMs: () => host?.compileMs ?? 0,
  pixelRatio: () => host?.pixelRatio ?? 0,
  importData: (data, options) => share.importData(data, options),
  lastImport: () => share.lastImport(),
  lessons: { task: () => lessons?.task() ?? null, completed: () => lessons?.completed() ?? [] },
  reset: resetApp,
  settled,
  check: () => check?.snapshot() ?? null,
});

/**
 * Resolves once the page shows the current state everywhere (window.gimbalLab.settled): the views
 * have drawn it (the sharp frame too), their words are written (each view's settle time has
 * passed, or with `wordsNow` they are written at once), and the panels and the status line have
 * drawn it. While playing, after the next frame.
 */
async function settled({ wordsNow = false }: { wordsNow?: boolean } = {}): Promise<void> {
  const frame = () => new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));
  for (;;) {
    await host?.nextFrameDrawn();
    if (wordsNow) settleNarrationNow();
    await narrationSettled();
    // The panels and the status line draw on the animation frame after a change.
    await frame();
    if (store.get().playing || (!host?.framePending && !narrationPending())) return;
  }
}

/** A fresh page's state without a reload (window.gimbalLab.reset): resolves once it is drawn. */
async function resetApp(): Promise<void> {
  check?.reset();
  authoring?.reset();
  keptLessons.forget();
  progress.reset();
  saving.forget();
  forgetProgress();
  // Before the store's reset, so each view's words for the fresh state are written in place, as at start-up.
  resetNarrators();
  store.reset(initialState());
  share.reset();
  tabs.reset();
  host?.resetViews();
  runResetHooks();
  urlSync.reset();
  // Nothing focused, nothing scrolled, as a page just loaded; Tab starts again from the top
  // (the browser's sequential focus starting point follows a focused element that is removed).
  const top = document.createElement('span');
  top.tabIndex = -1;
  document.body.prepend(top);
  top.focus({ preventScroll: true });
  top.remove();
  if (document.activeElement instanceof HTMLElement) document.activeElement.blur();
  for (const element of document.querySelectorAll('*')) if (element.scrollTop || element.scrollLeft) element.scrollTo(0, 0);
  window.scrollTo(0, 0);
  await new Promise<void>((resolve) => requestAnimationFrame(() => requestAnimationFrame(() => resolve())));
}
