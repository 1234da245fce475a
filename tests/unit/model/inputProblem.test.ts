// The model's input problems: English in the thrown RangeError/TypeError (the API's
// contract), the page's language where the UI says them.
import { afterEach, describe, expect, it } from 'vitest';
import { setLocale } from '../../../src/i18n';
import { errorText, problemOf, subjectText } from '../../../src/model/inputProblem';
import { applySceneInput } from '../../../src/model/sceneInput';
import { defaultScene } from '../../../src/model/scene';
import { sceneFromHash } from '../../../src/model/urlState';
import { fitAngle, angleRange } from '../../../src/model/angleRange';

afterEach(() => setLocale('en'));

const thrown = (input: unknown): unknown => {
  try {
    applySceneInput(input, defaultScene(), 0);
  } catch (error) {
    return error;
  }
  throw new Error('no error');
};

describe('input problems', () => {
  it('throw English RangeErrors and TypeErrors whatever the page language, and keep their code', () => {
    setLocale('es');
    const error = thrown({ keyframes: [{ time: 0, euler: [0, 0, 0] }, { time: 2e9, euler: [0, 0, 0] }] });
    expect(error).toBeInstanceOf(RangeError);
    expect((error as Error).message).toBe('keyframes[1].time must lie within ±1000000, got 2000000000');
    expect(problemOf(error)?.key).toBe('problem.within');
    expect(errorText(error)).toBe('el tiempo del fotograma clave 2 debe estar entre −1000000 y +1000000, no 2000000000');
    const type = thrown({ order: 3 });
    expect(type).toBeInstanceOf(TypeError);
    expect((type as Error).message).toBe('order must be a string such as "XYZ", got 3');
    expect((thrown({ keyframes: [{ time: 0, q: { w: 0, x: 0, y: 0, z: 0 } }] }) as Error).message).toBe(
      'keyframes[0].q: the zero quaternion is no rotation; give it a non-zero component',
    );
  });

  it('say the subject and the value in the page language', () => {
    setLocale('es');
    expect(subjectText('angle b')).toBe('el ángulo b');
    expect(subjectText('keyframe 2 Euler angles[1]')).toBe('los ángulos de Euler del fotograma clave 2[1]');
    expect(errorText(thrown({ keyframes: [0, 1] }))).toBe('el fotograma clave 1 debe ser un objeto {time, euler | q}, no 0');
    expect(errorText(thrown({ compare: ['euler'] }))).toBe('compare debe ser un par de métodos, no una lista de 1');
    expect(errorText(thrown({ keyframes: [{ time: 1.5, euler: [0, 0, 0] }, { time: 1, euler: [0, 0, 0] }] }))).toContain('el tiempo 1 de keyframes[1] no es posterior al tiempo 1,5');
  });

  it('read a broken link in the page language, English on an English page', () => {
    expect(sceneFromHash('#v=1&keys=0:0,0,x:1,0,0,0;1:0,0,0:1,0,0,0')).toEqual({ ok: false, error: 'keyframe 1 Euler angles[2] is not a number: “x”' });
    setLocale('es');
    expect(sceneFromHash('#v=2&keys=0:0,0,0:1,0,0,0')).toEqual({ ok: false, error: 'no es un enlace de Gimbal Lab de la versión 1' });
    expect(sceneFromHash('#v=1&keys=0:0,0,0:0,0,0,0;1:0,0,0:1,0,0,0')).toMatchObject({ ok: false, error: expect.stringContaining('el cuaternión nulo no es ninguna rotación') });
    expect(fitAngle(190.5, angleRange('XYZ', 0)).note).toBe('Llevado a -169,5°, el mismo giro dentro de −180° a 180°.');
  });
});
