// @vitest-environment happy-dom
// A view's words wait for the state to settle; window.gimbalLab.settled() waits for them
// through narrationSettled(), which must resolve when, and only when, no view's words are pending.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { initialState, type AppState } from '../../../src/model/store';
import { narrationPending, narrationSettled, resetNarrators, SETTLE_MS, settleNarrationNow, ViewNarrator } from '../../../src/views/viewNarrator';

const words = (state: AppState) => `time ${state.time}`;

function setUp(): { host: HTMLElement; narrator: ViewNarrator } {
  const host = document.createElement('div');
  document.body.append(host);
  const narrator = new ViewNarrator(host, 'stage', { live: words, full: words }, []);
  return { host, narrator };
}

describe('narrationSettled', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => {
    resetNarrators();
    vi.useRealTimers();
    document.body.replaceChildren();
  });

  it('resolves at once when no view waits to say anything', async () => {
    const { narrator } = setUp();
    narrator.update(initialState());
    expect(narrationPending()).toBe(false);
    await expect(narrationSettled()).resolves.toBeUndefined();
  });

  it('waits for the settle time after a change, then the words are those of the latest state', async () => {
    const { host, narrator } = setUp();
    const start = initialState();
    narrator.update(start);
    narrator.update({ ...start, time: 1 });
    narrator.update({ ...start, time: 2 });
    expect(narrationPending()).toBe(true);
    let settled = false;
    void narrationSettled().then(() => (settled = true));
    await vi.advanceTimersByTimeAsync(SETTLE_MS - 1);
    expect(settled).toBe(false);
    await vi.advanceTimersByTimeAsync(1);
    expect(settled).toBe(true);
    expect(narrationPending()).toBe(false);
    expect(host.querySelector('.view-live')?.textContent).toBe('time 2');
  });

  it('settleNarrationNow writes every waiting view’s words at once, those the settle time would have written', async () => {
    const a = setUp();
    const b = setUp();
    const start = initialState();
    a.narrator.update(start);
    b.narrator.update(start);
    a.narrator.update({ ...start, time: 1 });
    a.narrator.update({ ...start, time: 2 });
    let settled = false;
    void narrationSettled().then(() => (settled = true));
    settleNarrationNow();
    await vi.advanceTimersByTimeAsync(0);
    expect(settled).toBe(true);
    expect(narrationPending()).toBe(false);
    expect(a.host.querySelector('.view-live')?.textContent).toBe('time 2');
    // A view with nothing waiting is left as it was; and the timer is gone (nothing is written again later).
    expect(b.host.querySelector('.view-live')?.textContent).toBe('time 0');
    a.host.querySelector('.view-live')!.textContent = 'changed since';
    await vi.advanceTimersByTimeAsync(SETTLE_MS);
    expect(a.host.querySelector('.view-live')?.textContent).toBe('changed since');
  });

  it('waits for every view, and a reset releases whoever waits', async () => {
    const a = setUp();
    const b = setUp();
    const start = initialState();
    a.narrator.update(start);
    b.narrator.update(start);
    a.narrator.update({ ...start, time: 1 });
    await vi.advanceTimersByTimeAsync(SETTLE_MS / 2);
    b.narrator.update({ ...start, time: 1 });
    let settled = false;
    void narrationSettled().then(() => (settled = true));
    await vi.advanceTimersByTimeAsync(SETTLE_MS / 2);
    expect(settled).toBe(false);
    b.narrator.update({ ...start, time: 2 });
    resetNarrators();
    await vi.advanceTimersByTimeAsync(0);
    expect(settled).toBe(true);
  });

  it('while playing, nothing waits: the words follow at most once a second and never hold settled() up', async () => {
    const { narrator } = setUp();
    const start = initialState();
    narrator.update(start);
    narrator.update({ ...start, time: 1 });
    narrator.update({ ...start, time: 1.5, playing: true });
    expect(narrationPending()).toBe(false);
    await expect(narrationSettled()).resolves.toBeUndefined();
  });
});
