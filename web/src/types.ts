// The JSON shapes of the studio API (docs/api.md).

export interface Point { x: number; y: number }
export interface Pose { x: number; y: number; yaw: number }

// `proposed`: proposed from the map by the room segmentation and not yet accepted by a person.
export interface Room { id: string; name: string; synonyms: string[]; category: string; outline: Point[]; proposed?: boolean }
export interface Door {
  id: string; name: string; synonyms: string[]; category: string;
  room_a: string; room_b: string; passage: Point[]; open: boolean;
}
export interface Location {
  id: string; name: string; synonyms: string[]; category: string; room: string;
  footprint: Point[]; placeable: boolean; volumes: ('on' | 'in')[];
}
export interface Placement { location: string; relation: 'on' | 'in'; position: Point | null }
export interface WorldObject {
  id: string; name: string; synonyms: string[]; category: string;
  size: { length: number; width: number; height: number } | null; weight: number | null;
  placement: Placement;
}
export interface Person {
  id: string; name: string; synonyms: string[]; category: string; pose: string; gesture: string;
  clothing: { color: string; garment: string }[]; position: Pose; location: string;
  answers: Record<string, string>;
}

// What the home is known to have but not yet where (an arena's files on a recorded map): no
// outline, footprint or position until it is placed.
export interface Unplaced { rooms: Room[]; locations: Location[]; objects: WorldObject[] }

// One stroke painted on the occupancy grid: cells as x, y pairs counted from the lower left.
export interface GridEdit { state: 'free' | 'occupied' | 'unknown'; cells: number[] }

export interface Layers {
  name: string;
  rooms: Room[];
  doors: Door[];
  locations: Location[];
  objects: WorldObject[];
  people: Person[];
  unplaced: Unplaced;
  grid_edits: GridEdit[];  // saved with the layers, then part of the map
}

export interface Diagnostic { severity: 'error' | 'warning'; entity: string; code: string; message: string }

// A room category the furniture in a room suggests (the knowledge base's usual places).
export interface Suggestion { room: string; category: string; because: string[] }

export interface WorldBody extends Omit<Layers, 'grid_edits'> { revision: number; diagnostics: Diagnostic[]; suggestions?: Suggestion[] }

export interface MapInfo { width: number; height: number; resolution: number; origin: Pose; image: string }

export interface Category { name: string; singular: string; ancestors: string[] }

export type Kind = 'room' | 'door' | 'location' | 'object' | 'person';
export const kinds: Kind[] = ['room', 'door', 'location', 'object', 'person'];

export interface Selection { kind: Kind; id: string }

export function layerOf(layers: Layers, kind: Kind): { id: string }[] {
  switch (kind) {
    case 'room': return layers.rooms;
    case 'door': return layers.doors;
    case 'location': return layers.locations;
    case 'object': return layers.objects;
    case 'person': return layers.people;
  }
}
