// Numbers in links and files: written so they read back as the very same double.

/** The shortest text that reads back as the same double ("-0" is written "0"). */
export function exactNumber(value: number): string {
  return Object.is(value, -0) ? '0' : String(value);
}
