// The body every export carries: a small airplane built from boxes, cones, a cylinder and a
// sphere, so VRML, X3D and glTF can all draw it with their own primitives. It follows the
// lab's body frame (src/views/bodyModel.ts): nose along +x, fin up along +z, left wing +y,
// about 2 units nose to tail; a simpler stand-in with the same clear nose and fin.

export type PartColor = 'paint' | 'nose' | 'wing' | 'canopy';

interface PartBase {
  /** Names the part in the exported file: "<body> <name>". */
  readonly name: string;
  /** Centre in the body frame. */
  readonly position: readonly [number, number, number];
  readonly color: PartColor;
}

export type BodyPart =
  | (PartBase & { readonly shape: 'box'; readonly size: readonly [number, number, number] })
  /** Cones and cylinders lie along +x (a cone's tip towards +x). */
  | (PartBase & { readonly shape: 'cone' | 'cylinder'; readonly radius: number; readonly height: number })
  | (PartBase & { readonly shape: 'sphere'; readonly radius: number });

export const BODY_PARTS: readonly BodyPart[] = [
  { name: 'fuselage', shape: 'cylinder', radius: 0.15, height: 1.45, position: [-0.1, 0, 0], color: 'paint' },
  { name: 'nose', shape: 'cone', radius: 0.15, height: 0.5, position: [0.875, 0, 0], color: 'nose' },
  { name: 'canopy', shape: 'sphere', radius: 0.11, position: [0.38, 0, 0.1], color: 'canopy' },
  { name: 'wing', shape: 'box', size: [0.45, 1.7, 0.045], position: [-0.02, 0, 0], color: 'wing' },
  { name: 'tailplane', shape: 'box', size: [0.28, 0.72, 0.035], position: [-0.8, 0, 0.02], color: 'wing' },
  { name: 'fin', shape: 'box', size: [0.36, 0.04, 0.45], position: [-0.78, 0, 0.27], color: 'paint' },
  { name: 'fin tip', shape: 'box', size: [0.16, 0.05, 0.07], position: [-0.88, 0, 0.5], color: 'nose' },
];

/** The nose's tip and the fin's top, in the body frame: what tests and viewers check directions by. */
export const NOSE_TIP = [1.125, 0, 0] as const;
export const FIN_TOP = [-0.88, 0, 0.535] as const;

/** sRGB colours (0…1) of the fixed parts; 'paint' is the method's colour. */
export const PART_COLORS: Readonly<Record<Exclude<PartColor, 'paint'>, number>> = {
  nose: 0xff6fa5,
  wing: 0xb3bfcc,
  canopy: 0x1d3550,
};

export function rgb(color: number): [number, number, number] {
  return [((color >> 16) & 255) / 255, ((color >> 8) & 255) / 255, (color & 255) / 255];
}
