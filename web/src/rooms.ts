// What a person does to the rooms proposed from a recorded map, and to what the arena's files
// named but did not place: the edits on the working copy behind Accept, Merge, Split and the
// unplaced list. The geometry itself (union, cut) is the world library's, asked through
// POST /api/rooms/merge and /api/rooms/split; these functions keep the references right.
import { area, centroid, contains, distanceToSegment, roundPoint, square } from './geometry';
import type { Door, Layers, Point, Room } from './types';

function boundaryDistance(outline: Point[], point: Point): number {
  let best = Infinity;
  for (let i = 0; i < outline.length; i++) {
    best = Math.min(best, distanceToSegment(point, outline[i], outline[(i + 1) % outline.length]));
  }
  return best;
}

function passageMiddle(door: Door): Point {
  const p = door.passage;
  return p.length >= 2 ? { x: (p[0].x + p[1].x) / 2, y: (p[0].y + p[1].y) / 2 } : p[0] ?? { x: 0, y: 0 };
}

function footprintPoint(footprint: Point[]): Point | null {
  return footprint.length >= 3 ? centroid(footprint) : footprint[0] ?? null;
}

export function acceptAllRooms(layers: Layers): void {
  for (const room of layers.rooms) room.proposed = false;
}

// Whether a person has said what a room is: not a proposal, and not still the plain "room N"
// the segmentation or the Draw tool called it. An arena's room may be dropped on any room
// nobody named.
export function namedByPerson(room: Room): boolean {
  if (room.proposed) return false;
  const generated = /^room[ _]\d+$/.test(room.name || room.id) && (room.category === 'room' || room.category === '');
  return !generated;
}

// How much a room's identity is worth keeping: named by a person, then accepted, then proposed.
function standing(room: Room): number {
  return namedByPerson(room) ? 2 : room.proposed ? 0 : 1;
}

// Two rooms become one (the merged outline). The one with the better standing keeps its identity
// (id, name, category): a person's name over an accepted proposal over a proposal; between
// equals, the larger room. Its doors to other rooms and the furniture of both follow; the doors
// between the two are gone. Returns the id kept.
export function mergeRooms(layers: Layers, first: string, second: string, outline: Point[]): string | null {
  const a = layers.rooms.find((r) => r.id === first);
  const b = layers.rooms.find((r) => r.id === second);
  if (!a || !b) return null;
  const [kept, gone] = standing(a) !== standing(b) ? (standing(a) > standing(b) ? [a, b] : [b, a])
    : area(a.outline) >= area(b.outline) ? [a, b] : [b, a];
  const keep = kept.id, other = gone.id;
  kept.outline = outline.map(roundPoint);
  kept.proposed = Boolean(kept.proposed && gone.proposed);
  layers.rooms = layers.rooms.filter((r) => r.id !== other);
  layers.doors = layers.doors.filter((d) => !((d.room_a === keep && d.room_b === other) || (d.room_a === other && d.room_b === keep)));
  for (const door of layers.doors) {
    if (door.room_a === other) door.room_a = keep;
    if (door.room_b === other) door.room_b = keep;
  }
  for (const location of [...layers.locations, ...layers.unplaced.locations]) if (location.room === other) location.room = keep;
  return keep;
}

export interface SplitAnswer { left: Point[]; right: Point[]; passage: Point[] }

// The room keeps the left part; a new room (the same category, a proposal if it was one) takes
// the right, with the doors and furniture that stand on its side, and an open door where the cut
// was, so the robot can still pass.
export function splitRoom(layers: Layers, id: string, parts: SplitAnswer, newRoom: string, newDoor: string): void {
  const room = layers.rooms.find((r) => r.id === id);
  if (!room) return;
  room.outline = parts.left.map(roundPoint);
  const number = newRoom.replace(/^\D*/, '');
  layers.rooms.push({ id: newRoom, name: `room ${number}`, synonyms: [], category: room.category,
    outline: parts.right.map(roundPoint), proposed: room.proposed });
  for (const door of layers.doors) {
    if (door.room_a !== id && door.room_b !== id) continue;
    const middle = passageMiddle(door);
    if (boundaryDistance(parts.right, middle) < boundaryDistance(parts.left, middle)) {
      if (door.room_a === id) door.room_a = newRoom; else door.room_b = newRoom;
    }
  }
  for (const location of layers.locations) {
    const at = footprintPoint(location.footprint);
    if (location.room === id && at && contains(parts.right, at)) location.room = newRoom;
  }
  layers.doors.push({ id: newDoor, name: newDoor.replace('_', ' '), synonyms: [], category: 'door',
    room_a: id, room_b: newRoom, passage: parts.passage.map(roundPoint), open: true });
}

export type UnplacedKind = 'room' | 'location' | 'object';

// Puts an unplaced entity where it was dropped. A room names the proposed room under the point
// (which takes its id, name and category: the arena's kitchen is that room); furniture stands
// there with a footprint of 0.8 m until its corners are dragged; an object goes on the
// furniture under the point, or on the floor. Returns what happened, for the status line, or
// why nothing did.
export function placeUnplaced(layers: Layers, kind: UnplacedKind, id: string, at: Point): { placed: boolean; message: string } {
  const point = roundPoint(at);
  const roomUnder = layers.rooms.find((r) => r.outline.length >= 3 && contains(r.outline, point));
  if (kind === 'room') {
    const entity = layers.unplaced.rooms.find((r) => r.id === id);
    if (!entity) return { placed: false, message: `'${id}' is not unplaced` };
    if (!roomUnder) return { placed: false, message: `drop '${entity.name}' on a room of the map (or draw one first)` };
    // A room a person named already is somebody; the arena's name goes to a room nobody named.
    if (namedByPerson(roomUnder)) {
      return { placed: false, message: `${roomUnder.name || roomUnder.id} is named already: drop '${entity.name}' on a room nobody named yet, or split one` };
    }
    const old = roomUnder.id;
    Object.assign(roomUnder, { id: entity.id, name: entity.name, synonyms: entity.synonyms, category: entity.category, proposed: false });
    for (const door of layers.doors) {
      if (door.room_a === old) door.room_a = entity.id;
      if (door.room_b === old) door.room_b = entity.id;
    }
    for (const location of [...layers.locations, ...layers.unplaced.locations]) if (location.room === old) location.room = entity.id;
    layers.unplaced.rooms = layers.unplaced.rooms.filter((r) => r.id !== id);
    return { placed: true, message: `${old} is now ${entity.name}` };
  }
  if (kind === 'location') {
    const entity = layers.unplaced.locations.find((l) => l.id === id);
    if (!entity) return { placed: false, message: `'${id}' is not unplaced` };
    // Outside every room (a door of the home on the outer wall) it keeps the arena's room only
    // when that room is on the map already.
    const named = layers.rooms.some((r) => r.id === entity.room) ? entity.room : '';
    layers.locations.push({ ...entity, room: roomUnder?.id ?? named, footprint: square(point, 0.8).map(roundPoint) });
    layers.unplaced.locations = layers.unplaced.locations.filter((l) => l.id !== id);
    const where = roomUnder ? ` in ${roomUnder.name || roomUnder.id}` : '';
    return { placed: true, message: `placed ${entity.name}${where}: drag its corners to its real size` };
  }
  const entity = layers.unplaced.objects.find((o) => o.id === id);
  if (!entity) return { placed: false, message: `'${id}' is not unplaced` };
  const holder = layers.locations.find((l) => l.footprint.length >= 3 && contains(l.footprint, point));
  // The relation it usually has, when the furniture it lands on has that volume; else the one it has.
  const takes = (relation: 'on' | 'in') => holder !== undefined &&
    (relation === 'on' ? holder.placeable || holder.volumes.includes('on') : holder.volumes.includes('in'));
  const relation = takes(entity.placement.relation) ? entity.placement.relation : takes('on') ? 'on' : takes('in') ? 'in' : 'on';
  layers.objects.push({ ...entity, placement: { location: holder?.id ?? '', relation, position: point } });
  layers.unplaced.objects = layers.unplaced.objects.filter((o) => o.id !== id);
  return { placed: true, message: holder ? `${entity.name} is ${relation} ${holder.name || holder.id}` : `${entity.name} lies on the floor` };
}
