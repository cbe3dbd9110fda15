/**
 * The one error a race file can produce (parsing, schema, geometry). Every issue names a JSON path
 * in the style `track.leftCurb`, `buildings[3].outline[2]` (in flat arrays the index is the point's:
 * a triple for curbs, a quadruple for outlines), or `$` for the file as a whole.
 */
export interface RaceIssue {
  path: string;
  message: string;
}

/** A race that cannot be loaded; `issues` lists every problem found, the message shows the first. */
export class RaceError extends Error {
  override name = 'RaceError';
  readonly issues: RaceIssue[];

  constructor(issues: RaceIssue[]) {
    const first = issues[0] ?? { path: '$', message: 'invalid race' };
    super(`race: ${first.path}: ${first.message}`);
    this.issues = issues;
  }
}

/**
 * `error: FILE: PATH: REASON`, one line per issue: how `nvmc validate` and the client's race-file
 * picker report a race file, word for word.
 */
export function raceIssueLines(file: string, issues: readonly RaceIssue[], kind = 'error'): string {
  return issues.map((issue) => `${kind}: ${file}: ${issue.path}: ${issue.message}\n`).join('');
}

/** A JSON path from its segments: `['buildings', 3, 'outline', 2]` → `buildings[3].outline[2]`. */
export function formatPath(segments: readonly PropertyKey[]): string {
  let path = '';
  for (const segment of segments) {
    if (typeof segment === 'number') path += `[${segment}]`;
    else path += path === '' ? String(segment) : `.${String(segment)}`;
  }
  return path === '' ? '$' : path;
}

/** Collects errors and warnings while a race is checked and built, so one pass reports them all. */
export class IssueCollector {
  readonly errors: RaceIssue[] = [];
  readonly warnings: RaceIssue[] = [];

  error(path: string, message: string): void {
    this.errors.push({ path, message });
  }

  warn(path: string, message: string): void {
    this.warnings.push({ path, message });
  }

  /** Throws a RaceError when any error was collected. */
  throwIfErrors(): void {
    if (this.errors.length > 0) throw new RaceError(this.errors);
  }
}
