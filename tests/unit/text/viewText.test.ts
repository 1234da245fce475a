import { afterEach, describe, expect, it } from 'vitest';
import { setLocale } from '../../../src/i18n';
import { rigState, rigStateOf } from '../../../src/model/rigState';
import {
  directionText, keyRunsLabel, lineText, lockPassStep, lockPassText, noseText, plotsFull, plotsLive, rigFull, rigLive, ringGapDeg, sphereFull, sphereLive, stageFull, stageLive,
} from '../../../src/text/viewText';
import { sceneOf } from '../scenes';

const NOSE = { x: 1, y: 0, z: 0 };
/** A turn about z alone: every method takes the same great-circle arc. */
const YAW = sceneOf([[0, [0, 0, 0]], [2, [0, 0, 90]]], { compare: ['euler', 'slerp'] });
/** The default three keys: Euler angles take a detour. */
const THREE = sceneOf([[0, [0, 0, 0]], [2, [90, 60, 0]], [4, [-30, 10, 170]]]);

describe('directions in words', () => {
  it('names the nearest world axis, and how far off it is', () => {
    expect(directionText({ x: 0, y: -1, z: 0 })).toBe('−y');
    expect(directionText({ x: 0, y: Math.cos(0.2), z: Math.sin(0.2) })).toBe('11° from +y');
    expect(lineText({ x: 0, y: -1, z: 0 })).toBe('the y axis');
    expect(lineText({ x: 0, y: -Math.cos(0.2), z: Math.sin(0.2) })).toBe('a direction 11° from the y axis');
  });

  it('gives a nose heading and elevation', () => {
    expect(noseText({ x: 1, y: 0, z: 0 })).toBe('level, heading 0° (+x)');
    expect(noseText({ x: 0, y: Math.SQRT1_2, z: Math.SQRT1_2 })).toBe('45° up, heading 90° (45° from +y)');
    expect(noseText({ x: 0, y: 0, z: -1 })).toBe('90° down (−z)');
  });
});

describe('the rig in words', () => {
  it('says the angles, that no rings line up, and the weakest axis', () => {
    const text = rigLive(rigStateOf('XYZ', 'intrinsic', { angles: [10, 0, 20], locked: false }));
    expect(text).toMatch(
      /^Rig, intrinsic XYZ: a 10\.0°, b 0\.0°, c 20\.0°\. No two rings line up: the outer and inner ring axes are 90° from it; the body turns least easily about (the [xyz] axis|a direction \d+° from the [xyz] axis)\.$/,
    );
  });

  it('says which rings are aligned and which axis is lost in lock', () => {
    const rig = rigStateOf('XYZ', 'intrinsic', { angles: [0, 90, 0], locked: true });
    expect(ringGapDeg(rig)).toBeCloseTo(0, 6);
    const text = rigLive(rig);
    expect(text).toContain('Locked: the outer ring (a, about x) and the inner ring (c, about z) turn about the same axis, so only a + c counts');
    // With a = 0 and b = 90° the lost axis is the world z axis' partner: perpendicular to x, y and the inner axis.
    expect(text).toMatch(/the body cannot turn about (the [xyz] axis|a direction \d+° from the [xyz] axis) now\.$/);
    expect(rigFull(rig)).toContain('Lock comes at b = ±90°');
  });

  it('warns when nearly locked, and follows the gap to the lock', () => {
    const rig = rigStateOf('XYZ', 'intrinsic', { angles: [0, 85, 0], locked: false });
    expect(ringGapDeg(rig)).toBeCloseTo(5, 6);
    expect(rigLive(rig)).toContain('Nearly locked: the outer and inner ring axes are 5.0° from lining up');
    expect(lockPassText(rig, 1.5)).toBe('Passing near gimbal lock at 1.50 s: b is 85.0°, the outer and inner rings 5.0° from lining up.');
  });

  it('announces a pass near the lock once, with hysteresis', () => {
    const gaps = [30, 12, 9, 4, 0.5, 4, 10.5, 11, 9, 13, 9];
    let near = false;
    const entered: number[] = [];
    gaps.forEach((gap, i) => {
      const step = lockPassStep(near, gap);
      near = step.near;
      if (step.entered) entered.push(i);
    });
    // In at 9°; 10.5°, 11° and 9° are still the same pass; out at 13°, in again at 9°.
    expect(entered).toEqual([2, 10]);
  });

  it('describes a scene rig at the playhead', () => {
    expect(rigLive(rigState(THREE, 2))).toMatch(/^Rig, intrinsic XYZ: a 90\.0°, b 60\.0°, c 0\.0°\./);
  });
});

describe('the S³ view in words', () => {
  it('says the keys’ distances, where the playhead is, and that a single-axis turn takes the shortest way', () => {
    expect(sphereLive(YAW, 1)).toBe(
      'S³: 2 keys; from key to key the body turns 90° (K1 to K2). The playhead is between K1 and K2, 50 % of the way (1.00 s); ' +
        'there Euler angles is turned 45° from the identity (the centre), SLERP 45°, the two 0° apart. Path lengths against the shortest way: Euler angles 1.00×, SLERP 1.00×.',
    );
    const full = sphereFull(YAW, 0, 'stereographic', false);
    expect(full).toContain('Euler angles (orange) runs along the great-circle arcs from key to key, 90° of turning, the shortest way');
    expect(full).toContain('The two paths run together all the way.');
    expect(full).toContain('The playhead is at K1 (0.00 s)');
  });

  it('measures the Euler detour as a length ratio and says where it strays most', () => {
    const full = sphereFull(THREE, 3, 'ball', true);
    expect(full).toMatch(/Euler angles \(orange\) turns \d+°, a detour of 1\.\d\d× the shortest way; it strays most from K\d to K\d \(\d\.\d\d× that arc\)/);
    expect(full).toContain('SLERP (violet) runs along the great-circle arcs');
    expect(full).toMatch(/The two paths part most from K\d to K\d: \d+° apart at \d\.\d\d s\./);
    expect(full).toContain('w ≥ 0 ball');
    expect(full).toContain('Antipodes −q are shown, faint.');
    expect(sphereLive(THREE, 0)).not.toBe(sphereLive(THREE, 3));
  });
});

describe('the stage in words', () => {
  it('says where each nose points and how far apart the bodies are', () => {
    expect(stageLive(YAW, 2, NOSE)).toBe(
      'Stage at K2 (2.00 s): Euler angles: nose level, heading 90° (+y); SLERP: nose level, heading 90° (+y); the bodies are 0° apart.',
    );
    const mid = stageLive(THREE, 3, NOSE);
    expect(mid).toMatch(/the bodies are [1-9]\d*° apart\.$/);
    expect(stageFull(THREE, 3, NOSE, 'overlay')).toContain('overlaid with SLERP as a ghost');
  });
});

describe('the plots in words', () => {
  it('says peak speeds and when, the speed now, and where the speeds differ most', () => {
    const text = plotsLive(YAW, 1);
    expect(text).toBe(
      'Plots, playhead between K1 and K2, 50 % of the way (1.00 s): Euler angles steady at 45°/s, now 45°/s; SLERP steady at 45°/s, now 45°/s. ' +
        'The two speeds are the same all the way.',
    );
    expect(plotsLive(THREE, 1)).toMatch(/^Plots, playhead .*: Euler angles peaks at \d+°\/s at \d\.\d\d s, now \d+°\/s; SLERP /);
    expect(plotsLive(THREE, 1)).toMatch(/The speeds differ most at \d\.\d\d s \(from K\d to K\d\), by \d+°\/s\./);
  });

  it('names the near-lock stretches in full', () => {
    const locking = sceneOf([[0, [0, 0, 0]], [2, [0, 90, 0]], [4, [40, 20, 0]]]);
    expect(plotsFull(locking, 0)).toMatch(/The interpolated Euler angles come near gimbal lock \(b within 10° of ±90°\) from \d\.\d\d s to \d\.\d\d s/);
    expect(plotsFull(YAW, 0)).toContain('The interpolated Euler angles stay clear of gimbal lock.');
  });
});

describe('merged key labels', () => {
  it('writes runs of keys as ranges and counts what does not fit', () => {
    expect(keyRunsLabel('K', [0])).toBe('K1');
    expect(keyRunsLabel('K', [1, 0])).toBe('K1, K2');
    expect(keyRunsLabel('K', [0, 1, 2, 4])).toBe('K1–K3, K5');
    expect(keyRunsLabel('−K', [0, 2, 4, 6, 7, 8])).toBe('−K1, −K3, −K5 and 3 more');
  });
});

describe('many keys', () => {
  it('sum the key-to-key turns up as a range instead of listing them all', () => {
    const many = sceneOf(Array.from({ length: 12 }, (_, i) => [i, [0, 0, i * (10 + (i % 2) * 20)]] as [number, [number, number, number]]));
    const text = sphereLive(many, 0);
    expect(text).toMatch(/^S³: 12 keys; from key to key the body turns between \d+° and \d+°\. /);
  });
});

describe('the views in Spanish', () => {
  afterEach(() => setLocale('en'));

  it('says the same things in the field’s own terms, numbers with a decimal comma', () => {
    setLocale('es');
    const locked = rigLive(rigStateOf('XYZ', 'intrinsic', { angles: [0, 90, 0], locked: true }));
    expect(locked).toMatch(/^Cardán, XYZ intrínseco: a 0,0°; b 90,0°; c 0,0°\. Bloqueado: el anillo exterior \(a, en torno a x\) y el anillo interior \(c, en torno a z\) giran en torno al mismo eje, así que solo cuenta a \+ c/);
    expect(rigFull(rigStateOf('XYZ', 'intrinsic', { angles: [0, 85, 0], locked: false }))).toContain('El bloqueo de cardán llega en b = ±90°');
    expect(lockPassText(rigStateOf('XYZ', 'intrinsic', { angles: [0, 85, 0], locked: false }), 1.5)).toBe(
      'Pasando cerca del bloqueo de cardán a los 1,50 s: b vale 85,0°; a los anillos exterior e interior les faltan 5,0° para alinearse.',
    );
    expect(sphereLive(YAW, 1)).toBe(
      'S³: 2 claves; de clave a clave el cuerpo gira 90° (de K1 a K2). El cabezal está entre K1 y K2, al 50 % del tramo (1,00 s); ' +
        'allí Ángulos de Euler está girado 45° respecto de la identidad (el centro), SLERP 45°, y los dos distan 0°. ' +
        'Longitud de los caminos frente al más corto: Ángulos de Euler 1,00×; SLERP 1,00×.',
    );
    const full = sphereFull(THREE, 3, 'stereographic', false);
    expect(full).toContain('La vista S³ proyecta los cuaterniones unitarios estereográficamente');
    expect(full).toContain('3 fotogramas clave, de K1 a K3');
    expect(full).toMatch(/Ángulos de Euler \(naranja\) gira \d+°, un rodeo de 1,\d\d× el camino más corto/);
    expect(full).toContain('Los antípodas −q están ocultos.');
    expect(stageLive(YAW, 2, NOSE)).toBe(
      'Escenario en K2 (2,00 s): Ángulos de Euler: morro horizontal, rumbo 90° (+y); SLERP: morro horizontal, rumbo 90° (+y); los cuerpos distan 0°.',
    );
    expect(plotsLive(YAW, 1)).toContain('Ángulos de Euler constante a 45°/s, ahora 45°/s');
    expect(plotsFull(YAW, 0)).toContain('Los ángulos de Euler interpolados se mantienen lejos del bloqueo de cardán.');
  });
});
