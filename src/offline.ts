// Registers the service worker that the production build generates (build/offlinePlugin.ts),
// so the app keeps working offline after the first visit. Not in development: the dev
// server's modules are not precached.
export function registerOffline(): void {
  if (!import.meta.env.PROD || !('serviceWorker' in navigator)) return;
  navigator.serviceWorker.register('./sw.js').catch((error: unknown) => {
    console.warn('Offline support is unavailable:', error);
  });
}
