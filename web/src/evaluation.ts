// Evaluations from the studio: a corpus file read from disk, sent to POST /api/evaluations and
// run on the server as `errand eval run` runs it, while the page polls its progress (done /
// total, rate, elapsed, ETA, the share solved so far). The failed commands appear in the results
// list as they come, ready to replay; when it ends, the run can be saved as JSON lines for
// `errand eval report` or `errand eval compare`.
import { ApiError, request } from './api';
import type { RunSettings } from './results';

export interface EvaluationStatus {
  id: string; name: string; status: 'running' | 'finished' | 'cancelled' | 'failed';
  done: number; total: number; ok: number; judged: number; rate: number | null;
  elapsed: number; per_second: number; eta: number | null;
  records: Record<string, unknown>[]; next: number; summary?: Record<string, unknown>; error?: string;
  settings?: { faults?: string; scramble?: boolean; seed?: number };
}

const pollInterval = 400;  // ms: a few times a second, as the command line's progress

export function duration(seconds: number): string {
  const whole = Math.max(0, Math.round(seconds));
  const h = Math.floor(whole / 3600);
  const m = Math.floor((whole % 3600) / 60);
  const s = String(whole % 60).padStart(2, '0');
  return h > 0 ? `${h}:${String(m).padStart(2, '0')}:${s}` : `${m}:${s}`;
}

// "37/168 · 22.0 %  ·  12.3/s  ·  elapsed 0:03  ·  ETA 0:10  ·  solved 94.6 %", as the terminal's line.
export function progressLine(status: EvaluationStatus): string {
  const parts = [`${status.done}/${status.total}`];
  if (status.total > 0) parts[0] += ` · ${((100 * status.done) / status.total).toFixed(1)} %`;
  parts.push(`${status.per_second >= 10 ? status.per_second.toFixed(0) : status.per_second.toFixed(2)}/s`);
  parts.push(`elapsed ${duration(status.elapsed)}`);
  if (status.status === 'running') parts.push(`ETA ${status.eta === null ? '?' : duration(status.eta)}`);
  if (status.rate !== null) parts.push(`solved ${(100 * status.rate).toFixed(1)} %`);
  return parts.join('  ·  ');
}

export class EvaluationPanel {
  private readonly file: HTMLInputElement;
  private readonly faults: HTMLSelectElement;
  private readonly seed: HTMLInputElement;
  private readonly startButton: HTMLButtonElement;
  private readonly stopButton: HTMLButtonElement;
  private readonly bar: HTMLProgressElement;
  private readonly status: HTMLElement;
  private readonly download: HTMLAnchorElement;
  private records: Record<string, unknown>[] = [];
  private current: string | null = null;
  private settings: RunSettings | undefined;
  private timer: number | undefined;
  private failedPolls = 0;

  // `show` receives the run so far as JSON lines (the results panel lists its failures).
  // `settings`: how the run was made when this page started it; undefined: the run's summary says.
  constructor(root: HTMLElement, private readonly show: (name: string, jsonLines: string, settings?: RunSettings) => void) {
    this.file = root.querySelector('#eval-corpus') as HTMLInputElement;
    this.faults = root.querySelector('#eval-faults') as HTMLSelectElement;
    this.seed = root.querySelector('#eval-seed') as HTMLInputElement;
    this.startButton = root.querySelector('#eval-start') as HTMLButtonElement;
    this.stopButton = root.querySelector('#eval-stop') as HTMLButtonElement;
    this.bar = root.querySelector('#eval-progress') as HTMLProgressElement;
    this.status = root.querySelector('#eval-status') as HTMLElement;
    this.download = root.querySelector('#eval-download') as HTMLAnchorElement;
    this.startButton.addEventListener('click', () => void this.start());
    this.stopButton.addEventListener('click', () => void this.stop());
  }

  disable(why: string): void {
    this.startButton.disabled = true;
    this.say(why, 'error');
  }

  async start(): Promise<void> {
    const file = this.file.files?.[0];
    if (!file) {
      this.say('Choose a corpus file (JSON lines with text and expected frames) first.', 'error');
      return;
    }
    const seed = Number(this.seed.value || '1');
    if (!Number.isInteger(seed) || seed < 0) {
      this.say('The seed must be a whole number of 0 or more.', 'error');
      return;
    }
    this.records = [];
    this.download.hidden = true;
    this.startButton.disabled = true;
    try {
      const corpus = await file.text();
      this.settings = { faults: this.faults.value, scramble: true };
      this.failedPolls = 0;
      const started = await request<EvaluationStatus>('POST', '/api/evaluations',
        { corpus, name: file.name, faults: this.settings.faults, scramble: this.settings.scramble, seed });
      this.current = started.id;
      this.stopButton.disabled = false;
      document.body.dataset.evaluation = 'running';
      this.update(started);
      this.schedule();
    } catch (error) {
      this.startButton.disabled = false;
      const running = error instanceof ApiError && error.status === 409 ? error.body.evaluation : undefined;
      if (typeof running === 'string') {
        // One runs already (this page was reloaded, or another tab started it): follow that one,
        // so it can be watched and stopped from here.
        this.say(`${(error as Error).message}: following it.`, 'running');
        this.follow(running);
        return;
      }
      this.say(`Cannot start the evaluation: ${(error as Error).message}`, 'error');
    }
  }

  private follow(id: string): void {
    this.current = id;
    this.settings = undefined;  // started elsewhere: its status says how it runs
    this.failedPolls = 0;
    this.records = [];
    this.startButton.disabled = true;
    this.stopButton.disabled = false;
    document.body.dataset.evaluation = 'running';
    this.schedule();
  }

  async stop(): Promise<void> {
    if (!this.current) return;
    this.stopButton.disabled = true;
    try {
      await request('POST', `/api/evaluations/${this.current}/cancel`);
    } catch (error) {
      this.say(`Cannot stop the evaluation: ${(error as Error).message}`, 'error');
    }
  }

  private schedule(after = pollInterval): void {
    window.clearTimeout(this.timer);
    this.timer = window.setTimeout(() => void this.poll(), after);
  }

  private async poll(): Promise<void> {
    if (!this.current) return;
    try {
      const status = await request<EvaluationStatus>('GET', `/api/evaluations/${this.current}?since=${this.records.length}`);
      this.failedPolls = 0;
      this.update(status);
      // More records than one answer holds: ask again at once.
      if (status.status === 'running' || status.next < status.done) this.schedule(status.next < status.done ? 0 : pollInterval);
    } catch (error) {
      // The studio restarted (the evaluation is gone: 404), or it did not answer this once.
      const gone = error instanceof ApiError && error.status === 404;
      if (!gone && ++this.failedPolls < 10) {
        this.schedule();
        return;
      }
      this.finish('failed');
      this.say(`Lost the evaluation: ${(error as Error).message}`, 'error');
    }
  }

  private update(status: EvaluationStatus): void {
    this.records.push(...status.records);
    if (!this.settings && typeof status.settings?.faults === 'string') {
      this.settings = { faults: status.settings.faults, scramble: status.settings.scramble !== false };
    }
    this.bar.hidden = false;
    this.bar.max = Math.max(status.total, 1);
    this.bar.value = status.done;
    const complete = status.status !== 'running' && status.next >= status.done;
    const lines = this.jsonLines(complete ? status.summary : undefined);
    if (status.records.length > 0 || complete) this.show(status.name, lines, this.settings);
    if (status.status === 'running' || status.next < status.done) {
      this.say(`Evaluating ${status.name}: ${progressLine(status)}`, 'running');
      return;
    }
    const solved = status.rate === null ? '' : `, ${status.ok} of ${status.judged} solved (${(100 * status.rate).toFixed(1)} %)`;
    const ended = status.status === 'finished' ? 'Evaluated' : status.status === 'cancelled' ? 'Stopped' : 'Failed';
    this.say(`${ended} ${status.name}: ${status.done} of ${status.total} commands${solved} in ${duration(status.elapsed)}` +
      `${status.error ? ` — ${status.error}` : ''}`, status.status === 'failed' ? 'error' : 'done');
    this.offerDownload(status.name, lines);
    this.finish(status.status);
  }

  private jsonLines(summary?: Record<string, unknown>): string {
    const lines = this.records.map((r) => JSON.stringify(r));
    if (summary) lines.push(JSON.stringify(summary));
    return `${lines.join('\n')}\n`;
  }

  private offerDownload(name: string, lines: string): void {
    if (this.download.href) URL.revokeObjectURL(this.download.href);
    this.download.href = URL.createObjectURL(new Blob([lines], { type: 'application/jsonl' }));
    this.download.download = `${name.replace(/\.jsonl?$/, '')}-evaluation.jsonl`;
    this.download.hidden = false;
  }

  private finish(state: string): void {
    window.clearTimeout(this.timer);
    this.current = null;
    this.startButton.disabled = false;
    this.stopButton.disabled = true;
    document.body.dataset.evaluation = state;
  }

  private say(text: string, kind: string): void {
    this.status.textContent = text;
    this.status.dataset.kind = kind;
  }
}
