// The page's working copy of the semantic layers: edits, undo, and which entity is selected.
// Edits change only this copy; saving sends it with the revision it was loaded at.
import type { Diagnostic, Kind, Layers, Selection, Suggestion, WorldBody } from './types';
import { layerOf } from './types';

export type Tool = 'select' | 'room' | 'location' | 'object' | 'person' | 'split' | 'paint-wall' | 'paint-free' | 'place';

export function emptyLayers(): Layers {
  return { name: '', rooms: [], doors: [], locations: [], objects: [], people: [],
    unplaced: { rooms: [], locations: [], objects: [] }, grid_edits: [] };
}

const undoLimit = 200;

export class Editor {
  layers: Layers = emptyLayers();
  // The unplaced entity the 'place' tool puts down where the map is clicked.
  placing: { kind: 'room' | 'location' | 'object'; id: string } | null = null;
  revision = 0;
  dirty = false;
  diagnostics: Diagnostic[] = [];
  suggestions: Suggestion[] = [];
  selection: Selection | null = null;
  tool: Tool = 'select';
  private undoStack: string[] = [];
  private redoStack: string[] = [];
  private listeners: (() => void)[] = [];
  private editListeners: (() => void)[] = [];

  // Called after every change of any kind (selection, tool, edits) to redraw.
  onChange(listener: () => void): void { this.listeners.push(listener); }
  // Called after edits of the layers only (to validate them).
  onEdit(listener: () => void): void { this.editListeners.push(listener); }

  changed(): void { for (const listener of this.listeners) listener(); }

  load(body: WorldBody): void {
    const { revision, diagnostics, suggestions, ...layers } = body;
    this.layers = { ...emptyLayers(), ...layers, grid_edits: [] };
    this.revision = revision;
    this.diagnostics = diagnostics;
    this.suggestions = suggestions ?? [];
    this.dirty = false;
    this.undoStack = [];
    this.redoStack = [];
    if (this.selection && !this.find(this.selection)) this.selection = null;
    this.changed();
  }

  // Marks the start of one undoable edit; call before changing this.layers.
  checkpoint(): void {
    this.undoStack.push(JSON.stringify(this.layers));
    if (this.undoStack.length > undoLimit) this.undoStack.shift();
    this.redoStack = [];
  }

  // Takes back a checkpoint() after which nothing changed.
  undoCheckpoint(): void {
    this.undoStack.pop();
  }

  // Counts the edits, so that a save knows whether the copy changed while it was under way.
  generation = 0;

  // Signals that this.layers changed after a checkpoint().
  edited(): void {
    this.generation++;
    this.dirty = true;
    for (const listener of this.editListeners) listener();
    this.changed();
  }

  edit(change: (layers: Layers) => void): void {
    this.checkpoint();
    change(this.layers);
    this.edited();
  }

  get canUndo(): boolean { return this.undoStack.length > 0; }
  get canRedo(): boolean { return this.redoStack.length > 0; }

  undo(): void {
    const previous = this.undoStack.pop();
    if (previous === undefined) return;
    this.redoStack.push(JSON.stringify(this.layers));
    this.restore(previous);
  }

  redo(): void {
    const next = this.redoStack.pop();
    if (next === undefined) return;
    this.undoStack.push(JSON.stringify(this.layers));
    this.restore(next);
  }

  private restore(text: string): void {
    this.layers = JSON.parse(text);
    if (this.selection && !this.find(this.selection)) this.selection = null;
    this.edited();
  }

  select(selection: Selection | null): void {
    this.selection = selection;
    this.changed();
  }

  setTool(tool: Tool): void {
    this.tool = tool;
    this.changed();
  }

  find(selection: Selection): any | undefined {
    return layerOf(this.layers, selection.kind).find((entity) => entity.id === selection.id);
  }

  // An id not used by any entity of any kind: "room_1", "room_2", ...
  newId(prefix: string): string {
    const used = new Set<string>();
    for (const kind of ['room', 'door', 'location', 'object', 'person'] as Kind[]) {
      for (const entity of layerOf(this.layers, kind)) used.add(entity.id);
    }
    const { unplaced } = this.layers;
    for (const entity of [...unplaced.rooms, ...unplaced.locations, ...unplaced.objects]) used.add(entity.id);
    for (let n = 1; ; n++) {
      const id = `${prefix}_${n}`;
      if (!used.has(id)) return id;
    }
  }

  remove(selection: Selection): void {
    this.edit((layers) => {
      const list = layerOf(layers, selection.kind);
      const index = list.findIndex((entity) => entity.id === selection.id);
      if (index >= 0) list.splice(index, 1);
    });
    if (this.selection?.id === selection.id) this.select(null);
  }

  // The findings about an entity: those filed under its id, and those that name it in quotes
  // (a finding about a pair, "rooms 'a' and 'b' overlap", is filed under one of them only).
  diagnosticsOf(id: string): Diagnostic[] {
    return this.diagnostics.filter((diagnostic) => diagnostic.entity === id || diagnostic.message.includes(`'${id}'`));
  }

  // Entity id -> the worst finding that concerns it.
  severities(): Map<string, 'error' | 'warning'> {
    const worst = new Map<string, 'error' | 'warning'>();
    const note = (id: string, severity: 'error' | 'warning') => {
      if (severity === 'error' || !worst.has(id)) worst.set(id, severity);
    };
    for (const diagnostic of this.diagnostics) {
      if (diagnostic.entity) note(diagnostic.entity, diagnostic.severity);
      for (const match of diagnostic.message.matchAll(/'([^']+)'/g)) {
        if (this.kindOf(match[1])) note(match[1], diagnostic.severity);
      }
    }
    return worst;
  }

  kindOf(id: string): Kind | null {
    for (const kind of ['room', 'door', 'location', 'object', 'person'] as Kind[]) {
      if (layerOf(this.layers, kind).some((entity) => entity.id === id)) return kind;
    }
    return null;
  }

  // The layers as PUT /api/world takes them.
  // The layers as PUT /api/world takes them; without the painted strokes for validation, which
  // does not look at the grid.
  body(withStrokes = true): Partial<Layers> & { revision: number } {
    const { grid_edits, ...layers } = this.layers;
    return withStrokes && grid_edits.length > 0 ? { revision: this.revision, ...layers, grid_edits } : { revision: this.revision, ...layers };
  }

  // After a save that wrote the first `count` strokes into the map: they leave the working copy
  // and the undo history (the map has them; undoing them would paint them again on the next save).
  strokesSaved(count: number): void {
    this.layers.grid_edits.splice(0, count);
    // Strokes only ever join at the end, so in every snapshot the saved ones come first.
    const forget = (text: string) => {
      const layers = JSON.parse(text) as Layers;
      layers.grid_edits = layers.grid_edits.slice(count);
      return JSON.stringify(layers);
    };
    this.undoStack = this.undoStack.map(forget);
    this.redoStack = this.redoStack.map(forget);
  }
}
