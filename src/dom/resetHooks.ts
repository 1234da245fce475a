// What window.gimbalLab.reset() asks of the parts that keep state of their own outside the
// store (a toggle's memory, a module-level choice): each registers how to go back to a fresh
// page's, and reset runs them after the store's reset.
const hooks: (() => void)[] = [];

/** Registers `hook`, run on every reset (window.gimbalLab.reset). */
export function onReset(hook: () => void): void {
  hooks.push(hook);
}

/** Runs every registered hook, in the order they were registered. */
export function runResetHooks(): void {
  for (const hook of hooks) hook();
}
