// Work that must not hold up the frame that shows an input: run in a task of its own right
// after the next frame has been drawn (a message posted from an animation frame callback runs
// once the frame's rendering, painting and hand-over to the compositor are done). A drag's
// pointer move is handled inside the frame that will show it, so what its handlers do — and
// what the store's listeners do for it — is time the student waits; a plot's redraw, the
// words a screen reader is told and the like can come a few milliseconds after the picture.

const pending = new Set<() => void>();
let armed = false;
let channel: MessageChannel | null = null;

function runPending(): void {
  armed = false;
  const runs = [...pending];
  pending.clear();
  for (const run of runs) run();
}

/** Runs `run` once, right after the next frame is drawn (each function at most once per frame). */
export function afterFrame(run: () => void): void {
  pending.add(run);
  if (armed) return;
  armed = true;
  if (!channel) {
    channel = new MessageChannel();
    channel.port1.onmessage = runPending;
  }
  const port = channel.port2;
  requestAnimationFrame(() => port.postMessage(null));
}
