// The map canvas: the occupancy grid under the semantic layers, with zoom and pan. World
// coordinates are metres with y up; the canvas has y down, so every transform flips y.
import { centroid, objectPoint } from './geometry';
import type { RefereeScene } from './commands';
import type { Kind, Layers, MapInfo, Point, Pose, Selection } from './types';

export type LayerName = Kind | 'labels' | 'map';

export interface RobotView {
  pose: Pose;
  trail: Point[];
  holding: string;
}

export interface Scene {
  layers: Layers;
  visible: Record<LayerName, boolean>;
  selection: Selection | null;
  hover: Selection | null;
  problems: Map<string, 'error' | 'warning'>;
  draft: Point[] | null;  // a room being drawn, or the cut of a split
  brush?: number | null;  // the paint brush's radius in metres, when painting
  cursor: Point | null;
  robot: RobotView | null;
  highlight: string[];  // ids the running step concerns
  referee?: RefereeScene | null;  // a judged run's truth and looks, drawn over the map
}

const roomColors = ['#4e79a7', '#f28e2b', '#59a14f', '#b07aa1', '#76b7b2', '#edc948', '#e15759', '#9c755f', '#af7aa1', '#86bcb6'];

export function roomColor(index: number): string {
  return roomColors[index % roomColors.length];
}

export const kindColors: Record<Kind, string> = {
  room: '#4e79a7',
  door: '#d9822b',
  location: '#8c6d46',
  object: '#2a9d8f',
  person: '#c2417c',
};

export class MapView {
  readonly context: CanvasRenderingContext2D;
  scale = 40;  // pixels per metre
  center: Point = { x: 0, y: 0 };
  private image: HTMLImageElement | null = null;
  private info: MapInfo | null = null;

  constructor(readonly canvas: HTMLCanvasElement) {
    const context = canvas.getContext('2d');
    if (!context) throw new Error('this browser cannot draw on a canvas');
    this.context = context;
  }

  setMap(info: MapInfo, image: HTMLImageElement | null): void {
    this.info = info;
    this.image = image;
  }

  resize(): void {
    const ratio = window.devicePixelRatio || 1;
    const rect = this.canvas.getBoundingClientRect();
    this.canvas.width = Math.max(1, Math.round(rect.width * ratio));
    this.canvas.height = Math.max(1, Math.round(rect.height * ratio));
  }

  private get cssWidth(): number { return this.canvas.width / (window.devicePixelRatio || 1); }
  private get cssHeight(): number { return this.canvas.height / (window.devicePixelRatio || 1); }

  toScreen(p: Point): Point {
    return { x: (p.x - this.center.x) * this.scale + this.cssWidth / 2, y: (this.center.y - p.y) * this.scale + this.cssHeight / 2 };
  }

  toWorld(screen: Point): Point {
    return { x: (screen.x - this.cssWidth / 2) / this.scale + this.center.x, y: this.center.y - (screen.y - this.cssHeight / 2) / this.scale };
  }

  // Pixels on screen to metres: how near a click must be to count as on something.
  metres(pixels: number): number { return pixels / this.scale; }

  zoomAt(screen: Point, factor: number): void {
    const before = this.toWorld(screen);
    this.scale = Math.min(800, Math.max(2, this.scale * factor));
    const after = this.toWorld(screen);
    this.center = { x: this.center.x + before.x - after.x, y: this.center.y + before.y - after.y };
  }

  panBy(dx: number, dy: number): void {
    this.center = { x: this.center.x - dx / this.scale, y: this.center.y + dy / this.scale };
  }

  // Shows everything: the map and every entity, with a margin.
  fit(layers: Layers): void {
    const points: Point[] = [];
    for (const room of layers.rooms) points.push(...room.outline);
    for (const location of layers.locations) points.push(...location.footprint);
    for (const person of layers.people) points.push(person.position);
    if (points.length === 0 && this.info) {
      const { origin, width, height, resolution } = this.info;
      points.push(origin, { x: origin.x + width * resolution, y: origin.y + height * resolution });
    }
    if (points.length === 0) points.push({ x: -5, y: -5 }, { x: 5, y: 5 });
    const xs = points.map((p) => p.x), ys = points.map((p) => p.y);
    const minX = Math.min(...xs), maxX = Math.max(...xs), minY = Math.min(...ys), maxY = Math.max(...ys);
    this.center = { x: (minX + maxX) / 2, y: (minY + maxY) / 2 };
    const spanX = Math.max(maxX - minX, 1), spanY = Math.max(maxY - minY, 1);
    this.scale = Math.max(2, Math.min(this.cssWidth / (spanX * 1.12), this.cssHeight / (spanY * 1.12)));
  }

  draw(scene: Scene): void {
    const c = this.context;
    const ratio = window.devicePixelRatio || 1;
    c.setTransform(ratio, 0, 0, ratio, 0, 0);
    c.fillStyle = '#e6e8ec';
    c.fillRect(0, 0, this.cssWidth, this.cssHeight);
    this.drawGridLines();
    const { layers } = scene;
    if (scene.visible.map) {
      this.drawOccupancy();
      this.drawGridEdits(layers);
    }
    if (scene.visible.room) layers.rooms.forEach((room, index) => this.drawRoom(scene, room.id, room.outline, index, room.proposed === true));
    if (scene.visible.location) for (const location of layers.locations) this.drawLocation(scene, location.id, location.footprint);
    if (scene.visible.door) for (const door of layers.doors) this.drawDoor(scene, door.id, door.passage, door.open);
    if (scene.visible.object) for (const object of layers.objects) this.drawObject(scene, object.id, objectPoint(layers, object));
    if (scene.visible.person) for (const person of layers.people) this.drawPerson(scene, person.id, person.position);
    this.placed = [];
    if (scene.referee) this.drawRefereeScene(scene.referee);
    if (scene.robot) this.drawRobot(scene.robot);
    if (scene.visible.labels) this.drawLabels(scene);
    if (scene.draft) this.drawDraft(scene.draft, scene.cursor);
    if (scene.brush && scene.cursor) this.drawBrush(scene.cursor, scene.brush);
    this.drawScaleBar();
  }

  private path(polygon: Point[]): void {
    const c = this.context;
    c.beginPath();
    polygon.forEach((p, i) => {
      const s = this.toScreen(p);
      if (i === 0) c.moveTo(s.x, s.y); else c.lineTo(s.x, s.y);
    });
    c.closePath();
  }

  private isSelected(scene: Scene, id: string): boolean { return scene.selection?.id === id; }
  private isHovered(scene: Scene, id: string): boolean { return scene.hover?.id === id; }

  private drawGridLines(): void {
    const c = this.context;
    const step = this.scale > 60 ? 0.5 : this.scale > 12 ? 1 : 5;
    const topLeft = this.toWorld({ x: 0, y: 0 }), bottomRight = this.toWorld({ x: this.cssWidth, y: this.cssHeight });
    c.strokeStyle = 'rgba(0, 0, 0, 0.05)';
    c.lineWidth = 1;
    c.beginPath();
    for (let x = Math.floor(topLeft.x / step) * step; x <= bottomRight.x; x += step) {
      const s = this.toScreen({ x, y: 0 }).x;
      c.moveTo(s, 0); c.lineTo(s, this.cssHeight);
    }
    for (let y = Math.floor(bottomRight.y / step) * step; y <= topLeft.y; y += step) {
      const s = this.toScreen({ x: 0, y }).y;
      c.moveTo(0, s); c.lineTo(this.cssWidth, s);
    }
    c.stroke();
  }

  private drawOccupancy(): void {
    if (!this.image || !this.info || this.info.width === 0) return;
    const { origin, width, height, resolution } = this.info;
    const topLeft = this.toScreen({ x: origin.x, y: origin.y + height * resolution });
    const c = this.context;
    c.imageSmoothingEnabled = this.scale * resolution < 1;
    c.drawImage(this.image, topLeft.x, topLeft.y, width * resolution * this.scale, height * resolution * this.scale);
  }

  private problemColor(scene: Scene, id: string): string | null {
    const severity = scene.problems.get(id);
    return severity === 'error' ? '#d62828' : severity === 'warning' ? '#e9a100' : null;
  }

  // The cell under a map point, counted from the grid's lower left (as grid_edits count them).
  cellAt(point: Point): { x: number; y: number } | null {
    if (!this.info || this.info.width === 0) return null;
    const { origin, resolution, width, height } = this.info;
    const x = Math.floor((point.x - origin.x) / resolution), y = Math.floor((point.y - origin.y) / resolution);
    return x >= 0 && y >= 0 && x < width && y < height ? { x, y } : null;
  }

  // The cells whose centres lie within `radius` metres of the cell under the point: a round
  // brush, counted in whole cells so that no row is skipped.
  cellsWithin(point: Point, radius: number): { x: number; y: number }[] {
    const centre = this.cellAt(point);
    if (!centre || !this.info) return [];
    const { width, height, resolution } = this.info;
    const reach = Math.floor(radius / resolution + 1e-9);
    const cells: { x: number; y: number }[] = [];
    for (let dy = -reach; dy <= reach; dy++) {
      for (let dx = -reach; dx <= reach; dx++) {
        const x = centre.x + dx, y = centre.y + dy;
        if ((dx * dx + dy * dy) * resolution * resolution > radius * radius + 1e-12) continue;
        if (x >= 0 && y >= 0 && x < width && y < height) cells.push({ x, y });
      }
    }
    return cells;
  }

  // Painted strokes not yet saved, over the map image: walls dark, floor light, unknown grey.
  private drawGridEdits(layers: Layers): void {
    if (!this.info || layers.grid_edits.length === 0) return;
    const { origin, resolution } = this.info;
    const c = this.context;
    const size = resolution * this.scale;
    for (const edit of layers.grid_edits) {
      c.fillStyle = edit.state === 'occupied' ? '#1f2328' : edit.state === 'free' ? '#fbfbfd' : '#c9ccd2';
      for (let i = 0; i + 1 < edit.cells.length; i += 2) {
        const s = this.toScreen({ x: origin.x + edit.cells[i] * resolution, y: origin.y + (edit.cells[i + 1] + 1) * resolution });
        c.fillRect(s.x, s.y, size + 0.5, size + 0.5);
      }
    }
  }

  private drawBrush(at: Point, radius: number): void {
    const c = this.context;
    const s = this.toScreen(at);
    c.beginPath();
    c.arc(s.x, s.y, Math.max(radius * this.scale, 2), 0, 2 * Math.PI);
    c.strokeStyle = '#1d4ed8';
    c.lineWidth = 1.5;
    c.stroke();
  }

  private drawRoom(scene: Scene, id: string, outline: Point[], index: number, proposed: boolean): void {
    if (outline.length < 2) return;
    const c = this.context;
    const color = roomColor(index);
    this.path(outline);
    c.globalAlpha = this.isSelected(scene, id) ? 0.3 : this.isHovered(scene, id) ? 0.22 : proposed ? 0.08 : 0.14;
    c.fillStyle = color;
    c.fill();
    c.globalAlpha = 1;
    c.strokeStyle = this.problemColor(scene, id) ?? color;
    c.lineWidth = this.isSelected(scene, id) ? 3 : 1.5;
    // Proposals from the map are drawn with long dashes until a person accepts them.
    c.setLineDash(scene.problems.has(id) ? [6, 4] : proposed ? [12, 6] : []);
    c.stroke();
    c.setLineDash([]);
    if (this.isSelected(scene, id)) this.drawHandles(outline, color);
  }

  private drawHandles(polygon: Point[], color: string): void {
    const c = this.context;
    for (const p of polygon) {
      const s = this.toScreen(p);
      c.fillStyle = '#fff';
      c.strokeStyle = color;
      c.lineWidth = 2;
      c.beginPath();
      c.rect(s.x - 5, s.y - 5, 10, 10);
      c.fill();
      c.stroke();
    }
  }

  private drawLocation(scene: Scene, id: string, footprint: Point[]): void {
    if (footprint.length < 2) return;
    const c = this.context;
    this.path(footprint);
    const highlighted = scene.highlight.includes(id);
    c.fillStyle = highlighted ? 'rgba(255, 196, 0, 0.55)' : this.isSelected(scene, id) ? 'rgba(140, 109, 70, 0.55)' : 'rgba(140, 109, 70, 0.32)';
    c.fill();
    c.strokeStyle = this.problemColor(scene, id) ?? (highlighted ? '#b58900' : kindColors.location);
    c.lineWidth = this.isSelected(scene, id) || highlighted ? 2.5 : 1.2;
    c.stroke();
    if (this.isSelected(scene, id)) this.drawHandles(footprint, kindColors.location);
  }

  private drawDoor(scene: Scene, id: string, passage: Point[], open: boolean): void {
    if (passage.length === 0) return;
    const c = this.context;
    c.strokeStyle = this.problemColor(scene, id) ?? kindColors.door;
    c.fillStyle = c.strokeStyle;
    const selected = this.isSelected(scene, id);
    if (passage.length >= 2) {
      const a = this.toScreen(passage[0]), b = this.toScreen(passage[1]);
      c.lineWidth = selected ? 8 : 5;
      c.lineCap = 'round';
      c.setLineDash(open ? [] : [4, 4]);
      c.beginPath(); c.moveTo(a.x, a.y); c.lineTo(b.x, b.y); c.stroke();
      c.setLineDash([]);
      c.lineCap = 'butt';
    } else {
      const s = this.toScreen(passage[0]);
      c.beginPath(); c.arc(s.x, s.y, selected ? 7 : 5, 0, 2 * Math.PI); c.fill();
    }
  }

  private drawObject(scene: Scene, id: string, at: Point | null): void {
    if (!at) return;
    const c = this.context;
    const s = this.toScreen(at);
    const selected = this.isSelected(scene, id);
    const highlighted = scene.highlight.includes(id);
    const r = selected || highlighted ? 6.5 : 5;
    c.beginPath();
    c.moveTo(s.x, s.y - r); c.lineTo(s.x + r, s.y); c.lineTo(s.x, s.y + r); c.lineTo(s.x - r, s.y); c.closePath();
    c.fillStyle = highlighted ? '#ffb703' : kindColors.object;
    c.fill();
    c.strokeStyle = this.problemColor(scene, id) ?? (selected ? '#111' : '#fff');
    c.lineWidth = selected || scene.problems.has(id) ? 2.5 : 1.2;
    c.stroke();
  }

  private drawPerson(scene: Scene, id: string, pose: Pose): void {
    const c = this.context;
    const s = this.toScreen(pose);
    const selected = this.isSelected(scene, id);
    const highlighted = scene.highlight.includes(id);
    const r = Math.max(6, Math.min(14, 0.25 * this.scale));
    c.beginPath(); c.arc(s.x, s.y, r, 0, 2 * Math.PI);
    c.fillStyle = highlighted ? '#ffb703' : kindColors.person;
    c.fill();
    c.strokeStyle = this.problemColor(scene, id) ?? (selected ? '#111' : '#fff');
    c.lineWidth = selected ? 3 : 1.5;
    c.stroke();
    c.beginPath();
    c.moveTo(s.x, s.y);
    c.lineTo(s.x + Math.cos(pose.yaw) * r * 1.6, s.y - Math.sin(pose.yaw) * r * 1.6);
    c.strokeStyle = '#fff';
    c.lineWidth = 2;
    c.stroke();
  }

  // Where the robot looked (orange rings, with what it saw) and where the truth was (green
  // diamonds: hollow where the referee put the thing or person, filled where it ended up).
  private drawRefereeScene(scene: RefereeScene): void {
    const c = this.context;
    const r = Math.max(7, Math.min(16, 0.28 * this.scale));
    for (const look of scene.looked) {
      const s = this.toScreen(look);
      c.beginPath(); c.arc(s.x, s.y, r, 0, 2 * Math.PI);
      c.strokeStyle = look.succeeded ? '#d97706' : '#b91c1c';
      c.lineWidth = 3;
      c.stroke();
      this.label(`looked: ${look.saw}`, { x: s.x, y: s.y - r - 9 }, c.strokeStyle as string, 'bold 11px');
    }
    const diamond = (p: Point, filled: boolean) => {
      const s = this.toScreen(p);
      c.beginPath();
      c.moveTo(s.x, s.y - r); c.lineTo(s.x + r, s.y); c.lineTo(s.x, s.y + r); c.lineTo(s.x - r, s.y); c.closePath();
      c.strokeStyle = '#15803d';
      c.lineWidth = 2.5;
      if (filled) { c.fillStyle = 'rgba(21, 128, 61, 0.55)'; c.fill(); }
      c.stroke();
      return s;
    };
    for (const mark of scene.truth) {
      if (mark.before) {
        const s = diamond(mark.before, false);
        this.label(`truth: ${mark.name}`, { x: s.x, y: s.y + r + 9 }, '#15803d', 'bold 11px');
      }
      const moved = mark.after && (!mark.before || Math.hypot(mark.after.x - mark.before.x, mark.after.y - mark.before.y) > 0.05);
      if (mark.after && moved) {
        const s = diamond(mark.after, true);
        this.label(`${mark.name} at the end`, { x: s.x, y: s.y + r + 9 }, '#15803d', '11px');
      }
    }
  }

  private drawRobot(robot: RobotView): void {
    const c = this.context;
    if (robot.trail.length > 1) {
      c.beginPath();
      robot.trail.forEach((p, i) => {
        const s = this.toScreen(p);
        if (i === 0) c.moveTo(s.x, s.y); else c.lineTo(s.x, s.y);
      });
      c.strokeStyle = 'rgba(29, 78, 216, 0.55)';
      c.lineWidth = 2.5;
      c.setLineDash([6, 5]);
      c.stroke();
      c.setLineDash([]);
    }
    const s = this.toScreen(robot.pose);
    const r = Math.max(8, Math.min(18, 0.3 * this.scale));
    c.beginPath(); c.arc(s.x, s.y, r, 0, 2 * Math.PI);
    c.fillStyle = '#1d4ed8';
    c.fill();
    c.strokeStyle = '#fff';
    c.lineWidth = 2.5;
    c.stroke();
    const yaw = robot.pose.yaw;
    c.beginPath();
    c.moveTo(s.x + Math.cos(yaw) * r * 0.95, s.y - Math.sin(yaw) * r * 0.95);
    c.lineTo(s.x + Math.cos(yaw + 2.5) * r * 0.6, s.y - Math.sin(yaw + 2.5) * r * 0.6);
    c.lineTo(s.x + Math.cos(yaw - 2.5) * r * 0.6, s.y - Math.sin(yaw - 2.5) * r * 0.6);
    c.closePath();
    c.fillStyle = '#fff';
    c.fill();
    this.label(robot.holding ? `robot · holding ${robot.holding}` : 'robot', { x: s.x, y: s.y + r + 10 }, '#1d4ed8', 'bold 12px');
  }

  // Boxes of the labels drawn so far in this frame: a label that would cover one is left out,
  // so crowded shelves stay readable (zoom in to see every name).
  private placed: { x0: number; y0: number; x1: number; y1: number }[] = [];

  private label(text: string, at: Point, color: string, font = '12px', background = 'rgba(255, 255, 255, 0.82)'): void {
    if (!text) return;
    const c = this.context;
    c.font = `${font} system-ui, -apple-system, "Segoe UI", sans-serif`;
    c.textAlign = 'center';
    c.textBaseline = 'middle';
    const width = c.measureText(text).width;
    const box = { x0: at.x - width / 2 - 3, y0: at.y - 8, x1: at.x + width / 2 + 3, y1: at.y + 8 };
    if (this.placed.some((b) => b.x0 < box.x1 && box.x0 < b.x1 && b.y0 < box.y1 && box.y0 < b.y1)) return;
    this.placed.push(box);
    c.fillStyle = background;
    c.fillRect(at.x - width / 2 - 3, at.y - 8, width + 6, 16);
    c.fillStyle = color;
    c.fillText(text, at.x, at.y);
  }

  private drawLabels(scene: Scene): void {
    const { layers, visible } = scene;
    if (visible.room) {
      layers.rooms.forEach((room, index) => {
        if (room.outline.length < 3) return;
        const s = this.toScreen(centroid(room.outline));
        this.label(room.proposed ? `${room.name || room.id} (proposed)` : room.name || room.id, s, roomColor(index), 'bold 13px');
      });
    }
    const small = this.scale >= 25;
    if (visible.location && small) {
      for (const location of layers.locations) {
        if (location.footprint.length === 0) continue;
        const s = this.toScreen(centroid(location.footprint));
        this.label(location.name || location.id, { x: s.x, y: s.y - 12 }, '#5b4630', '11px');
      }
    }
    if (visible.person) {
      for (const person of layers.people) {
        const s = this.toScreen(person.position);
        this.label(person.name || person.id, { x: s.x, y: s.y + 18 }, kindColors.person, '11px');
      }
    }
    if (visible.object && this.scale >= 45) {
      for (const object of layers.objects) {
        const at = objectPoint(layers, object);
        if (!at) continue;
        const s = this.toScreen(at);
        this.label(object.name || object.id, { x: s.x, y: s.y + 12 }, '#1f6f66', '10px');
      }
    }
  }

  private drawDraft(draft: Point[], cursor: Point | null): void {
    const c = this.context;
    const points = cursor ? [...draft, cursor] : draft;
    c.beginPath();
    points.forEach((p, i) => {
      const s = this.toScreen(p);
      if (i === 0) c.moveTo(s.x, s.y); else c.lineTo(s.x, s.y);
    });
    c.strokeStyle = '#1d4ed8';
    c.lineWidth = 2;
    c.setLineDash([5, 4]);
    c.stroke();
    c.setLineDash([]);
    draft.forEach((p, i) => {
      const s = this.toScreen(p);
      c.beginPath(); c.arc(s.x, s.y, i === 0 ? 7 : 4.5, 0, 2 * Math.PI);
      c.fillStyle = i === 0 ? '#fff' : '#1d4ed8';
      c.fill();
      c.strokeStyle = '#1d4ed8';
      c.lineWidth = 2;
      c.stroke();
    });
  }

  private drawScaleBar(): void {
    const c = this.context;
    const candidates = [0.5, 1, 2, 5, 10, 20, 50];
    const metres = candidates.find((m) => m * this.scale >= 60) ?? 50;
    const length = metres * this.scale;
    const x = 16, y = this.cssHeight - 18;
    c.strokeStyle = '#333';
    c.lineWidth = 2;
    c.beginPath(); c.moveTo(x, y - 5); c.lineTo(x, y); c.lineTo(x + length, y); c.lineTo(x + length, y - 5); c.stroke();
    c.font = '11px system-ui, sans-serif';
    c.fillStyle = '#333';
    c.textAlign = 'center';
    c.textBaseline = 'bottom';
    c.fillText(`${metres} m`, x + length / 2, y - 3);
  }
}
