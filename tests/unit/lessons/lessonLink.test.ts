// The lesson link codec: a round trip gives back the text, the size limit is kept on both
// sides, and any damage to a link comes back as an error in words, never a throw.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { setLocale, t } from '../../../src/i18n';
import {
  checksum, decodeLessonLink, encodeLessonLink, fromBase64Url, lessonLinkKind, MAX_LINK_CHARS, MAX_UNPACKED_CHARS, toBase64Url,
} from '../../../src/lessons/lessonLink';

const BASE = 'https://example.org/lab/index.html';
const LESSON = '---\nid: my-lesson\ntitle: Ein Versuch — ½ Drehung\n---\n\nText with $q v \\bar q$ and émojis 🎓.\n';

function hashOf(link: string): string {
  return link.slice(link.indexOf('#'));
}

async function linkTo(text: string, kind: 'lesson' | 'collection' = 'lesson'): Promise<string> {
  const encoded = await encodeLessonLink(kind, text, BASE);
  if (!encoded.ok) throw new Error(encoded.error);
  return encoded.link;
}

describe('the lesson link codec', () => {
  it('gives back the very text it packed, of either kind', async () => {
    for (const kind of ['lesson', 'collection'] as const) {
      const link = await linkTo(LESSON, kind);
      expect(link.startsWith(`${BASE}#${kind}=1.`)).toBe(true);
      expect(lessonLinkKind(hashOf(link))).toBe(kind);
      expect(await decodeLessonLink(hashOf(link))).toEqual({ ok: true, kind, text: LESSON });
    }
  });

  it('drops any hash the base address had', async () => {
    const encoded = await encodeLessonLink('lesson', LESSON, `${BASE}#v=1&order=XYZ`);
    expect(encoded.ok && encoded.link.split('#').length).toBe(2);
  });

  it('round-trips any text (property)', async () => {
    await fc.assert(
      fc.asyncProperty(fc.string({ unit: 'grapheme', maxLength: 400 }), async (text) => {
        const link = await linkTo(text);
        const decoded = await decodeLessonLink(hashOf(link));
        expect(decoded).toEqual({ ok: true, kind: 'lesson', text });
      }),
      { numRuns: 150 },
    );
  }, 60_000);

  it(`refuses to write a link longer than ${MAX_LINK_CHARS} characters and says how long it would be`, async () => {
    // Random text does not compress: about 8 000 characters of it cannot fit.
    const random = fc.sample(fc.string({ unit: 'binary-ascii', minLength: 9000, maxLength: 9000 }), { seed: 3, numRuns: 1 })[0]!;
    const encoded = await encodeLessonLink('lesson', random, BASE);
    expect(encoded.ok).toBe(false);
    if (!encoded.ok) {
      expect(encoded.length).toBeGreaterThan(MAX_LINK_CHARS);
      expect(encoded.error).toMatch(/characters long, more than the 8000 a link may have; share the lesson as a file instead/);
    }
  });

  it('refuses a text past the unpacked limit before packing it', async () => {
    const encoded = await encodeLessonLink('collection', 'a'.repeat(MAX_UNPACKED_CHARS + 1), BASE);
    expect(encoded).toMatchObject({ ok: false, error: expect.stringMatching(/more than a link carries/) });
  });

  it('refuses a link that unpacks past the limit (a small link of a huge text), without unpacking it all', async () => {
    const huge = 'x'.repeat(MAX_UNPACKED_CHARS * 4);
    const data = toBase64Url(new Uint8Array(await new Response(new Blob([huge]).stream().pipeThrough(new CompressionStream('deflate-raw'))).arrayBuffer()));
    expect(data.length).toBeLessThan(MAX_LINK_CHARS);
    const decoded = await decodeLessonLink(`#lesson=1.${checksum(huge)}.${data}`);
    expect(decoded).toEqual({
      ok: false, error: `the link unpacks to more than ${MAX_UNPACKED_CHARS} characters, more than a lesson may have`,
      problem: { code: 'unpacksTooLong', values: { kind: 'lesson', max: MAX_UNPACKED_CHARS } },
    });
  });

  it.each([
    ['a scene link', '#v=1&order=XYZ', /not a link to a lesson/],
    ['no parts', '#lesson=', /damaged: it should read lesson=1\.checksum\.data/],
    ['another version', '#lesson=2.00000000.AAAA', /version 2, and this Gimbal Lab reads version 1/],
    ['a bad checksum', '#lesson=1.xyz.AAAA', /checksum is not 8 hex digits/],
    ['data that is not base64url', '#lesson=1.00000000.ab+c/', /data is not base64url/],
    ['empty data', '#collection=1.00000000.', /data is not base64url/],
    ['data that does not inflate', '#lesson=1.00000000.____', /does not unpack/],
    ['a link past the limit', `#lesson=1.00000000.${'A'.repeat(MAX_LINK_CHARS)}`, /more than the 8000 a lesson link may have/],
  ])('refuses %s with a reason', async (_name, hash, reason) => {
    const decoded = await decodeLessonLink(hash);
    expect(decoded.ok).toBe(false);
    if (!decoded.ok) expect(decoded.error).toMatch(reason);
  });

  it('tells a link cut short, or with a character changed, as damaged', async () => {
    const hash = hashOf(await linkTo(LESSON.repeat(5)));
    const cut = await decodeLessonLink(hash.slice(0, hash.length - 7));
    expect(cut).toMatchObject({ ok: false, error: expect.stringMatching(/damaged/) });
    const at = hash.length - 20;
    const changed = hash.slice(0, at) + (hash[at] === 'A' ? 'B' : 'A') + hash.slice(at + 1);
    expect(await decodeLessonLink(changed)).toMatchObject({ ok: false, error: expect.stringMatching(/damaged/) });
  });

  it('never throws on any hash, and only accepts what it wrote (fuzz)', async () => {
    const good = hashOf(await linkTo(LESSON));
    await fc.assert(
      fc.asyncProperty(
        fc.oneof(
          fc.string({ maxLength: 200 }),
          fc.string({ unit: fc.constantFrom(...'ABCDEFabcdef0123456789-_.'), maxLength: 300 }).map((s) => `#lesson=1.${s}`),
          fc.tuple(fc.nat(good.length - 1), fc.string({ minLength: 1, maxLength: 1 })).map(([at, c]) => good.slice(0, at) + c + good.slice(at + 1)),
          fc.nat(good.length).map((n) => good.slice(0, n)),
        ),
        async (hash) => {
          const decoded = await decodeLessonLink(hash);
          if (decoded.ok) expect(decoded.text).toBe(LESSON);
          else expect(decoded.error.length).toBeGreaterThan(10);
        },
      ),
      { numRuns: 300 },
    );
  }, 60_000);

  it('reads base64url and nothing else', () => {
    expect(fromBase64Url(toBase64Url(new Uint8Array([0, 255, 62, 63, 1])))).toEqual(new Uint8Array([0, 255, 62, 63, 1]));
    expect(fromBase64Url('a+b=')).toBeNull();
    expect(fromBase64Url('abcde')).toBeNull();
  });
});

const ungrouped = (text: string) => text.replace(/(\d),(\d{3})/g, '$1$2');

describe('why a link cannot be read, in the page\'s language', () => {
  it('each problem is a code whose English message is the error, and whose Spanish one is another text', async () => {
    const link = await linkTo(LESSON);
    const hash = hashOf(link);
    const bad = [
      '#nothing', `#lesson=${'x'.repeat(MAX_LINK_CHARS + 1)}`, '#lesson=1.abc', '#lesson=9.00000000.abc', '#collection=1.xyz.abc',
      hash.replace(/\.([^.]*)$/, '.!!'), hash.replace(/\.([0-9a-f]{8})\./, '.00000000.'), hash.slice(0, hash.length - 7), '#lesson=1.00000000.AAAA',
    ];
    const codes = new Set<string>();
    for (const h of bad) {
      const decoded = await decodeLessonLink(h);
      expect(decoded.ok, h).toBe(false);
      if (decoded.ok) continue;
      codes.add(decoded.problem.code);
      const key = `authoring.link.${decoded.problem.code}` as const;
      // The same words (the page groups the digits of a long number: 8,001).
      expect(ungrouped(t(key, decoded.problem.values)), h).toBe(decoded.error);
      setLocale('es');
      try {
        expect(t(key, decoded.problem.values), h).not.toBe(decoded.error);
        expect(t(key, decoded.problem.values), h).toMatch(/enlace/);
      } finally {
        setLocale('en');
      }
    }
    expect(codes.size).toBeGreaterThanOrEqual(6);
    const long = await encodeLessonLink('lesson', 'x'.repeat(MAX_UNPACKED_CHARS + 1), BASE);
    expect(long.ok || ungrouped(t(`authoring.link.${long.problem.code}`, long.problem.values))).toBe(long.ok || long.error);
  });
});
