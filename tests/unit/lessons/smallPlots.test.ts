// @vitest-environment happy-dom
// The tables that became small plots: several-keys' speed against time (SLERP steps at the
// keys by exactly the speeds the question asks about, SQUAD does not) and NLERP's largest gap
// against the angle between the keys; each keeps its numbers as a table under the plot and is
// held back like the table it replaced.
import { describe, expect, it } from 'vitest';
import { fromAxisAngle, multiply, vec3 } from '../../../src/math';
import { createCommands } from '../../../src/model/commands';
import { Store } from '../../../src/model/store';
import { REGISTRY } from '../../../src/lessons/doc/registry';
import { speedCurve, speedsAround } from '../../../src/lessons/severalKeys';
import { gapCurve, worstLead } from '../../../src/lessons/nlerp';
import { smallPlot } from '../../../src/lessons/figures/smallPlot';

const DEG = Math.PI / 180;

/** From rest: 60° about x in 1 s, then 30° about the body's y in 2 s, then 90° about y in 1 s. */
function threeSegments() {
  const store = new Store();
  const commands = createCommands(store);
  const q1 = fromAxisAngle(vec3(1, 0, 0), 60 * DEG);
  const q2 = multiply(q1, fromAxisAngle(vec3(0, 1, 0), 30 * DEG));
  const q3 = multiply(q2, fromAxisAngle(vec3(0, 1, 0), 90 * DEG));
  commands.setScene({
    order: 'XYZ', frame: 'intrinsic', compare: ['slerp', 'squad'], time: 0,
    keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 1, q: q1 }, { time: 3, q: q2 }, { time: 4, q: q3 }],
  });
  return { store, commands };
}

describe('the several-keys speed plot', () => {
  it('draws SLERP constant on each segment at angle over duration, stepping at the keys', () => {
    const { store } = threeSegments();
    const scene = store.get().scene;
    const curve = speedCurve(scene, 'slerp');
    const on = (a: number, b: number) => curve.filter(([t]) => t >= a && t <= b).map(([, v]) => v);
    for (const v of on(0, 0.999)) expect(v).toBeCloseTo(60, 3);
    for (const v of on(1.001, 2.999)) expect(v).toBeCloseTo(15, 3);
    for (const v of on(3.001, 4)) expect(v).toBeCloseTo(90, 3);
    // At a key the curve has both values at the same time: the step, drawn as a step.
    expect(curve.filter(([t]) => t === 1).map(([, v]) => Math.round(v))).toEqual([60, 15]);
    expect(speedsAround(scene, 'slerp', 1).before).toBeCloseTo(60, 3);
    expect(speedsAround(scene, 'slerp', 1).after).toBeCloseTo(15, 3);
  });

  it('draws SQUAD without a step at the keys', () => {
    const { store } = threeSegments();
    const curve = speedCurve(store.get().scene, 'squad');
    for (const key of [1, 3]) {
      const [before, after] = curve.filter(([t]) => t === key).map(([, v]) => v);
      expect(Math.abs(before! - after!)).toBeLessThan(0.5);
    }
  });

  it('is held like the table it replaced, under its new name and its old one, and keeps the numbers as a table', () => {
    for (const name of ['key-speed-plot', 'key-jump-table', 'nlerp-error-plot', 'nlerp-error-table']) {
      expect(REGISTRY.figures.get(name)!.holds({})).toEqual(['interpolation']);
    }
    const { store, commands } = threeSegments();
    const widget = REGISTRY.figures.get('key-speed-plot')!.make({ commands }, {});
    document.body.replaceChildren(widget.element);
    widget.update(store.get());
    const picture = widget.element.querySelector('svg.small-plot-svg')!;
    const caption = widget.element.querySelector('figcaption')!;
    expect(picture.getAttribute('role')).toBe('img');
    expect(picture.getAttribute('aria-labelledby')).toBe(caption.id);
    expect(caption.textContent).toContain('key 2: 60 → 15°/s');
    expect(caption.textContent).toContain('key 3: 15 → 90°/s');
    const rows = [...widget.element.querySelectorAll('details table tbody tr')].map((r) => r.textContent);
    expect(rows).toHaveLength(2);
    expect(rows[0]).toContain('60.0 → 15.0');
    expect(widget.element.querySelector('details summary')!.textContent).toBe('The numbers');
    expect(widget.element.querySelectorAll('polyline')).toHaveLength(2);
  });

  it('says what to do with two keys', () => {
    const store = new Store();
    const commands = createCommands(store);
    commands.setScene({ keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2, euler: [90, 0, 0] }], time: 0 });
    const widget = REGISTRY.figures.get('key-speed-plot')!.make({ commands }, {});
    widget.update(store.get());
    expect(widget.element.querySelector('figcaption')!.textContent).toMatch(/add one/);
    expect(widget.element.querySelector('details tbody')!.textContent).toMatch(/add one/);
  });
});

describe('the NLERP gap plot', () => {
  it('runs from 0 at 0° to its largest at 180°, through the rows of its table', () => {
    const curve = gapCurve();
    expect(curve[0]).toEqual([0, 0]);
    expect(curve.at(-1)![0]).toBe(180);
    for (let i = 1; i < curve.length; i++) expect(curve[i]![1]).toBeGreaterThan(curve[i - 1]![1]);
    const store = new Store();
    const widget = REGISTRY.figures.get('nlerp-error-plot')!.make({ commands: createCommands(store) }, {});
    const cells = [...widget.element.querySelectorAll('details tbody tr')].map((r) => r.firstElementChild!.textContent);
    expect(cells).toEqual(['5°', '15°', '30°', '60°', '90°', '120°', '180°']);
    expect(widget.element.querySelectorAll('circle.small-plot-dot')).toHaveLength(7);
    expect(widget.element.querySelector('figcaption')!.textContent).toContain(`${worstLead(180).toFixed(1)}° at 180°`);
  });

  it('grows about eightfold when the angle doubles, as its caption says', () => {
    for (const t of [10, 30, 60]) expect(worstLead(2 * t) / worstLead(t)).toBeCloseTo(8, 0);
  });
});

describe('a small plot', () => {
  it('labels its ends and the y range, and replaces its rows on each draw', () => {
    const plot = smallPlot({ axisLabel: 'x', unit: ' u', legend: [{ className: 'a', label: 'A' }], tableCaption: 'T', columns: ['x', 'y'] });
    plot.draw({ series: [{ className: 'a', points: [[0, 0], [1, 4]] }], xEnds: ['0', '1'], caption: 'C', rows: [['0', '0'], ['1', '4']] });
    const texts = [...plot.element.querySelectorAll('svg text')].map((t) => t.textContent);
    expect(texts).toContain('4.00 u');
    expect(texts).toContain('0');
    expect(texts).toContain('1');
    plot.draw({ series: [{ className: 'a', points: [[0, 0], [1, 40]] }], xEnds: ['0', '1'], caption: 'D', rows: [['1', '40']] });
    expect(plot.element.querySelectorAll('tbody tr')).toHaveLength(1);
    expect(plot.element.querySelector('figcaption')!.textContent).toBe('D');
    expect(plot.element.querySelector('.small-plot-legend')!.textContent).toBe('A');
  });
});
