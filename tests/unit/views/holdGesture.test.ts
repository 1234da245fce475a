import { describe, expect, it } from 'vitest';
import { HOLD_MS, HOLD_SLOP_PX, HoldGesture } from '../../../src/views/holdGesture';

const at = (x: number, y: number) => ({ x, y });

describe('press and hold (views/holdGesture.ts)', () => {
  it('a finger resting still for the hold time holds the view, and its moves from there turn it', () => {
    const hold = new HoldGesture();
    hold.press(1, at(100, 200), 1000);
    expect(hold.phase).toBe('pressing');
    expect(hold.pointerId).toBe(1);
    expect(hold.holdsAt).toBe(1000 + HOLD_MS);
    expect(hold.tick(1000 + HOLD_MS - 1)).toBe(false);
    expect(hold.phase).toBe('pressing');
    expect(hold.tick(1000 + HOLD_MS)).toBe(true);
    expect(hold.phase).toBe('held');
    // Once per press.
    expect(hold.tick(1000 + HOLD_MS + 50)).toBe(false);
    // Each move turns by how far the finger went since the last one.
    expect(hold.move(1, at(130, 190), 1600)).toEqual({ x: 30, y: -10 });
    expect(hold.move(1, at(130, 250), 1650)).toEqual({ x: 0, y: 60 });
    expect(hold.position).toEqual(at(130, 250));
    hold.lift(1);
    expect(hold.phase).toBe('idle');
    expect(hold.pointerId).toBeNull();
  });

  it('a finger that drifts within the slop while resting still holds; the drift before the hold turns nothing', () => {
    const hold = new HoldGesture();
    hold.press(7, at(50, 50), 0);
    expect(hold.move(7, at(50 + HOLD_SLOP_PX * 0.6, 50 + HOLD_SLOP_PX * 0.6), 100)).toBeNull();
    expect(hold.phase).toBe('pressing');
    expect(hold.tick(HOLD_MS)).toBe(true);
    // The turn counts from where the finger was when it held.
    expect(hold.move(7, at(50 + HOLD_SLOP_PX * 0.6 + 20, 50 + HOLD_SLOP_PX * 0.6), HOLD_MS + 40)).toEqual({ x: 20, y: 0 });
  });

  it('a swipe (a move past the slop before the hold time) is the page’s: it never holds, however long it lasts', () => {
    const hold = new HoldGesture();
    hold.press(2, at(100, 300), 0);
    expect(hold.move(2, at(100, 300 - HOLD_SLOP_PX - 1), 80)).toBeNull();
    expect(hold.phase).toBe('page');
    expect(hold.pointerId).toBeNull();
    expect(hold.tick(HOLD_MS * 3)).toBe(false);
    // The finger stops and rests: still the page's until it is lifted.
    expect(hold.move(2, at(100, 150), HOLD_MS * 4)).toBeNull();
    expect(hold.phase).toBe('page');
    hold.lift(2);
    expect(hold.phase).toBe('idle');
    // The next press starts afresh.
    hold.press(3, at(10, 10), 5000);
    expect(hold.tick(5000 + HOLD_MS)).toBe(true);
  });

  it('a move that comes after the hold time holds even when the timer has not run yet, and turns from there', () => {
    const hold = new HoldGesture();
    hold.press(1, at(0, 0), 0);
    // The first report of the finger after resting: it was held at this point, and moved from it.
    expect(hold.move(1, at(40, 0), HOLD_MS + 30)).toEqual({ x: 40, y: 0 });
    expect(hold.phase).toBe('held');
  });

  it('a tap, or a press lifted before the hold time, holds nothing', () => {
    const hold = new HoldGesture();
    hold.press(1, at(0, 0), 0);
    hold.lift(1);
    expect(hold.phase).toBe('idle');
    expect(hold.tick(HOLD_MS)).toBe(false);
    expect(hold.move(1, at(30, 30), HOLD_MS + 10)).toBeNull();
  });

  it('a second finger gives the touch to the two-finger gesture, before or during a hold, until every finger is up', () => {
    const before = new HoldGesture();
    before.press(1, at(0, 0), 0);
    before.press(2, at(30, 0), 100);
    expect(before.phase).toBe('page');
    expect(before.tick(HOLD_MS)).toBe(false);
    before.lift(2);
    // One finger left, resting: it is still not a hold.
    expect(before.phase).toBe('page');
    expect(before.tick(HOLD_MS * 2)).toBe(false);
    before.lift(1);
    expect(before.phase).toBe('idle');

    const during = new HoldGesture();
    during.press(1, at(0, 0), 0);
    expect(during.tick(HOLD_MS)).toBe(true);
    during.press(2, at(30, 0), HOLD_MS + 100);
    expect(during.phase).toBe('page');
    expect(during.move(1, at(10, 0), HOLD_MS + 150)).toBeNull();
    during.lift(1);
    expect(during.phase).toBe('page');
    during.lift(2);
    expect(during.phase).toBe('idle');
  });

  it('other fingers’ moves are not the held finger’s', () => {
    const hold = new HoldGesture();
    hold.press(1, at(0, 0), 0);
    hold.tick(HOLD_MS);
    expect(hold.move(9, at(100, 100), HOLD_MS + 10)).toBeNull();
    expect(hold.move(1, at(5, 0), HOLD_MS + 20)).toEqual({ x: 5, y: 0 });
  });

  it('takes its hold time and slop as given', () => {
    const hold = new HoldGesture(200, 4);
    hold.press(1, at(0, 0), 0);
    expect(hold.move(1, at(5, 0), 50)).toBeNull();
    expect(hold.phase).toBe('page');
    hold.lift(1);
    hold.press(1, at(0, 0), 1000);
    expect(hold.tick(1200)).toBe(true);
  });
});
