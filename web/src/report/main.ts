// errand's evaluation report page: reads the data errand wrote into the page and draws it.
// Everything is inline (this script, Chart.js, the data), so a report opens from disk offline.
import { barChart, chartCount, colors } from './charts';
import { element, json, percent, seconds, section, table } from './dom';
import type { CompareModel, CompareRow, Failure, Model, Reason, RunModel, TypeRow } from './model';

function header(root: HTMLElement, title: string, lines: string[]): void {
  root.append(element('header', {}, element('h1', {}, title), ...lines.map((l) => element('div', { class: 'meta' }, l))));
}

function notes(parent: HTMLElement, list: string[], title = 'What this report cannot show'): void {
  if (!list || list.length === 0) return;
  const node = section(parent, title, 'notes');
  node.classList.add('notes');
  node.append(element('ul', {}, ...list.map((n) => element('li', {}, n))));
}

function figures(parent: HTMLElement, items: [string, string][]): void {
  parent.append(element('div', { class: 'figures' }, ...items.map(([label, value]) =>
    element('div', { class: 'figure' }, element('b', {}, value), label))));
}

function successByType(parent: HTMLElement, types: TypeRow[], title = 'Success by command type'): void {
  const node = section(parent, title, 'by-type');
  if (types.length === 0) {
    node.append('No command types in this run.');
    return;
  }
  barChart(node, {
    name: 'by-type', horizontal: true, stacked: true, labels: types.map((t) => `${t.type} (${percent(t.rate)})`),
    datasets: [
      { label: 'succeeded', data: types.map((t) => t.ok), backgroundColor: colors.ok },
      { label: 'failed', data: types.map((t) => t.total - t.ok), backgroundColor: colors.bad },
    ],
    xTitle: 'commands',
  });
  node.append(table(types, [
    { title: 'type', value: (t) => t.type },
    { title: 'ok', value: (t) => `${t.ok}`, numeric: true },
    { title: 'total', value: (t) => `${t.total}`, numeric: true },
    { title: 'rate', value: (t) => percent(t.rate), numeric: true },
  ]));
}

function simulatedTime(parent: HTMLElement, types: TypeRow[], hasOracle: boolean): void {
  const timed = types.filter((t) => t.p50 !== null && t.p50 !== undefined);
  if (timed.length === 0) return;
  const node = section(parent, hasOracle ? 'Simulated time per type, against the oracle' : 'Simulated time per type', 'sim-time');
  const datasets = [
    { label: 'p50', data: timed.map((t) => t.p50 ?? null), backgroundColor: colors.series[0] },
    { label: 'p95', data: timed.map((t) => t.p95 ?? null), backgroundColor: '#90caf9' },
  ];
  if (hasOracle) {
    datasets.push({ label: 'oracle p50', data: timed.map((t) => t.oracle_p50 ?? null), backgroundColor: colors.oracle });
    datasets.push({ label: 'oracle p95', data: timed.map((t) => t.oracle_p95 ?? null), backgroundColor: '#ffe082' });
  }
  barChart(node, { name: 'sim-time', labels: timed.map((t) => t.type), datasets, yTitle: 'simulated seconds' });
}

// Failure reasons, ranked; each opens the list of its failing commands.
function reasons(parent: HTMLElement, list: Reason[], failures: Failure[], show: (reason: Reason | null) => void): void {
  const node = section(parent, 'Failure reasons, ranked', 'reasons');
  if (list.length === 0) {
    node.append(failures.length === 0 ? 'Nothing failed.' : 'No reasons recorded.');
    return;
  }
  const top = list.slice(0, 25);
  barChart(node, {
    name: 'reasons', horizontal: true, labels: top.map((r) => r.reason),
    datasets: [{ label: 'failing commands', data: top.map((r) => r.count), backgroundColor: colors.bad }],
    onClick: (index) => show(top[index]),
  });
  const items = list.map((r) => {
    const link = element('a', { href: `#failures`, 'data-reason': r.reason }, `${r.count} × ${r.reason}`);
    link.addEventListener('click', (event) => { event.preventDefault(); show(r); });
    return element('li', {}, link);
  });
  node.append(element('ol', { class: 'reason-list' }, ...items));
}

function detailBlock(label: string, value: unknown): Node[] {
  const text = json(value);
  if (!text) return [];
  return [element('div', { class: 'label' }, label), element('pre', {}, text)];
}

// A failing command; its details are built when first opened, so 10 000 of them open quickly.
function failureItem(failure: Failure): HTMLElement {
  const title = [failure.id, failure.type ? `[${failure.type}]` : '', failure.voice ? `(${failure.voice})` : '',
    failure.text ? `“${failure.text}”` : ''].filter((s) => s).join(' ');
  const node = element('details', { class: 'failure', 'data-id': failure.id },
    element('summary', {}, element('b', {}, title), ' — ', element('span', { class: 'bad' }, failure.reason || failure.class)));
  let filled = false;
  node.addEventListener('toggle', () => {
    if (filled || !node.open) return;
    filled = true;
    const frames = failure.frames_total ? `${failure.frames_done ?? 0} of ${failure.frames_total} frames done` : '';
    const times = failure.sim_time !== undefined && failure.sim_time !== null
      ? `simulated ${seconds(failure.sim_time)}${failure.oracle_time ? ` (oracle ${seconds(failure.oracle_time)})` : ''}` : '';
    node.append(
      element('div', { class: 'label' }, [failure.cause ? `cause ${failure.cause}` : '', frames, times,
        failure.judged_from ? `judged from ${failure.judged_from}` : ''].filter((s) => s).join(' · ')),
      ...detailBlock('command', failure.text),
      ...detailBlock('heard', failure.heard ? `${failure.heard} (${failure.heard_by ?? ''})` : ''),
      ...detailBlock('word confidences', heardWords(failure)),
      ...detailBlock('asked back', failure.ask_back),
      ...detailBlock('parse (what the robot understood)', failure.parse),
      ...detailBlock('expected', failure.expected),
      ...detailBlock('checks', failure.checks),
      ...detailBlock('plan', failure.plan),
      ...detailBlock('event log', Array.isArray(failure.events) ? failure.events.join('\n') : failure.events),
    );
  });
  return node;
}

// The failing commands, a page at a time: a run of 10 000 commands may fail thousands, and the
// report must open at once.
const failuresPerPage = 200;

function failingCommands(parent: HTMLElement, failures: Failure[]): (reason: Reason | null) => void {
  const node = section(parent, `Failing commands (${failures.length})`, 'failures');
  const filter = element('div', { class: 'label', id: 'failure-filter' });
  const list = element('div', { id: 'failure-list' });
  const more = element('button', { id: 'more-failures', class: 'hidden' });
  node.append(filter, list, more);
  let shown: number[] = failures.map((_, index) => index);
  let drawn = 0;
  const drawMore = () => {
    const next = shown.slice(drawn, drawn + failuresPerPage);
    list.append(...next.map((index) => failureItem(failures[index])));
    drawn += next.length;
    more.textContent = `show ${Math.min(failuresPerPage, shown.length - drawn)} more of ${shown.length - drawn}`;
    more.classList.toggle('hidden', drawn >= shown.length);
  };
  more.addEventListener('click', drawMore);
  const show = (reason: Reason | null) => {
    shown = reason ? reason.failures : failures.map((_, index) => index);
    drawn = 0;
    list.replaceChildren();
    drawMore();
    filter.replaceChildren();
    if (reason) {
      const all = element('a', { href: '#failures' }, 'show all');
      all.addEventListener('click', (event) => { event.preventDefault(); show(null); });
      filter.append(`${reason.count} commands failing with “${reason.reason}” — `, all);
      node.scrollIntoView();
    }
  };
  show(null);
  return show;
}

function runMeta(model: RunModel): string[] {
  const lines = [`${model.source}`];
  const run = model.run ?? {};
  const shown = (key: string, value: unknown) => {
    if (key === 'seconds' && typeof value === 'number') return `ran ${value.toFixed(1)} s`;
    return `${key.replace(/_/g, ' ')} ${typeof value === 'object' ? JSON.stringify(value) : value}`;
  };
  const parts = Object.entries(run).map(([key, value]) => shown(key, value));
  if (parts.length) lines.push(parts.join(' · '));
  if (model.corpus) lines.push(`corpus ${model.corpus}`);
  return lines;
}

function drawRun(root: HTMLElement, model: RunModel): void {
  header(root, `errand ${model.kind} report`, runMeta(model));
  const main = element('main');
  root.append(main);
  notes(main, model.notes);
  const totals = model.totals;
  if (totals) {
    const overview = section(main, 'Overall', 'overall');
    figures(overview, [['commands', `${totals.total}`], ['succeeded', `${totals.ok}`], ['success rate', percent(totals.rate)]]);
  }
  if (model.kind === 'eval gpsr') return drawGpsr(main, model);
  if (model.kind === 'eval listen') drawVoices(main, model);
  if (model.types) successByType(main, model.types);
  if (model.types) simulatedTime(main, model.types, !!model.has_oracle);
  const failures = model.failures ?? [];
  if (model.reasons) {
    const holder = element('div');
    main.append(holder);
    const show = failingCommands(main, failures);
    reasons(holder, model.reasons, failures, show);
  }
}

// Each heard word with its confidence ("okay 0.20 · whats 1.00"), and how badly the spoken shapes
// fitted: what decided between acting, confirming a name and asking again.
function heardWords(failure: Failure): string {
  const words = (failure.words ?? []).map(([word, confidence]) => `${word} ${confidence.toFixed(2)}`).join(' · ');
  const misfit = failure.shapes_misfit !== undefined && failure.shapes_misfit !== null
    ? `shapes misfit ${failure.shapes_misfit.toFixed(1)} per frame` : '';
  return [words, misfit].filter((s) => s).join('\n');
}

function drawVoices(main: HTMLElement, model: RunModel): void {
  const voices = model.voices ?? [];
  if (voices.length === 0) return;
  const node = section(main, 'Word error rate and frame accuracy per voice and noise level', 'voices');
  const labels = voices.map((v) => `${v.voice}${v.noise_db !== null && v.noise_db !== undefined ? ` @ ${v.noise_db} dB` : ' (no noise)'}`);
  barChart(node, {
    name: 'voices', labels, percent: true,
    datasets: [
      { label: 'frame accuracy', data: voices.map((v) => v.frame_accuracy), backgroundColor: colors.ok },
      { label: 'word error rate', data: voices.map((v) => v.word_error_rate), backgroundColor: colors.bad },
    ],
  });
  node.append(table(voices.map((v, i) => ({ ...v, label: labels[i] })), [
    { title: 'voice', value: (v) => v.label },
    { title: 'commands', value: (v) => `${v.commands ?? '–'}`, numeric: true },
    { title: 'frames right', value: (v) => percent(v.frame_accuracy), numeric: true },
    // Issue 16's everyday goal: the requests to be served, without the refusals that are right by asking.
    { title: 'frames right of those to serve', value: (v) => (v.to_serve ? percent(v.served_accuracy) : '–'), numeric: true },
    { title: 'WER', value: (v) => percent(v.word_error_rate), numeric: true },
    { title: 'asked back', value: (v) => `${v.ask_backs ?? '–'}`, numeric: true },
    { title: 'acted on wrong frames', value: (v) => `${v.acted_on_wrong_frames ?? '–'}`, numeric: true },
    { title: 'refused or asked of those to refuse', value: (v) => (v.to_refuse ? `${v.refused_or_asked ?? 0} of ${v.to_refuse}` : '–'), numeric: true },
    { title: 'heard by the language model', value: (v) => `${v.heard_by_language_model ?? '–'}`, numeric: true },
    { title: 'real-time factor', value: (v) => (v.real_time_factor ?? 0).toFixed(3), numeric: true },
  ]));
}

function drawGpsr(main: HTMLElement, model: RunModel): void {
  const tests = model.tests ?? [];
  const scores = model.scores;
  if (scores) {
    const node = section(main, 'Scores', 'scores');
    figures(node, [['tests', `${scores.tests}`], ['mean', `${scores.mean?.toFixed(1) ?? '–'}`], ['p10', `${scores.p10 ?? '–'}`],
      ['worst', `${scores.worst ?? '–'}`], ['best', `${scores.best ?? '–'}`], ['max possible', `${scores.max_possible ?? '–'}`]]);
  }
  const scored = tests.filter((t) => t.score !== null);
  if (scored.length > 0) {
    const node = section(main, 'Distribution of test scores', 'distribution');
    const top = Math.max(scores?.max_possible ?? 0, ...scored.map((t) => t.score as number));
    const bins = 10;
    const width = top > 0 ? top / bins : 1;
    const counts = new Array(bins).fill(0);
    for (const t of scored) counts[Math.min(bins - 1, Math.floor((t.score as number) / width))] += 1;
    barChart(node, {
      name: 'distribution', labels: counts.map((_, i) => `${Math.round(i * width)}–${Math.round((i + 1) * width)}`),
      datasets: [{ label: 'tests', data: counts, backgroundColor: colors.series[0] }], xTitle: 'score', yTitle: 'tests',
    });
  }
  const lost = model.points_lost ?? [];
  if (lost.length > 0) {
    // Where the points went: the items the rulebook's sheet did not give, summed over the tests.
    const node = section(main, 'Points lost, by score item', 'lost');
    barChart(node, {
      name: 'lost', labels: lost.map((l) => l.item),
      datasets: [{ label: 'points lost', data: lost.map((l) => l.points), backgroundColor: colors.bad }],
      yTitle: 'points',
    });
    node.append(table(lost, [
      { title: 'item', value: (l) => l.item },
      { title: 'points lost', value: (l) => `${l.points}`, numeric: true },
      { title: 'tests losing some', value: (l) => `${l.tests}`, numeric: true },
    ], { id: 'lost-table' }));
  }
  const names = model.item_names ?? [];
  if (tests.length > 0) {
    const node = section(main, 'Score items per test', 'items');
    barChart(node, {
      name: 'items', stacked: true, labels: tests.map((t) => `test ${t.test}`),
      datasets: names.map((name, i) => ({ label: name, data: tests.map((t) => t.items?.[name] ?? 0),
        backgroundColor: colors.series[i % colors.series.length] })),
      yTitle: 'points',
    });
    node.append(table(tests, [
      { title: 'test', value: (t) => `${t.test}` },
      { title: 'score', value: (t) => `${t.score ?? '–'}`, numeric: true },
      ...names.map((name) => ({ title: name, value: (t: typeof tests[number]) => `${t.items?.[name] ?? ''}`, numeric: true })),
      { title: 'simulated', value: (t) => seconds(t.sim_time), numeric: true },
      { title: 'commands', value: (t) => (Array.isArray(t.commands) ? t.commands.map((c) => (typeof c === 'string' ? c : json(c))).join(' | ') : json(t.commands)) },
      { title: 'order carried out', value: (t) => (typeof t.order === 'string' ? `${t.interleaved ? 'interleaved: ' : ''}${t.order}` : '') },
      { title: 'why points were lost', value: (t) => (t.lost ?? []).join(' · ') },
    ], { id: 'tests' }));
  }
}

function sideLine(label: string, side: CompareModel['a']): string {
  const totals = side.totals;
  return `${label}: ${side.source}${totals ? ` — ${totals.ok} of ${totals.total} (${percent(totals.rate)})` : ''}`;
}

function changeTable(rows: CompareRow[], scored: boolean, id: string): HTMLElement {
  return table(rows, [
    { title: 'command', value: (r) => r.id },
    { title: 'type', value: (r) => r.type ?? '' },
    { title: 'text', value: (r) => r.text ?? '' },
    scored
      ? { title: 'A → B', value: (r) => `${r.a?.score ?? '–'} → ${r.b?.score ?? '–'}`, numeric: true }
      : { title: 'in A', value: (r) => (r.a ? (r.a.ok ? 'ok' : r.a.reason || r.a.class || 'failed') : 'not listed') },
    ...(scored ? [] : [{ title: 'in B', value: (r: CompareRow) => (r.b ? (r.b.ok ? 'ok' : r.b.reason || r.b.class || 'failed') : 'not listed') }]),
  ], { id });
}

function drawCompare(root: HTMLElement, model: CompareModel): void {
  header(root, `errand: ${model.of} compared`, [sideLine('A', model.a), sideLine('B', model.b)]);
  const main = element('main');
  root.append(main);
  notes(main, [...model.notes, ...model.a.notes.map((n) => `A: ${n}`), ...model.b.notes.map((n) => `B: ${n}`)]);
  const overview = section(main, 'Overall', 'overall');
  figures(overview, [['got better', `${model.better.length}`], ['got worse', `${model.worse.length}`],
    ['failing differently', `${model.changed.length}`], ['shared', `${model.shared}`],
    ['only in A', `${model.only_a.length}`], ['only in B', `${model.only_b.length}`]]);
  const types = model.types.filter((t) => t.a || t.b);
  if (types.length > 0) {
    const node = section(main, 'Success by command type, A against B', 'by-type');
    barChart(node, {
      name: 'by-type', horizontal: true, percent: true, labels: types.map((t) => t.type),
      datasets: [
        { label: 'A', data: types.map((t) => t.a?.rate ?? null), backgroundColor: colors.a },
        { label: 'B', data: types.map((t) => t.b?.rate ?? null), backgroundColor: colors.b },
      ],
    });
  }
  if (model.scores) {
    const node = section(main, 'Scores, A against B', 'scores');
    const keys = ['mean', 'p10', 'worst', 'best'] as const;
    barChart(node, {
      name: 'scores', labels: [...keys],
      datasets: [
        { label: 'A', data: keys.map((k) => model.scores?.a?.[k] ?? null), backgroundColor: colors.a },
        { label: 'B', data: keys.map((k) => model.scores?.b?.[k] ?? null), backgroundColor: colors.b },
      ],
    });
  }
  if (model.voices) {
    const node = section(main, 'Frame accuracy per voice, A against B', 'voices');
    const labels = [...new Set([...model.voices.a, ...model.voices.b].map((v) => v.voice))];
    barChart(node, {
      name: 'voices', percent: true, labels,
      datasets: [
        { label: 'A', data: labels.map((l) => model.voices?.a.find((v) => v.voice === l)?.frame_accuracy ?? null), backgroundColor: colors.a },
        { label: 'B', data: labels.map((l) => model.voices?.b.find((v) => v.voice === l)?.frame_accuracy ?? null), backgroundColor: colors.b },
      ],
    });
  }
  const scored = model.of === 'eval gpsr';
  section(main, `Got worse (${model.worse.length})`, 'worse').append(changeTable(model.worse, scored, 'worse-table'));
  section(main, `Got better (${model.better.length})`, 'better').append(changeTable(model.better, scored, 'better-table'));
  if (model.changed.length > 0) {
    section(main, `Failing in both, for another reason (${model.changed.length})`, 'changed').append(changeTable(model.changed, scored, 'changed-table'));
  }
  for (const [which, list] of [['A', model.only_a], ['B', model.only_b]] as const) {
    if (list.length === 0) continue;
    section(main, `Only in ${which} (${list.length})`, `only-${which.toLowerCase()}`).append(table(list, [
      { title: 'command', value: (r) => r.id }, { title: 'type', value: (r) => r.type ?? '' }, { title: 'text', value: (r) => r.text ?? '' },
    ]));
  }
}

function start(): void {
  const started = performance.now();
  const data = document.getElementById('errand-report-data');
  const root = document.getElementById('report');
  if (!data || !root) return;
  root.replaceChildren();
  try {
    const model = JSON.parse(data.textContent ?? '{}') as Model;
    if (model.kind === 'compare') drawCompare(root, model as CompareModel);
    else drawRun(root, model as RunModel);
  } catch (error) {
    root.append(element('main', {}, element('section', { class: 'notes' }, `This report could not be drawn: ${error}`)));
  }
  document.body.dataset.charts = `${chartCount()}`;
  document.body.dataset.drawMs = `${Math.round(performance.now() - started)}`;
  // Milliseconds from the start of navigation (opening the file) until the report is drawn.
  document.body.dataset.readyAt = `${Math.round(performance.now())}`;
  document.body.dataset.ready = 'true';
}

start();
