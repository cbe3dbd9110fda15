// The few platform APIs @nvmc/core and @nvmc/scene may use: those every runtime they run in has (the
// browser, Node, workers). The packages' own tsconfig.json compiles them with no DOM and no Node types,
// so anything else — `window`, `document`, `fs`, `process` — is a type error there.

interface TextEncoder {
  encode(input?: string): Uint8Array;
}
declare var TextEncoder: { new (): TextEncoder };

interface TextDecoder {
  decode(input?: ArrayBufferView | ArrayBuffer, options?: { stream?: boolean }): string;
}
declare var TextDecoder: {
  new (label?: string, options?: { fatal?: boolean; ignoreBOM?: boolean }): TextDecoder;
};
