// The command box: parse a command into frames, run it on the simulated robot, and follow the
// run's events live (plan, current step, progress, decisions, the robot's position, the report).
import { ApiError, followEvents, request, type StreamEvent } from './api';
import type { Point, Pose } from './types';

interface RunSummary { id: string; status: string; events_url: string }

export interface RobotState { pose: Pose; trail: Point[]; holding: string; room: string }

// What a judged run's verdict says of the scene (src/referee/scene.hpp): where the things and
// people the command is about really were, and where the robot looked and what it saw.
export interface Whereabouts { x: number; y: number; at: string; room: string }
export interface TruthMark { kind: 'object' | 'person'; id: string; name: string; before: Whereabouts | null; after: Whereabouts | null }
export interface LookMark { task: string; time: number; at: string; x: number; y: number; succeeded: boolean; saw: string }
export interface RefereeScene { truth: TruthMark[]; looked: LookMark[] }

// How to run a command again as an evaluation ran it (results.ts).
export interface JudgedReplay { expected?: unknown; seed: number; faults: string; scramble: boolean }

function element<K extends keyof HTMLElementTagNameMap>(tag: K, className = '', text = ''): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (className) node.className = className;
  if (text) node.textContent = text;
  return node;
}

function describeValue(value: unknown): string {
  if (typeof value === 'string') return value;
  if (Array.isArray(value)) return value.map(describeValue).join(' / ');
  if (value && typeof value === 'object') {
    return Object.entries(value as Record<string, unknown>)
      .map(([key, inner]) => `${key}: ${describeValue(inner)}`)
      .join(', ');
  }
  return String(value);
}

// One frame as a line: "navigate  to = kitchen".
function frameItem(frame: Record<string, unknown>): HTMLElement {
  const item = element('li');
  item.append(element('span', 'task', String(frame.task ?? '?')));
  for (const [key, value] of Object.entries(frame)) {
    if (key === 'task' || key === 'otherwise') continue;
    const slot = element('span', 'slot');
    slot.append(element('span', 'slot-name', key), element('span', 'slot-value', describeValue(value)));
    item.append(slot);
  }
  if (Array.isArray(frame.otherwise) && frame.otherwise.length > 0) {
    const otherwise = element('ol', 'otherwise');
    for (const alternative of frame.otherwise) otherwise.append(frameItem(alternative as Record<string, unknown>));
    item.append(element('div', 'otherwise-label', 'otherwise:'), otherwise);
  }
  return item;
}

export class CommandPanel {
  private readonly input: HTMLTextAreaElement;
  private readonly frames: HTMLElement;
  private readonly plan: HTMLOListElement;
  private readonly current: HTMLElement;
  private readonly log: HTMLOListElement;
  private readonly status: HTMLElement;
  private readonly runButton: HTMLButtonElement;
  private readonly stopButton: HTMLButtonElement;
  private readonly judge: HTMLInputElement;
  private readonly faults: HTMLSelectElement;
  private readonly verdict: HTMLElement;
  private run: RunSummary | null = null;
  private planSteps = new Map<number, HTMLLIElement>();
  robot: RobotState | null = null;
  highlight: string[] = [];
  refereeScene: RefereeScene | null = null;  // of the last judged run
  private replaying: JudgedReplay | null = null;

  constructor(root: HTMLElement, private readonly onUpdate: () => void, private readonly names: () => Map<string, string>) {
    this.input = root.querySelector('#command-text') as HTMLTextAreaElement;
    this.frames = root.querySelector('#frames') as HTMLElement;
    this.plan = root.querySelector('#plan') as HTMLOListElement;
    this.current = root.querySelector('#current-task') as HTMLElement;
    this.log = root.querySelector('#event-log') as HTMLOListElement;
    this.status = root.querySelector('#run-status') as HTMLElement;
    this.runButton = root.querySelector('#run-command') as HTMLButtonElement;
    this.stopButton = root.querySelector('#stop-command') as HTMLButtonElement;
    this.judge = root.querySelector('#judge-run') as HTMLInputElement;
    this.faults = root.querySelector('#run-faults') as HTMLSelectElement;
    this.verdict = root.querySelector('#verdict') as HTMLElement;
    (root.querySelector('#parse-command') as HTMLButtonElement).addEventListener('click', () => void this.parse());
    this.runButton.addEventListener('click', () => void this.start());
    this.stopButton.addEventListener('click', () => void this.stop());
    this.input.addEventListener('keydown', (event) => {
      if (event.key === 'Enter' && !event.shiftKey) {
        event.preventDefault();
        void this.start();
      }
    });
    for (const example of root.querySelectorAll<HTMLButtonElement>('[data-example]')) {
      example.addEventListener('click', () => { this.input.value = example.dataset.example ?? ''; this.input.focus(); });
    }
  }

  private text(): string | null {
    const text = this.input.value.trim();
    if (!text) {
      this.setStatus('Type a command first, e.g. "go to the kitchen".', 'error');
      return null;
    }
    return text;
  }

  private setStatus(text: string, kind: 'info' | 'error' | 'running' | 'done' = 'info'): void {
    this.status.textContent = text;
    this.status.dataset.kind = kind;
  }

  private showFrames(result: any): void {
    this.frames.replaceChildren();
    const steps: Record<string, unknown>[] = Array.isArray(result?.steps) ? result.steps : [];
    if (steps.length > 0) {
      const list = element('ol', 'frame-list');
      for (const step of steps) list.append(frameItem(step));
      this.frames.append(list);
    }
    if (result && result.ok === false) {
      this.frames.append(element('p', 'parse-error', result.error ?? result.question ?? 'the command was not understood'));
    }
    if (Array.isArray(result?.corrections)) {
      for (const correction of result.corrections) {
        this.frames.append(element('p', 'hint', `heard “${correction.heard}”, took it for “${correction.taken_for}”`));
      }
    }
  }

  async parse(): Promise<void> {
    const text = this.text();
    if (!text) return;
    try {
      const result = await request<any>('POST', '/api/parse', { text });
      this.showFrames(result);
      this.setStatus(result.ok ? `Understood: ${result.steps.length} step${result.steps.length === 1 ? '' : 's'}.` : 'Not understood.', result.ok ? 'info' : 'error');
    } catch (error) {
      this.setStatus((error as Error).message, 'error');
    }
  }

  async start(): Promise<void> {
    const text = this.text();
    if (!text) return;
    this.resetRun();
    try {
      const replay = this.replaying;
      this.replaying = null;
      const judged = replay
        ? { judge: true, seed: replay.seed, faults: replay.faults, scramble: replay.scramble, ...(replay.expected ? { expected: replay.expected } : {}) }
        : this.judge.checked ? { judge: true, faults: this.faults.value } : { faults: this.faults.value };
      this.run = await request<RunSummary>('POST', '/api/runs', { text, ...judged });
    } catch (error) {
      this.setStatus(error instanceof ApiError ? error.message : String(error), 'error');
      return;
    }
    this.setStatus(`Running “${text}”…`, 'running');
    this.runButton.disabled = true;
    this.stopButton.disabled = false;
    document.body.dataset.run = 'running';
    try {
      await followEvents(this.run.events_url, (event) => this.handle(event));
    } catch (error) {
      this.setStatus(`Lost the run's events: ${(error as Error).message}`, 'error');
    } finally {
      this.runButton.disabled = false;
      this.stopButton.disabled = true;
    }
  }

  // Runs a command given from elsewhere (a failed command of an evaluation, from the results);
  // with `replay`, judged in the scene its evaluation set (the same frames, seed and faults).
  async runText(text: string): Promise<void> {
    await this.replay(text);
  }

  async replay(text: string, replay?: JudgedReplay): Promise<void> {
    this.input.value = text;
    this.replaying = replay ?? null;
    await this.start();
  }

  async stop(): Promise<void> {
    if (!this.run) return;
    try {
      await request('POST', `/api/runs/${this.run.id}/cancel`);
    } catch (error) {
      this.setStatus((error as Error).message, 'error');
    }
  }

  private resetRun(): void {
    this.verdict.hidden = true;
    this.verdict.replaceChildren();
    delete document.body.dataset.verdict;
    this.plan.replaceChildren();
    this.log.replaceChildren();
    this.planSteps.clear();
    this.current.textContent = '—';
    this.robot = null;
    this.highlight = [];
    this.refereeScene = null;
    this.onUpdate();
  }

  // The referee's word on a judged run: solved or not, why, and each frame's check.
  private showVerdict(verdict: any): void {
    const kind = !verdict.judged ? 'unjudged' : verdict.solved ? 'solved' : 'failed';
    document.body.dataset.verdict = kind;
    this.verdict.dataset.verdict = kind;
    const from = verdict.judged_from === 'expected' ? 'the expected frames' : 'the robot\'s own parse';
    const headline = kind === 'solved' ? 'Referee: solved' : kind === 'failed' ? `Referee: failed (${verdict.cause})` : `Referee: not judged (${verdict.cause})`;
    this.verdict.replaceChildren(element('strong', '', headline), element('span', 'muted', ` · judged from ${from}, faults ${verdict.faults}${verdict.scramble ? ', scrambled home' : ''}`));
    if (verdict.reason) this.verdict.append(element('div', '', verdict.reason));
    const checks: any[] = Array.isArray(verdict.checks) ? verdict.checks : [];
    if (checks.length > 0) {
      const list = element('ul');
      for (const check of checks) {
        const state = !check.checked ? 'not checked' : check.done ? 'done' : 'not done';
        list.append(element('li', check.done ? 'check-done' : 'check-failed', `${check.frame}. ${check.task} ${check.what}: ${state}${check.failure ? ` (${check.failure})` : ''}`));
      }
      this.verdict.append(list);
    }
    this.verdict.hidden = false;
  }

  private logLine(event: StreamEvent, text: string): void {
    const item = element('li', `event event-${event.type}`);
    const time = typeof event.data?.time === 'number' ? `${event.data.time.toFixed(1)} s` : '';
    item.append(element('span', 'event-time', time), element('span', 'event-type', event.type.replace('_', ' ')), element('span', 'event-text', text));
    this.log.append(item);
    this.log.scrollTop = this.log.scrollHeight;
  }

  private handle(event: StreamEvent): void {
    const data = event.data ?? {};
    switch (event.type) {
      case 'parse':
        this.showFrames(data);
        break;
      case 'plan': {
        const item = element('li', 'plan-step');
        item.dataset.state = 'pending';
        item.append(element('span', 'plan-task', data.task ?? ''), element('span', 'plan-text', data.message ?? ''));
        item.append(element('div', 'progress'));
        this.plan.append(item);
        if (typeof data.step === 'number') this.planSteps.set(data.step, item);
        break;
      }
      case 'step_started': {
        const item = this.planSteps.get(data.step);
        if (item) item.dataset.state = 'running';
        this.current.textContent = data.message || data.task || '';
        this.highlight = Array.isArray(data.entities) ? data.entities : [];
        this.logLine(event, data.message ?? '');
        break;
      }
      case 'progress': {
        const bar = this.planSteps.get(data.step)?.querySelector<HTMLElement>('.progress');
        if (bar) bar.style.width = `${Math.round(100 * Math.min(1, Math.max(0, data.progress ?? 0)))}%`;
        if (data.message) this.current.textContent = data.message;
        break;
      }
      case 'step_done':
      case 'step_failed': {
        const item = this.planSteps.get(data.step);
        if (item) item.dataset.state = event.type === 'step_done' ? 'done' : 'failed';
        this.logLine(event, data.message ?? '');
        break;
      }
      case 'robot': {
        const pose = { x: data.x, y: data.y, yaw: data.yaw ?? 0 };
        const trail = this.robot?.trail ?? [];
        const last = trail[trail.length - 1];
        if (!last || Math.hypot(last.x - pose.x, last.y - pose.y) > 0.05) trail.push({ x: pose.x, y: pose.y });
        this.robot = { pose, trail, holding: this.names().get(data.holding) ?? data.holding ?? '', room: data.room ?? '' };
        break;
      }
      case 'end': {
        const status = data.status ?? 'finished';
        const report = data.report?.message ?? data.report?.summary ?? data.error ?? '';
        this.setStatus(`Run ${status}${report ? `: ${report}` : ''}`, status === 'finished' ? 'done' : 'error');
        this.current.textContent = status === 'finished' ? 'done' : status;
        document.body.dataset.run = status;
        this.highlight = [];
        this.logLine(event, status);
        if (data.report?.verdict) this.showVerdict(data.report.verdict);
        if (data.report?.verdict?.scene) this.refereeScene = data.report.verdict.scene as RefereeScene;
        break;
      }
      case 'schedule':
        // Several commands given at once (a line each): the order they were carried out in.
        this.logLine(event, `${data.commands} commands at once: ${data.order}`);
        break;
      default:
        this.logLine(event, data.message ?? describeValue(data));
    }
    this.onUpdate();
  }
}
