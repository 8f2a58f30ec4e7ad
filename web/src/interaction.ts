// Mouse and keyboard on the map: selecting, dragging entities and vertices, drawing rooms,
// placing new entities, zooming and panning.
import type { Editor } from './editor';
import { centroid, contains, distance, distanceToSegment, objectPoint, round, roundPoint, square, translate } from './geometry';
import type { GridEdit, Kind, Point, Selection } from './types';
import type { MapView, Scene } from './view';

type Drag =
  | { mode: 'pan'; last: Point; moved: boolean }
  | { mode: 'paint'; seen: Set<number>; stroke: GridEdit }
  | { mode: 'vertex'; target: Selection; index: number; started: boolean }
  | { mode: 'move'; target: Selection; start: Point; started: boolean; original: string };

const handlePixels = 9;
const snapPixels = 8;

export class Interaction {
  private drag: Drag | null = null;
  hover: Selection | null = null;
  draft: Point[] | null = null;
  cursor: Point | null = null;
  brushRadius = 0.15;  // metres
  // The page's answers to a finished cut and to an unplaced entity dropped on the map.
  onSplit: (room: string, from: Point, to: Point) => void = () => {};
  onPlace: (kind: 'room' | 'location' | 'object', id: string, at: Point) => void = () => {};

  constructor(
    private readonly view: MapView,
    private readonly editor: Editor,
    private readonly scene: () => Scene,
    private readonly redraw: () => void,
    private readonly onStatus: (text: string) => void,
  ) {
    const canvas = view.canvas;
    canvas.addEventListener('pointerdown', (event) => this.down(event));
    canvas.addEventListener('pointermove', (event) => this.move(event));
    canvas.addEventListener('pointerup', (event) => this.up(event));
    canvas.addEventListener('dblclick', (event) => this.doubleClick(event));
    canvas.addEventListener('contextmenu', (event) => this.contextMenu(event));
    // Unplaced entities are dragged from their list (text/x-errand-unplaced: "kind id").
    canvas.addEventListener('dragover', (event) => {
      if (event.dataTransfer?.types.includes('text/x-errand-unplaced')) event.preventDefault();
    });
    canvas.addEventListener('drop', (event) => {
      const data = event.dataTransfer?.getData('text/x-errand-unplaced');
      if (!data) return;
      event.preventDefault();
      const [kind, id] = data.split(' ');
      this.onPlace(kind as 'room' | 'location' | 'object', id, this.worldPoint(event));
    });
    canvas.addEventListener('wheel', (event) => {
      event.preventDefault();
      this.view.zoomAt(this.screenPoint(event), Math.exp(-event.deltaY * 0.0015));
      this.redraw();
    }, { passive: false });
    window.addEventListener('keydown', (event) => this.key(event));
  }

  private screenPoint(event: MouseEvent): Point {
    const rect = this.view.canvas.getBoundingClientRect();
    return { x: event.clientX - rect.left, y: event.clientY - rect.top };
  }

  private worldPoint(event: MouseEvent): Point {
    return this.view.toWorld(this.screenPoint(event));
  }

  // Corners of other rooms and footprints within a few pixels pull the point onto them, so rooms
  // drawn side by side share their walls exactly.
  private snap(point: Point, skip?: Selection): Point {
    const reach = this.view.metres(snapPixels);
    let best: Point | null = null;
    let bestDistance = reach;
    const { layers } = this.editor;
    const consider = (p: Point) => {
      const d = distance(p, point);
      if (d < bestDistance) { best = p; bestDistance = d; }
    };
    for (const room of layers.rooms) if (room.id !== skip?.id) room.outline.forEach(consider);
    for (const location of layers.locations) if (location.id !== skip?.id) location.footprint.forEach(consider);
    return best ? { ...(best as Point) } : roundPoint(point);
  }

  // What is under the point, topmost first: people, objects, doors, locations, rooms.
  hit(point: Point): Selection | null {
    const { layers } = this.editor;
    const visible = this.scene().visible;
    const near = this.view.metres(handlePixels);
    if (visible.person) {
      for (const person of [...layers.people].reverse()) {
        if (distance(person.position, point) <= Math.max(near, 0.25)) return { kind: 'person', id: person.id };
      }
    }
    if (visible.object) {
      for (const object of [...layers.objects].reverse()) {
        const at = objectPoint(layers, object);
        if (at && distance(at, point) <= near) return { kind: 'object', id: object.id };
      }
    }
    if (visible.door) {
      for (const door of layers.doors) {
        const p = door.passage;
        const d = p.length >= 2 ? distanceToSegment(point, p[0], p[1]) : p.length === 1 ? distance(point, p[0]) : Infinity;
        if (d <= near) return { kind: 'door', id: door.id };
      }
    }
    if (visible.location) {
      for (const location of [...layers.locations].reverse()) {
        if (location.footprint.length >= 3 && contains(location.footprint, point)) return { kind: 'location', id: location.id };
      }
    }
    if (visible.room) {
      // The smallest room under the point wins, so a room drawn inside a big one can be picked.
      let best: Selection | null = null;
      let bestArea = Infinity;
      for (const room of layers.rooms) {
        if (room.outline.length < 3 || !contains(room.outline, point)) continue;
        const xs = room.outline.map((p) => p.x), ys = room.outline.map((p) => p.y);
        const area = (Math.max(...xs) - Math.min(...xs)) * (Math.max(...ys) - Math.min(...ys));
        if (area < bestArea) { best = { kind: 'room', id: room.id }; bestArea = area; }
      }
      return best;
    }
    return null;
  }

  private polygonOf(selection: Selection): Point[] | null {
    const entity = this.editor.find(selection);
    if (!entity) return null;
    if (selection.kind === 'room') return entity.outline;
    if (selection.kind === 'location') return entity.footprint;
    return null;
  }

  private vertexAt(point: Point): { target: Selection; index: number } | null {
    const selection = this.editor.selection;
    if (!selection) return null;
    const polygon = this.polygonOf(selection);
    if (!polygon) return null;
    const near = this.view.metres(handlePixels);
    const index = polygon.findIndex((p) => distance(p, point) <= near);
    return index >= 0 ? { target: selection, index } : null;
  }

  private down(event: PointerEvent): void {
    this.view.canvas.setPointerCapture(event.pointerId);
    const point = this.worldPoint(event);
    if (event.button === 1 || event.button === 2) {
      this.drag = { mode: 'pan', last: this.screenPoint(event), moved: false };
      return;
    }
    const tool = this.editor.tool;
    if (tool === 'room') return this.addCorner(point);
    if (tool === 'split') return this.addCutEnd(point);
    if (tool === 'paint-wall' || tool === 'paint-free') {
      this.editor.checkpoint();
      const stroke: GridEdit = { state: tool === 'paint-wall' ? 'occupied' : 'free', cells: [] };
      this.editor.layers.grid_edits.push(stroke);
      this.drag = { mode: 'paint', seen: new Set(), stroke };
      this.paintAt(point);
      return;
    }
    if (tool === 'place') {
      const placing = this.editor.placing;
      if (placing) this.onPlace(placing.kind, placing.id, point);
      return;
    }
    if (tool !== 'select') return this.place(tool, point);

    const vertex = this.vertexAt(point);
    if (vertex) {
      this.drag = { mode: 'vertex', ...vertex, started: false };
      return;
    }
    const target = this.hit(point);
    this.editor.select(target);
    if (target && target.kind !== 'room' && target.kind !== 'door') {
      this.drag = { mode: 'move', target, start: point, started: false, original: JSON.stringify(this.editor.find(target)) };
    } else {
      this.drag = { mode: 'pan', last: this.screenPoint(event), moved: false };
    }
  }

  private move(event: PointerEvent): void {
    const point = this.worldPoint(event);
    this.cursor = this.draft && this.editor.tool === 'room' ? this.snap(point) : point;
    if (this.editor.tool === 'paint-wall' || this.editor.tool === 'paint-free') this.redraw();
    const drag = this.drag;
    if (!drag) {
      const hover = this.editor.tool === 'select' ? this.hit(point) : null;
      if (hover?.id !== this.hover?.id) {
        this.hover = hover;
        this.view.canvas.style.cursor = hover ? 'pointer' : this.editor.tool === 'select' ? 'grab' : 'crosshair';
      }
      this.onStatus(`x ${point.x.toFixed(2)} m, y ${point.y.toFixed(2)} m`);
      if (this.draft) this.redraw();
      return;
    }
    if (drag.mode === 'paint') {
      this.paintAt(point);
      return;
    }
    if (drag.mode === 'pan') {
      const screen = this.screenPoint(event);
      this.view.panBy(screen.x - drag.last.x, screen.y - drag.last.y);
      drag.last = screen;
      drag.moved = true;
      this.redraw();
      return;
    }
    if (!drag.started) {
      this.editor.checkpoint();
      drag.started = true;
    }
    if (drag.mode === 'vertex') {
      const polygon = this.polygonOf(drag.target);
      if (polygon) polygon[drag.index] = this.snap(point, drag.target);
    } else {
      this.moveEntity(drag.target, drag.original, drag.start, point);
    }
    this.editor.edited();
  }

  private moveEntity(target: Selection, original: string, start: Point, point: Point): void {
    const entity = this.editor.find(target);
    const before = JSON.parse(original);
    const dx = round(point.x - start.x), dy = round(point.y - start.y);
    if (target.kind === 'location') {
      entity.footprint = translate(before.footprint, dx, dy).map(roundPoint);
    } else if (target.kind === 'person') {
      entity.position = { ...before.position, x: round(before.position.x + dx), y: round(before.position.y + dy) };
    } else if (target.kind === 'object') {
      const from = objectPoint(this.editor.layers, before) ?? start;
      const at = roundPoint({ x: from.x + dx, y: from.y + dy });
      const under = this.editor.layers.locations.find((l) => l.footprint.length >= 3 && contains(l.footprint, at));
      entity.placement = { ...before.placement, position: at, location: under ? under.id : '' };
    }
  }

  private up(event: PointerEvent): void {
    this.view.canvas.releasePointerCapture(event.pointerId);
    if (this.drag?.mode === 'paint') {
      const cells = this.drag.stroke.cells.length / 2;
      this.onStatus(`painted ${cells} cell${cells === 1 ? '' : 's'}; Save writes them into the map`);
    }
    this.drag = null;
  }

  // Every cell whose centre lies under the brush joins the stroke at hand, once.
  private paintAt(point: Point): void {
    const drag = this.drag;
    if (drag?.mode !== 'paint') return;
    // An undo in the middle of a stroke took the stroke away: the drag ends with it.
    const stroke = drag.stroke;
    if (!this.editor.layers.grid_edits.includes(stroke)) {
      this.drag = null;
      return;
    }
    for (const cell of this.view.cellsWithin(point, this.brushRadius)) {
      const key = cell.y * 1_000_000 + cell.x;
      if (drag.seen.has(key)) continue;
      drag.seen.add(key);
      stroke.cells.push(cell.x, cell.y);
    }
    this.editor.edited();
  }

  // The split tool: the first click starts the cut, the second ends it; the cut runs on to the
  // walls. The room to split is the one selected when the tool was chosen.
  private addCutEnd(point: Point): void {
    const room = this.editor.selection?.kind === 'room' ? this.editor.selection.id : null;
    if (!room) {
      this.onStatus('select the room to split first');
      this.editor.setTool('select');
      return;
    }
    if (!this.draft) {
      this.draft = [point];
      this.onStatus('click where the cut ends (it runs on to the walls); Esc cancels');
      this.redraw();
      return;
    }
    const from = this.draft[0];
    this.draft = null;
    this.editor.setTool('select');
    this.onSplit(room, from, point);
  }

  private addCorner(point: Point): void {
    const snapped = this.snap(point);
    if (!this.draft) this.draft = [];
    if (this.draft.length >= 3 && distance(snapped, this.draft[0]) <= this.view.metres(handlePixels)) {
      this.finishRoom();
      return;
    }
    this.draft.push(snapped);
    this.onStatus(`${this.draft.length} corner${this.draft.length === 1 ? '' : 's'}: click the first corner or press Enter to finish, Esc to cancel`);
    this.redraw();
  }

  finishRoom(): void {
    // A double-click lands two clicks on one spot: drop repeated corners.
    const draft = this.draft?.filter((p, i, all) => i === 0 || distance(p, all[i - 1]) > 1e-6) ?? null;
    if (draft && draft.length > 1 && distance(draft[0], draft[draft.length - 1]) <= 1e-6) draft.pop();
    this.draft = null;
    if (!draft || draft.length < 3) {
      this.onStatus('a room needs at least three corners');
      this.redraw();
      return;
    }
    const id = this.editor.newId('room');
    this.editor.edit((layers) => {
      layers.rooms.push({ id, name: id.replace('_', ' '), synonyms: [], category: 'room', outline: draft });
    });
    this.editor.setTool('select');
    this.editor.select({ kind: 'room', id });
    this.onStatus(`added ${id}: give it a name and a category`);
    document.dispatchEvent(new CustomEvent('studio:focus-name'));
  }

  cancelDraft(): void {
    this.draft = null;
    this.redraw();
  }

  private place(kind: Exclude<Kind, 'room' | 'door'>, point: Point): void {
    const at = roundPoint(point);
    const { layers } = this.editor;
    const roomUnder = layers.rooms.find((room) => room.outline.length >= 3 && contains(room.outline, at));
    const id = this.editor.newId(kind === 'person' ? 'person' : kind);
    this.editor.edit((l) => {
      if (kind === 'location') {
        l.locations.push({ id, name: id.replace('_', ' '), synonyms: [], category: 'furniture', room: roomUnder?.id ?? '',
          footprint: square(at, 0.6).map(roundPoint), placeable: true, volumes: ['on'] });
      } else if (kind === 'object') {
        const under = l.locations.find((location) => location.footprint.length >= 3 && contains(location.footprint, at));
        l.objects.push({ id, name: id.replace('_', ' '), synonyms: [], category: '', size: null, weight: null,
          placement: { location: under?.id ?? '', relation: 'on', position: at } });
      } else {
        l.people.push({ id, name: '', synonyms: [], category: 'person', pose: '', gesture: '', clothing: [],
          position: { x: at.x, y: at.y, yaw: 0 }, location: '', answers: {} });
      }
    });
    this.editor.setTool('select');
    this.editor.select({ kind, id });
    document.dispatchEvent(new CustomEvent('studio:focus-name'));
  }

  // Double-click on an edge of the selected room or footprint adds a corner there.
  private doubleClick(event: MouseEvent): void {
    if (this.editor.tool === 'room') {
      this.finishRoom();
      return;
    }
    const selection = this.editor.selection;
    if (!selection) return;
    const polygon = this.polygonOf(selection);
    if (!polygon) return;
    const point = this.worldPoint(event);
    const near = this.view.metres(handlePixels);
    for (let i = 0; i < polygon.length; i++) {
      const a = polygon[i], b = polygon[(i + 1) % polygon.length];
      if (distanceToSegment(point, a, b) <= near) {
        this.editor.edit(() => polygon.splice(i + 1, 0, roundPoint(point)));
        return;
      }
    }
  }

  // Right-click on a corner of the selected polygon removes it (a polygon keeps three).
  private contextMenu(event: MouseEvent): void {
    event.preventDefault();
    if (this.drag && this.drag.mode === 'pan' && this.drag.moved) return;
    const vertex = this.vertexAt(this.worldPoint(event));
    if (!vertex) return;
    const polygon = this.polygonOf(vertex.target);
    if (!polygon || polygon.length <= 3) return;
    this.editor.edit(() => polygon.splice(vertex.index, 1));
  }

  private key(event: KeyboardEvent): void {
    const target = event.target as HTMLElement;
    if (target && (target.tagName === 'INPUT' || target.tagName === 'TEXTAREA' || target.tagName === 'SELECT')) return;
    const ctrl = event.ctrlKey || event.metaKey;
    if (ctrl && event.key.toLowerCase() === 'z') {
      event.preventDefault();
      if (event.shiftKey) this.editor.redo(); else this.editor.undo();
    } else if (ctrl && event.key.toLowerCase() === 'y') {
      event.preventDefault();
      this.editor.redo();
    } else if (event.key === 'Escape') {
      if (this.draft) this.cancelDraft();
      this.editor.setTool('select');
    } else if (event.key === 'Enter' && this.draft) {
      this.finishRoom();
    } else if (event.key === 'Backspace' && this.draft) {
      this.draft.pop();
      this.redraw();
    } else if ((event.key === 'Delete' || event.key === 'Backspace') && this.editor.selection) {
      this.editor.remove(this.editor.selection);
    }
  }

  // Centres the view on an entity (from the problems list).
  focus(selection: Selection): void {
    const entity = this.editor.find(selection);
    if (!entity) return;
    let at: Point | null = null;
    if (selection.kind === 'room' && entity.outline.length) at = centroid(entity.outline);
    else if (selection.kind === 'location' && entity.footprint.length) at = centroid(entity.footprint);
    else if (selection.kind === 'door' && entity.passage.length) at = entity.passage[0];
    else if (selection.kind === 'object') at = objectPoint(this.editor.layers, entity);
    else if (selection.kind === 'person') at = entity.position;
    if (at) this.view.center = { ...at };
    this.editor.select(selection);
  }
}
