// What an import reports: success, or the reason in words and the line (1-based; 0 when the
// problem is not on a line, e.g. the file is too large); `where` names the place in a glTF (a
// JSON path, or "byte N" in a glb) when there is no line. window.gimbalLab.importText returns it.
export type ImportResult = { ok: true } | { ok: false; error: string; line: number; where?: string };
