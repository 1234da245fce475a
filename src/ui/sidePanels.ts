// The side panels that are not on screen when the app opens (Rig, Readouts, Keyframes), in a
// chunk of their own: main.ts loads it right after start-up and builds each on first show.
export { mountKeyframeEditor } from './keyframeEditor';
export { mountReadouts } from './readouts';
export { mountRigControls } from './rigControls';
