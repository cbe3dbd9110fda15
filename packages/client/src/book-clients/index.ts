/**
 * The clients written in the book's `NVMCClient` shape, by the name `?client=<name>` takes (the
 * file's name without `.ts`). Each entry loads the file and makes a fresh client object; `NvmcClientHost` runs it on the
 * session. To add one (docs/chapters.md, "Writing a client"): write `<name>.ts` in this folder
 * exporting a function that returns the client, and list it here. The tests run every client listed,
 * and fail when a client file of this folder is not listed.
 */
import type { NvmcClient } from '../nvmc-client';

/** Each client is loaded when a page asks for it (`import()`): the start bundle holds none of them. */
export const bookClients = {
  'chapter2-triangle': async () => (await import('./chapter2-triangle')).createTriangleClient(),
  'chapter3-top-view': async () => (await import('./chapter3-top-view')).createTopViewClient(),
  'chapter4-starter': async () => (await import('./chapter4-starter')).createChapter4Starter(),
} as const satisfies Record<string, () => Promise<NvmcClient>>;

export type BookClientName = keyof typeof bookClients;

export const bookClientNames = Object.keys(bookClients) as BookClientName[];

export function isBookClientName(name: string): name is BookClientName {
  return Object.hasOwn(bookClients, name);
}

/** The files of this folder that are not clients: the list, and the code that runs a client in the page. */
export const bookClientSupportFiles = ['index.ts', 'run-book-client.ts'] as const;
