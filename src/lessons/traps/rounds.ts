// A task whose rounds ask different kinds of question: round k asks kind k (the last kind
// for any round past the list), so a run through the task meets every kind once.
import type { Generator } from '../types';

export function byRound(...kinds: readonly Generator[]): Generator {
  if (kinds.length === 0) throw new RangeError('byRound needs at least one kind of question');
  return (random, round, preset) => kinds[Math.max(0, Math.min(round, kinds.length - 1))]!(random, round, preset);
}
