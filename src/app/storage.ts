// The browser's local storage, when it is there: it may be missing or refuse access
// (storage switched off, a sandboxed frame, private modes), and then the app keeps working
// from memory alone.
export function localStore(): Storage | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null;
  }
}

/** Reads a key; null when absent or unreadable. Never throws. */
export function readItem(storage: Storage | null, key: string): string | null {
  try {
    return storage?.getItem(key) ?? null;
  } catch {
    return null;
  }
}

/** Writes a key; false when the storage refused (full, or unavailable). Never throws. */
export function writeItem(storage: Storage | null, key: string, value: string): boolean {
  try {
    storage?.setItem(key, value);
    return storage !== null;
  } catch {
    return false;
  }
}
