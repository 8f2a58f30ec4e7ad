// The results panel: open an evaluation run (the JSON lines of `errand eval run --json`, or a
// report errand wrote with --report) and replay a failed command on the map: clicking it runs
// its text on the studio's simulated robot, whose path the map draws as the run goes.
// The replay runs in the studio's world, not in the referee's scenario of the evaluation.

export interface FailedCommand { id: string; text: string; reason: string; type: string }

// The failed commands of a run file, and what could not be read.
export function failedCommands(content: string): { failed: FailedCommand[]; total: number; problems: string[] } {
  const problems: string[] = [];
  const marker = content.indexOf('id="errand-report-data"');
  if (marker >= 0) {
    // A report: its data element holds the failures errand computed.
    const doc = new DOMParser().parseFromString(content, 'text/html');
    const data = doc.getElementById('errand-report-data')?.textContent ?? '';
    try {
      const model = JSON.parse(data) as { failures?: Partial<FailedCommand>[]; totals?: { total?: number } };
      const failed = (model.failures ?? []).map((f) => ({ id: String(f.id ?? ''), text: String(f.text ?? ''),
        reason: String(f.reason ?? ''), type: String(f.type ?? '') }));
      return { failed, total: model.totals?.total ?? failed.length, problems };
    } catch {
      return { failed: [], total: 0, problems: ['the report\'s data cannot be read'] };
    }
  }
  const failed: FailedCommand[] = [];
  let total = 0;
  content.split('\n').forEach((line, index) => {
    if (!line.trim()) return;
    let record: Record<string, unknown>;
    try {
      record = JSON.parse(line);
    } catch {
      problems.push(`line ${index + 1} is not JSON (cut short?)`);
      return;
    }
    if (typeof record !== 'object' || record === null || record.summary === true || typeof record.ok !== 'boolean') return;
    // A trivial line (nothing to do in its scenario) is left out of the figures, as eval run does.
    if (record.trivial === true) return;
    total += 1;
    if (!record.ok) {
      failed.push({ id: String(record.id ?? `line ${index + 1}`), text: typeof record.text === 'string' ? record.text : '',
        reason: String(record.reason ?? ''), type: String(record.type ?? '') });
    }
  });
  return { failed, total, problems };
}

export class ResultsPanel {
  private readonly summary: HTMLElement;
  private readonly list: HTMLOListElement;

  constructor(root: HTMLElement, private readonly replay: (text: string) => void) {
    this.summary = root.querySelector('#results-summary') as HTMLElement;
    this.list = root.querySelector('#results-list') as HTMLOListElement;
    const input = root.querySelector('#results-file') as HTMLInputElement;
    input.addEventListener('change', () => {
      const file = input.files?.[0];
      if (file) void file.text().then((content) => this.show(file.name, content));
    });
  }

  show(name: string, content: string): void {
    const { failed, total, problems } = failedCommands(content);
    this.summary.textContent = `${name}: ${failed.length} of ${total} commands failed${problems.length ? ` · ${problems.join(' · ')}` : ''}`;
    this.list.replaceChildren();
    for (const command of failed) {
      const item = document.createElement('li');
      item.dataset.id = command.id;
      const button = document.createElement('button');
      button.type = 'button';
      button.textContent = command.text ? `${command.id}: ${command.text}` : `${command.id} (no text recorded)`;
      button.title = command.text ? 'Replay this command on the map' : 'This run did not record the command text';
      button.disabled = !command.text;
      button.addEventListener('click', () => this.replay(command.text));
      const reason = document.createElement('div');
      reason.className = 'result-reason';
      reason.textContent = command.reason;
      item.append(button, reason);
      this.list.append(item);
    }
  }
}
