/// <reference types="vite/client" />

/** A part of a message catalogue (build/messagesPlugin.ts, src/i18n/parts.ts). */
declare module 'virtual:messages/*' {
  const messages: Readonly<Record<string, string>>;
  export default messages;
}

/** The built-in lessons' documents in one language, read and checked by the build (build/lessonDocumentsPlugin.ts). */
declare module 'virtual:lesson-documents/*' {
  const documents: readonly import('./lessons/doc/document').LessonDocument[];
  export default documents;
}
