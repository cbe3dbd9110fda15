/**
 * True in development builds (`npm run dev`, the unit tests) and false in the production bundle, where
 * Vite replaces `import.meta.env.DEV` with a constant. Checks that cost time or that only help while
 * writing a shader (an unknown uniform is an error) run only here.
 */
export const developmentBuild: boolean = import.meta.env?.DEV ?? false;
