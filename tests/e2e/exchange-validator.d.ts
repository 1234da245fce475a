// The Khronos glTF validator (npm gltf-validator) ships JavaScript only; the part the
// exchange tests use, as its README documents it.
declare module 'gltf-validator' {
  interface ValidationOptions {
    uri?: string;
    format?: 'glb' | 'gltf';
    maxIssues?: number;
    writeTimestamp?: boolean;
    ignoredIssues?: string[];
  }
  interface ValidationReport {
    issues: {
      numErrors: number;
      numWarnings: number;
      numInfos: number;
      numHints: number;
      messages: { code: string; message: string; severity: number; pointer?: string; offset?: number }[];
    };
  }
  export function validateBytes(data: Uint8Array, options?: ValidationOptions): Promise<ValidationReport>;
  export function validateString(json: string, options?: ValidationOptions): Promise<ValidationReport>;
  export const version: string;
  const validator: { validateBytes: typeof validateBytes; validateString: typeof validateString; version: string };
  export default validator;
}
