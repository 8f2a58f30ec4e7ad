// Plane geometry in the map frame (metres, y up), as the world library uses it.
import type { Layers, Point, WorldObject } from './types';

export function centroid(polygon: Point[]): Point {
  let area = 0, cx = 0, cy = 0;
  for (let i = 0; i < polygon.length; i++) {
    const a = polygon[i], b = polygon[(i + 1) % polygon.length];
    const cross = a.x * b.y - b.x * a.y;
    area += cross; cx += (a.x + b.x) * cross; cy += (a.y + b.y) * cross;
  }
  if (Math.abs(area) < 1e-12) {
    const n = Math.max(polygon.length, 1);
    return { x: polygon.reduce((s, p) => s + p.x, 0) / n, y: polygon.reduce((s, p) => s + p.y, 0) / n };
  }
  return { x: cx / (3 * area), y: cy / (3 * area) };
}

// The area enclosed, whatever the corners' order.
export function area(polygon: Point[]): number {
  let twice = 0;
  for (let i = 0; i < polygon.length; i++) {
    const a = polygon[i], b = polygon[(i + 1) % polygon.length];
    twice += a.x * b.y - b.x * a.y;
  }
  return Math.abs(twice) / 2;
}

export function contains(polygon: Point[], point: Point): boolean {
  let inside = false;
  for (let i = 0, j = polygon.length - 1; i < polygon.length; j = i++) {
    const a = polygon[i], b = polygon[j];
    if ((a.y > point.y) !== (b.y > point.y) && point.x < ((b.x - a.x) * (point.y - a.y)) / (b.y - a.y) + a.x) {
      inside = !inside;
    }
  }
  return inside;
}

export function distance(a: Point, b: Point): number {
  return Math.hypot(a.x - b.x, a.y - b.y);
}

export function distanceToSegment(p: Point, a: Point, b: Point): number {
  const dx = b.x - a.x, dy = b.y - a.y;
  const length2 = dx * dx + dy * dy;
  const t = length2 === 0 ? 0 : Math.max(0, Math.min(1, ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2));
  return distance(p, { x: a.x + t * dx, y: a.y + t * dy });
}

export function translate(polygon: Point[], dx: number, dy: number): Point[] {
  return polygon.map((p) => ({ x: p.x + dx, y: p.y + dy }));
}

export function square(center: Point, side: number): Point[] {
  const h = side / 2;
  return [
    { x: center.x - h, y: center.y - h }, { x: center.x + h, y: center.y - h },
    { x: center.x + h, y: center.y + h }, { x: center.x - h, y: center.y + h },
  ];
}

export function round(value: number): number {
  return Math.round(value * 1000) / 1000;
}

export function roundPoint(p: Point): Point {
  return { x: round(p.x), y: round(p.y) };
}

// Where an object is drawn: its own position, else spread over its location's footprint so that
// several objects on one table stay apart.
export function objectPoint(layers: Layers, object: WorldObject): Point | null {
  if (object.placement.position) return object.placement.position;
  const location = layers.locations.find((l) => l.id === object.placement.location);
  if (!location || location.footprint.length === 0) return null;
  const siblings = layers.objects.filter((o) => !o.placement.position && o.placement.location === location.id);
  const index = siblings.indexOf(object);
  const center = centroid(location.footprint);
  if (siblings.length <= 1) return center;
  const angle = (2 * Math.PI * index) / siblings.length;
  const xs = location.footprint.map((p) => p.x), ys = location.footprint.map((p) => p.y);
  const radius = Math.min(0.25, 0.3 * Math.min(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys)));
  return { x: center.x + radius * Math.cos(angle), y: center.y + radius * Math.sin(angle) };
}
