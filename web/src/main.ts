// errand studio: annotate a world's semantic map and watch the robot carry out commands.
import { ApiError, fetchImage, request } from './api';
import { CommandPanel } from './commands';
import { EvaluationPanel } from './evaluation';
import { ResultsPanel } from './results';
import { Editor, type Tool } from './editor';
import { Inspector } from './inspector';
import { Interaction } from './interaction';
import type { Category, Diagnostic, MapInfo, Selection, WorldBody } from './types';
import { MapView, type LayerName, type Scene } from './view';
import { acceptAllRooms, mergeRooms, placeUnplaced, splitRoom, type SplitAnswer } from './rooms';
import { UnplacedPanel } from './unplaced';
import type { Point, Suggestion } from './types';

function byId<T extends HTMLElement>(id: string): T {
  const node = document.getElementById(id);
  if (!node) throw new Error(`the page has no #${id}`);
  return node as T;
}

const editor = new Editor();
const view = new MapView(byId<HTMLCanvasElement>('map'));
const inspector = new Inspector(byId('inspector'), editor);
const visible: Record<LayerName, boolean> = { map: true, room: true, door: true, location: true, object: true, person: true, labels: true };
const banner = byId('banner');
const saveButton = byId<HTMLButtonElement>('save');
const undoButton = byId<HTMLButtonElement>('undo');
const redoButton = byId<HTMLButtonElement>('redo');
const revisionLabel = byId('revision');
const problems = byId('problems');
const coordinates = byId('coordinates');

const commands = new CommandPanel(byId('commands'), () => requestDraw(), () => {
  const names = new Map<string, string>();
  for (const object of editor.layers.objects) names.set(object.id, object.name || object.id);
  return names;
});

function scene(): Scene {
  const severities = editor.severities();
  return {
    layers: editor.layers,
    visible,
    selection: editor.selection,
    hover: interaction.hover,
    problems: severities,
    draft: interaction.draft,
    cursor: interaction.cursor,
    brush: editor.tool === 'paint-wall' || editor.tool === 'paint-free' ? interaction.brushRadius : null,
    robot: commands.robot,
    highlight: commands.highlight,
    referee: commands.refereeScene,
  };
}

const interaction = new Interaction(view, editor, scene, () => requestDraw(), (text) => { coordinates.textContent = text; });
const unplacedPanel = new UnplacedPanel(byId('home-panel'), byId('unplaced-list'), editor);
const acceptAllButton = byId<HTMLButtonElement>('accept-all');

// ---- A new home: proposed rooms, merge, split, what is not placed yet -----------------------

function renderHomePanel(): void {
  unplacedPanel.render();
  const proposed = editor.layers.rooms.filter((room) => room.proposed).length;
  acceptAllButton.hidden = proposed === 0;
  acceptAllButton.textContent = `Accept the ${proposed} proposed room${proposed === 1 ? '' : 's'}`;
  byId('home-panel').hidden = proposed === 0 && byId('home-panel').hidden;
}

inspector.onMerge = async (keep, other) => {
  const a = editor.layers.rooms.find((r) => r.id === keep), b = editor.layers.rooms.find((r) => r.id === other);
  if (!a || !b) return;
  try {
    const answer = await request<{ outline: Point[] }>('POST', '/api/rooms/merge', { a: a.outline, b: b.outline });
    let kept: string | null = null;
    editor.edit((layers) => { kept = mergeRooms(layers, keep, other, answer.outline); });
    if (kept) editor.select({ kind: 'room', id: kept });
    coordinates.textContent = `merged ${a.name || keep} and ${b.name || other} into ${kept}`;
  } catch (error) {
    showBanner(`Not merged: ${(error as Error).message}`, 'warning');
  }
};

inspector.onSplit = (room) => {
  editor.select({ kind: 'room', id: room });
  editor.setTool('split');
  coordinates.textContent = 'click where the cut starts, then where it ends';
};

interaction.onSplit = async (room, from, to) => {
  const target = editor.layers.rooms.find((r) => r.id === room);
  if (!target) return;
  try {
    const parts = await request<SplitAnswer>('POST', '/api/rooms/split', { outline: target.outline, from, to });
    const newRoom = editor.newId('room');
    const newDoor = editor.newId('door');
    editor.edit((layers) => splitRoom(layers, room, parts, newRoom, newDoor));
    editor.select({ kind: 'room', id: newRoom });
    coordinates.textContent = `split ${target.name || room}: the other part is ${newRoom}, with ${newDoor} between them`;
  } catch (error) {
    showBanner(`Not split: ${(error as Error).message}`, 'warning');
  }
};

interaction.onPlace = (kind, id, at) => {
  let outcome = { placed: false, message: '' };
  editor.checkpoint();
  outcome = placeUnplaced(editor.layers, kind, id, at);
  editor.placing = null;
  editor.setTool('select');
  if (outcome.placed) {
    editor.edited();
    editor.select({ kind, id });
  } else {
    editor.undoCheckpoint();
  }
  coordinates.textContent = outcome.message;
};

acceptAllButton.addEventListener('click', () => editor.edit((layers) => acceptAllRooms(layers)));

let drawPending = false;
function requestDraw(): void {
  if (drawPending) return;
  drawPending = true;
  requestAnimationFrame(() => {
    drawPending = false;
    view.draw(scene());
  });
}

function showBanner(text: string, kind: 'error' | 'warning' | 'ok' | 'none', actions: [string, () => void][] = []): void {
  banner.replaceChildren();
  banner.dataset.kind = kind;
  if (kind === 'none') return;
  banner.append(document.createElement('span'));
  (banner.firstChild as HTMLElement).textContent = text;
  for (const [label, action] of actions) {
    const button = document.createElement('button');
    button.type = 'button';
    button.textContent = label;
    button.addEventListener('click', action);
    banner.append(button);
  }
}

function renderProblems(): void {
  problems.replaceChildren();
  const count = (severity: string) => editor.diagnostics.filter((d) => d.severity === severity).length;
  byId('problem-count').textContent = editor.diagnostics.length === 0 ? 'none' : `${count('error')} errors, ${count('warning')} warnings`;
  for (const diagnostic of editor.diagnostics) {
    const item = document.createElement('li');
    item.className = diagnostic.severity;
    const entity = document.createElement('code');
    entity.textContent = diagnostic.entity || '(world)';
    item.append(entity, ` ${diagnostic.message}`);
    const kind = diagnostic.entity ? editor.kindOf(diagnostic.entity) : null;
    if (kind) {
      item.classList.add('clickable');
      item.addEventListener('click', () => { interaction.focus({ kind, id: diagnostic.entity }); });
    }
    problems.append(item);
  }
}

function renderToolbar(): void {
  for (const button of document.querySelectorAll<HTMLButtonElement>('[data-tool]')) {
    button.setAttribute('aria-pressed', String(button.dataset.tool === editor.tool));
  }
  undoButton.disabled = !editor.canUndo;
  redoButton.disabled = !editor.canRedo;
  saveButton.disabled = !editor.dirty;
  saveButton.textContent = editor.dirty ? 'Save' : 'Saved';
  revisionLabel.textContent = `revision ${editor.revision}${editor.dirty ? ' · unsaved changes' : ''}`;
  document.body.dataset.dirty = String(editor.dirty);
  view.canvas.style.cursor = editor.tool === 'select' ? 'grab' : 'crosshair';
  byId('brush-group').hidden = editor.tool !== 'paint-wall' && editor.tool !== 'paint-free';
}

editor.onChange(() => {
  renderToolbar();
  inspector.render();
  renderProblems();
  renderHomePanel();
  requestDraw();
});

// Validation runs on the server (the world library's rules) a moment after the last edit.
let validateTimer = 0;
let validateGeneration = 0;
editor.onEdit(() => {
  window.clearTimeout(validateTimer);
  validateTimer = window.setTimeout(async () => {
    const generation = ++validateGeneration;
    try {
      const answer = await request<{ diagnostics: Diagnostic[]; suggestions: Suggestion[] }>('POST', '/api/world/validate', editor.body(false));
      if (generation !== validateGeneration) return;
      editor.diagnostics = answer.diagnostics;
      editor.suggestions = answer.suggestions ?? [];
      editor.changed();
    } catch (error) {
      showBanner(`Cannot check the world: ${(error as Error).message}`, 'error');
    }
  }, 250);
});

async function loadWorld(fit: boolean): Promise<void> {
  const body = await request<WorldBody>('GET', '/api/world');
  editor.load(body);
  byId('world-name').textContent = body.name || 'world';
  document.title = `${body.name || 'world'} · errand studio`;
  if (fit) view.fit(editor.layers);
  requestDraw();
}

async function save(): Promise<void> {
  saveButton.disabled = true;
  saving = true;
  try {
    const sent = editor.body();
    const generation = editor.generation;
    const painted = editor.layers.grid_edits.length;
    const answer = await request<{ revision: number; diagnostics: Diagnostic[] }>('PUT', '/api/world', sent);
    editor.revision = answer.revision;
    noticedRevision = answer.revision;
    if (painted > 0) {
      // The strokes sent are in the map now; strokes painted while the save was under way stay.
      editor.strokesSaved(painted);
      await loadMap();
    }
    editor.diagnostics = answer.diagnostics;
    editor.dirty = editor.generation !== generation;  // edits made while it was saved are not saved
    showBanner(`Saved as revision ${answer.revision}.`, 'ok');
    window.setTimeout(() => { if (banner.dataset.kind === 'ok') showBanner('', 'none'); }, 2500);
    editor.changed();
  } catch (error) {
    if (error instanceof ApiError && error.status === 409) {
      showBanner(`Not saved: ${error.message}. Your edits are still here.`, 'warning', [
        ['Reload (discard my edits)', () => void loadWorld(false).then(() => showBanner('', 'none'))],
      ]);
    } else if (error instanceof ApiError && error.status === 422) {
      editor.diagnostics = (error.body.diagnostics as Diagnostic[]) ?? editor.diagnostics;
      showBanner(`Not saved: ${error.message}. See the problems list.`, 'error');
    } else {
      showBanner(`Not saved: ${(error as Error).message}`, 'error');
    }
    editor.changed();
  } finally {
    saving = false;
  }
}

// ---- Edits made outside the studio ----------------------------------------------------------
// The server counts a change to the world folder made by anyone else (an editor on
// semantic.yaml, map_saver) as a revision; the page asks every two seconds and offers the new
// world, keeping the tab's own edits until its user chooses.
let saving = false;
let noticedRevision = 0;

async function watchFolder(): Promise<void> {
  try {
    const status = await request<{ revision: number; outside_problem?: string }>('GET', '/api/status');
    if (status.outside_problem) {
      showBanner(status.outside_problem, 'error');
    } else if (!saving && status.revision > editor.revision && status.revision !== noticedRevision) {
      noticedRevision = status.revision;
      const edits = editor.dirty ? ' Reloading discards your unsaved edits; keeping them, your next save will be refused.' : '';
      showBanner(`The world was changed outside this tab (now revision ${status.revision}).${edits}`, 'warning', [
        ['Reload', () => void Promise.all([loadWorld(false), loadMap()]).then(() => { showBanner('', 'none'); requestDraw(); })],
        ['Keep editing', () => showBanner('', 'none')],
      ]);
    }
  } catch {
    // The server may be restarting; the next poll tries again.
  }
  window.setTimeout(() => void watchFolder(), 2000);
}

async function loadMap(): Promise<void> {
  const info = await request<MapInfo>('GET', '/api/map');
  const image = info.width > 0 ? await fetchImage(info.image) : null;
  view.setMap(info, image);
}

function wireControls(): void {
  for (const button of document.querySelectorAll<HTMLButtonElement>('[data-tool]')) {
    button.addEventListener('click', () => {
      interaction.cancelDraft();
      editor.setTool(button.dataset.tool as Tool);
    });
  }
  for (const toggle of document.querySelectorAll<HTMLInputElement>('[data-layer]')) {
    toggle.checked = visible[toggle.dataset.layer as LayerName];
    toggle.addEventListener('change', () => {
      visible[toggle.dataset.layer as LayerName] = toggle.checked;
      requestDraw();
    });
  }
  saveButton.addEventListener('click', () => void save());
  byId<HTMLSelectElement>('brush').addEventListener('change', (event) => {
    interaction.brushRadius = Number((event.target as HTMLSelectElement).value);
  });
  undoButton.addEventListener('click', () => editor.undo());
  redoButton.addEventListener('click', () => editor.redo());
  byId('reload').addEventListener('click', () => {
    if (editor.dirty && !window.confirm('Discard your unsaved edits and load the saved world?')) return;
    void loadWorld(false).then(() => showBanner('', 'none'));
  });
  byId('zoom-in').addEventListener('click', () => { view.zoomAt(centerOfCanvas(), 1.25); requestDraw(); });
  byId('zoom-out').addEventListener('click', () => { view.zoomAt(centerOfCanvas(), 0.8); requestDraw(); });
  byId('zoom-fit').addEventListener('click', () => { view.fit(editor.layers); requestDraw(); });
  window.addEventListener('keydown', (event) => {
    if ((event.ctrlKey || event.metaKey) && event.key.toLowerCase() === 's') {
      event.preventDefault();
      if (editor.dirty) void save();
    }
  });
  window.addEventListener('beforeunload', (event) => {
    if (editor.dirty) event.preventDefault();
  });
  new ResizeObserver(() => { view.resize(); requestDraw(); }).observe(view.canvas);
}

function centerOfCanvas() {
  const rect = view.canvas.getBoundingClientRect();
  return { x: rect.width / 2, y: rect.height / 2 };
}

async function start(): Promise<void> {
  wireControls();
  view.resize();
  try {
    const [categories] = await Promise.all([
      request<{ categories: Category[] }>('GET', '/api/categories'),
      loadMap(),
    ]);
    inspector.setCategories(categories.categories);
    await loadWorld(true);
    const status = await request<{ commands: boolean }>('GET', '/api/status');
    if (!status.commands) {
      byId<HTMLButtonElement>('run-command').disabled = true;
      byId<HTMLButtonElement>('parse-command').disabled = true;
      byId('run-status').textContent = 'This studio has no robot to run commands on.';
      evaluation.disable('This studio has no robot to evaluate corpora on.');
    }
    noticedRevision = editor.revision;
    window.setTimeout(() => void watchFolder(), 2000);
    document.body.dataset.ready = 'true';
  } catch (error) {
    showBanner(`Cannot load the studio: ${(error as Error).message}`, 'error');
  }
}

export function selectEntity(selection: Selection): void {
  interaction.focus(selection);
}

const results = new ResultsPanel(byId('results-panel'), (command) => void commands.replay(command.text, command.replay));
const evaluation = new EvaluationPanel(byId('results-panel'), (name, lines, settings) => results.show(name, lines, settings));

// For the browser tests and the developer console: the page's state, read-only by convention.
(window as unknown as { studio: unknown }).studio = { editor, view, interaction, commands, results, evaluation };

void start();
