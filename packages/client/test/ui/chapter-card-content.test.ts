import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { presets } from '../../src/settings/presets';
import { chapters, settingsShownIn, specOf } from '../../src/settings/settings';
import { chapterCardContent, chapterKeys, sourceLink } from '../../src/ui/chapter-card-content';

const repoRoot = join(import.meta.dirname, '..', '..', '..', '..');

describe("the chapter card's content", () => {
  it('lists, for every preset, its title, book client, sections, switches and files that exist', () => {
    for (const chapter of chapters) {
      const content = chapterCardContent(chapter);
      expect(content.title).toBe(presets[chapter].title);
      expect(content.bookClients).toBe(presets[chapter].bookClients);
      expect(content.sections.length, `chapter ${chapter}'s sections`).toBeGreaterThan(0);
      expect(content.switches.map((s) => s.label)).toEqual(
        settingsShownIn(chapter).map((name) => specOf(name).label),
      );
      for (const path of content.sources)
        expect(existsSync(join(repoRoot, path)), `chapter ${chapter}: ${path}`).toBe(true);
    }
  });

  it('cites real section numbers or a chapter, never a placeholder', () => {
    const texts = chapters.flatMap((chapter) => [
      ...presets[chapter].sections,
      presets[chapter].bookClients,
      ...chapterCardContent(chapter).switches.map((s) => s.help),
    ]);
    for (const text of texts) {
      expect(text, text).not.toMatch(/§|\b\d+\.x\b/);
    }
    // A section is cited as "n.n[.n] Title" or as "chapter n".
    for (const chapter of chapters)
      for (const section of presets[chapter].sections)
        expect(section).toMatch(/^(\d+(\.\d+)+ [A-Z]|chapter \d)/);
  });

  it("names the observer's T and the photographer's L from chapter 4 on, and the card's own C", () => {
    const keysOf = (chapter: (typeof chapters)[number]) => chapterKeys(chapter).map((k) => k.keys);
    expect(keysOf('4')).toEqual(expect.arrayContaining(['T', 'L / U', '1–6', 'C']));
    expect(keysOf('5')).toEqual(expect.arrayContaining(['T', 'L / U']));
    expect(keysOf('3')).not.toContain('T');
    expect(keysOf('2')).toContain('C');
  });

  it('links the files to a repository viewer when one is configured, else shows the paths', () => {
    expect(sourceLink('', 'packages/client/src/app.ts')).toBeNull();
    expect(sourceLink('https://example.org/nvmc/blob/main/', 'packages/client/src/app.ts')).toBe(
      'https://example.org/nvmc/blob/main/packages/client/src/app.ts',
    );
    expect(sourceLink('https://example.org/nvmc/blob/main', 'packages/core/src/')).toBe(
      'https://example.org/nvmc/blob/main/packages/core/src/',
    );
  });
});
