// The JSON shapes of the studio API (docs/api.md).

export interface Point { x: number; y: number }
export interface Pose { x: number; y: number; yaw: number }

export interface Room { id: string; name: string; synonyms: string[]; category: string; outline: Point[] }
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

export interface Layers {
  name: string;
  rooms: Room[];
  doors: Door[];
  locations: Location[];
  objects: WorldObject[];
  people: Person[];
}

export interface Diagnostic { severity: 'error' | 'warning'; entity: string; code: string; message: string }

export interface WorldBody extends Layers { revision: number; diagnostics: Diagnostic[] }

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
