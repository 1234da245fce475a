/// <reference types="vite/client" />

/** A part of a message catalogue (build/messagesPlugin.ts, src/i18n/parts.ts). */
declare module 'virtual:messages/*' {
  const messages: Readonly<Record<string, string>>;
  export default messages;
}
