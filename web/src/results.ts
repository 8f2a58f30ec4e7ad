// The results panel: open an evaluation run (the JSON lines of `errand eval run --json`, or a
// report errand wrote with --report) and replay a failed command on the map: clicking it runs
// its text on the studio's simulated robot, whose path the map draws as the run goes. A record
// that carries its line's seed (and expected frames) is replayed in the referee's scenario of
// the evaluation: the same scene, faults and scramble, so the map shows where the truth was and
// where the robot looked, as it happened in the evaluation (when the studio's world is the one
// evaluated).

export interface Replay { expected?: unknown; seed: number; faults: string; scramble: boolean }
export interface FailedCommand { id: string; text: string; reason: string; type: string; replay?: Replay }

// How the run was made, from its summary line or a report's run record.
export interface RunSettings { faults: string; scramble: boolean }

function replayOf(record: Record<string, unknown>, run: RunSettings): Replay | undefined {
  if (typeof record.seed !== 'number') return undefined;
  return { expected: record.expected ?? undefined, seed: record.seed, faults: run.faults, scramble: run.scramble };
}

function settingsOf(summary: Record<string, unknown> | null | undefined): RunSettings {
  const faults = typeof summary?.faults === 'string' && ['none', 'default', 'rough'].includes(summary.faults) ? summary.faults : 'none';
  return { faults, scramble: summary?.scramble !== false };
}

// The failed commands of a run file, and what could not be read.
export function failedCommands(content: string, given?: RunSettings): { failed: FailedCommand[]; total: number; problems: string[] } {
  const problems: string[] = [];
  const marker = content.indexOf('id="errand-report-data"');
  if (marker >= 0) {
    // A report: its data element holds the failures errand computed.
    const doc = new DOMParser().parseFromString(content, 'text/html');
    const data = doc.getElementById('errand-report-data')?.textContent ?? '';
    try {
      const model = JSON.parse(data) as { failures?: Record<string, unknown>[]; totals?: { total?: number }; run?: Record<string, unknown> };
      const run = given ?? settingsOf(model.run);
      const failed = (model.failures ?? []).map((f) => ({ id: String(f.id ?? ''), text: String(f.text ?? ''),
        reason: String(f.reason ?? ''), type: String(f.type ?? ''), replay: replayOf(f, run) }));
      return { failed, total: model.totals?.total ?? failed.length, problems };
    } catch {
      return { failed: [], total: 0, problems: ['the report\'s data cannot be read'] };
    }
  }
  const records: { record: Record<string, unknown>; line: number }[] = [];
  let summary: Record<string, unknown> | null = null;
  content.split('\n').forEach((line, index) => {
    if (!line.trim()) return;
    let record: Record<string, unknown>;
    try {
      record = JSON.parse(line);
    } catch {
      problems.push(`line ${index + 1} is not JSON (cut short?)`);
      return;
    }
    if (typeof record !== 'object' || record === null) return;
    if (record.summary === true) summary = record;
    else if (typeof record.ok === 'boolean') records.push({ record, line: index + 1 });
  });
  const run = given ?? settingsOf(summary);
  const failed: FailedCommand[] = [];
  let total = 0;
  for (const { record, line } of records) {
    // A trivial line (nothing to do in its scenario) is left out of the figures, as eval run does.
    if (record.trivial === true) continue;
    total += 1;
    if (!record.ok) {
      failed.push({ id: String(record.id ?? `line ${line}`), text: typeof record.text === 'string' ? record.text : '',
        reason: String(record.reason ?? ''), type: String(record.type ?? ''), replay: replayOf(record, run) });
    }
  }
  return { failed, total, problems };
}

export class ResultsPanel {
  private readonly summary: HTMLElement;
  private readonly list: HTMLOListElement;

  constructor(root: HTMLElement, private readonly replay: (command: FailedCommand) => void) {
    this.summary = root.querySelector('#results-summary') as HTMLElement;
    this.list = root.querySelector('#results-list') as HTMLOListElement;
    const input = root.querySelector('#results-file') as HTMLInputElement;
    input.addEventListener('change', () => {
      const file = input.files?.[0];
      if (file) void file.text().then((content) => this.show(file.name, content));
    });
  }

  // `settings`: how the run was made, when its content does not say (an evaluation still running).
  show(name: string, content: string, settings?: RunSettings): void {
    const { failed, total, problems } = failedCommands(content, settings);
    this.summary.textContent = `${name}: ${failed.length} of ${total} commands failed${problems.length ? ` · ${problems.join(' · ')}` : ''}`;
    this.list.replaceChildren();
    for (const command of failed) {
      const item = document.createElement('li');
      item.dataset.id = command.id;
      const button = document.createElement('button');
      button.type = 'button';
      button.textContent = command.text ? `${command.id}: ${command.text}` : `${command.id} (no text recorded)`;
      button.title = !command.text ? 'This run did not record the command text'
        : command.replay ? 'Replay this command on the map, in the scene the referee set for it' : 'Replay this command on the map';
      button.disabled = !command.text;
      button.addEventListener('click', () => this.replay(command));
      const reason = document.createElement('div');
      reason.className = 'result-reason';
      reason.textContent = command.reason;
      item.append(button, reason);
      this.list.append(item);
    }
  }
}
