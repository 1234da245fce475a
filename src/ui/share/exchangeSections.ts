// The Share panel's import and export sections, in a chunk of their own: the parsers and
// writers of every format are not needed for the first frame (src/ui/sharePanel.ts loads them
// right after start-up).
export { ExportSection } from './exportSection';
export { ImportSection } from './importSection';
