// A task whose rounds ask different kinds of question: round k asks kind k (the last kind
// for any round past the list), so a run through the task meets every kind once.
import type { Random } from '../random';
import type { Challenge } from '../types';

export type Maker = (random: Random, round: number) => Challenge;

export function byRound(...kinds: readonly Maker[]): Maker {
  if (kinds.length === 0) throw new RangeError('byRound needs at least one kind of question');
  return (random, round) => kinds[Math.max(0, Math.min(round, kinds.length - 1))]!(random, round);
}
