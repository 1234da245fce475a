// Wires the app: one store, named commands, the playback clock, the views and the panels.
// Data flows one way: input → command → store → views (STYLE.md, habit 4).
import './styles.css';
import { startClock } from './model/clock';
import { createCommands } from './model/commands';
import { clampTime, initialState, Store, type AppState } from './model/store';
import { loadSavedScene, startSaving } from './model/persistence';
import { applySceneInput } from './model/sceneInput';
import { defaultScene } from './model/scene';
import { installTestApi, type ImportResult } from './testApi';
import { mountTabs } from './ui/tabs';
import { mountStatus } from './ui/status';
import { mountKeyframeEditor } from './ui/keyframeEditor';
import { mountTimeline } from './ui/timeline';
import { mountUndoRedo } from './ui/undoRedo';
import { RenderHost } from './views/renderHost';
import { mountGimbalRig } from './views/gimbalRig';
import { mountRigControls } from './ui/rigControls';
import { mountReadouts } from './ui/readouts';
import { mountPlots } from './views/plots';
import { createSphereProjection } from './views/sphereProjection';
import { createStage } from './views/stage';
import { hasWebGL2 } from './views/webglSupport';
import { registerOffline } from './offline';
import { createProgress } from './model/progress';
import { mountUrlSync } from './model/urlState';
import { mountLessons } from './ui/lessonPanel';
import { mountPresenter } from './ui/presenter';
import { mountShare } from './ui/sharePanel';

const $ = (id: string) => document.getElementById(id) as HTMLElement;

const store = new Store(restoredState());
const commands = createCommands(store);
startClock(store);
startSaving(store);

/** The scene the student left last time, if local storage holds a usable one. */
function restoredState(): AppState {
  const saved = loadSavedScene();
  if (saved === null) return initialState();
  try {
    const { scene, time } = applySceneInput(saved, defaultScene(), 0);
    return { ...initialState(scene), time: clampTime(scene, time) };
  } catch {
    return initialState();
  }
}

const tabs = mountTabs(
  $('side'),
  [
    { id: 'lesson', label: 'Lesson' },
    { id: 'rig', label: 'Rig' },
    { id: 'keys', label: 'Keyframes' },
    { id: 'readouts', label: 'Readouts' },
    { id: 'share', label: 'Share' },
  ],
  'Panels',
);
mountStatus($('status'), store);

let host: RenderHost | null = null;
try {
  if (hasWebGL2()) host = new RenderHost($('gl') as HTMLCanvasElement, store);
} catch (error) {
  console.warn('WebGL unavailable:', error);
}
if (!host) {
  const message = $('webgl-message');
  message.textContent =
    'This browser cannot draw 3D (WebGL is unavailable or switched off), so the rig, the S³ view and the stage stay empty. ' +
    'The lessons, the keyframe editor, the plots and every numeric readout still work.';
  message.hidden = false;
}
registerOffline();

const firstFrames: Promise<void>[] = [];
if (host) firstFrames.push(host.firstFrame);

// Views and panels mount here, each into its own element.
const lessons = mountLessons({
  store, commands, nav: $('lessons-nav'), panel: tabs.panels.lesson!, progress: createProgress(),
  showPanel: () => tabs.select('lesson'),
});
mountPresenter({ store, commands, lessons, actions: $('header-actions'), header: document.querySelector<HTMLElement>('.app-header')!, app: $('app') });
const share = mountShare({
  store, commands, panel: tabs.panels.share!, actions: $('header-actions'), app: $('app'),
  showPanel: () => tabs.select('share'), requestRender: host?.requestRender,
});
mountUrlSync(store, commands, share.showLinkNotice);
const rig = mountGimbalRig($('view-gimbal'), store, commands, host);
mountRigControls(tabs.panels.rig!, store, commands, { playTurn: rig.playTurn });
mountReadouts(tabs.panels.readouts!, store);
mountKeyframeEditor(tabs.panels.keys!, store, commands);
mountTimeline($('timeline'), store, commands);
mountUndoRedo($('header-actions'), store, commands);
firstFrames.push(mountPlots($('view-plots'), store, commands).firstDraw);
if (host) host.add(createSphereProjection($('view-sphere'), commands, host.requestRender));
if (host) host.add(createStage($('view-stage'), host.requestRender));

const importText = (text: string): ImportResult => share.importText(text);

installTestApi({
  store,
  commands,
  ready: Promise.all(firstFrames).then(() => undefined),
  framesRendered: () => host?.framesRendered ?? 0,
  frameCpuMs: () => [...(host?.frameCpuMs ?? [])],
  importText: (text) => importText(text),
  lessons,
});

export { tabs, commands, store, host };
