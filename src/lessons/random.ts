// Seeded randomness for the lessons' questions. A question is drawn from (scene seed, lesson):
// the same two give the same numbers (tests set the seed through setScene or the URL). Each
// answer moves the scene on to the next seed in a fixed sequence (nextSeed), so the next
// question has new numbers, and a reload or an undo cannot bring an answered question back.

export interface Random {
  /** Uniform in [0, 1). */
  next(): number;
  /** Uniform integer in [lo, hi], both included. */
  int(lo: number, hi: number): number;
  pick<T>(items: readonly T[]): T;
  sign(): 1 | -1;
  /** `items` in a random order (a new array). */
  shuffle<T>(items: readonly T[]): T[];
}

/** FNV-1a over the text: a well-mixed 32-bit start state for the generator. */
function hash32(text: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return h >>> 0;
}

/** mulberry32: small, fast, and plenty for picking question numbers (not for secrets). */
export function seededRandom(seed: number): Random {
  let state = seed >>> 0;
  const next = (): number => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
  const int = (lo: number, hi: number): number => lo + Math.floor(next() * (hi - lo + 1));
  return {
    next,
    int,
    pick: <T>(items: readonly T[]): T => items[int(0, items.length - 1)]!,
    sign: () => (next() < 0.5 ? -1 : 1),
    shuffle<T>(items: readonly T[]): T[] {
      const out = [...items];
      for (let i = out.length - 1; i > 0; i--) {
        const j = int(0, i);
        [out[i], out[j]] = [out[j]!, out[i]!];
      }
      return out;
    },
  };
}

/** The random stream of the question of lesson `lesson` under `seed`. */
export function questionRandom(seed: number, lesson: string): Random {
  return seededRandom(hash32(`${seed}:${lesson}`));
}

/** The seed after `seed`: where a lesson's questions go once one is answered. */
export function nextSeed(seed: number): number {
  return hash32(`next:${seed >>> 0}`);
}

/** A fresh seed for a lesson just opened (differs between students and openings). */
export function freshSeed(): number {
  const cryptoApi = globalThis.crypto;
  if (cryptoApi?.getRandomValues) return cryptoApi.getRandomValues(new Uint32Array(1))[0]!;
  return Math.floor(Math.random() * 4294967296);
}
