// Where JSON.parse gave up, as a line: engines name the character position in their message
// ("… in JSON at position 42"); the line is counted from it.

export function jsonErrorLine(text: string, error: unknown): { line: number; message: string } {
  const message = error instanceof Error ? error.message : String(error);
  const match = /position (\d+)/.exec(message);
  const position = match ? Math.min(Number(match[1]), text.length) : text.length;
  let line = 1;
  for (let i = text.indexOf('\n'); i >= 0 && i < position; i = text.indexOf('\n', i + 1)) line++;
  return { line, message: message.replace(/^JSON\.parse: /, '') };
}
