/// <reference types="vite/client" />
// Vite's types: `import.meta.env.DEV` (development builds) and `*.glsl?raw` imports as strings.
