/**
 * The path of a request target, or undefined when the target does not parse (`//[` is a valid
 * request line for Node's parser but not a URL): callers answer 400 instead of throwing.
 */
export function requestPath(target: string | undefined): string | undefined {
  try {
    return new URL(target ?? '/', 'http://localhost').pathname;
  } catch {
    return undefined;
  }
}
