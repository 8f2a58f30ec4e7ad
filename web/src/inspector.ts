// The side panel for the selected entity: its name, category (from the knowledge base) and the
// fields of its kind, with the world library's findings about it.
import type { Editor } from './editor';
import type { Category, Diagnostic, Kind } from './types';

// Which part of the knowledge base each kind's categories come from; the picker lists those
// first and every other category after them.
const categoryRoots: Record<Kind, string[]> = {
  room: ['room'],
  door: ['connector', 'door'],
  location: ['furniture', 'appliance', 'connector', 'surface_artifact'],
  object: ['grippable_object', 'container', 'artifact'],
  person: ['person'],
};

function element<K extends keyof HTMLElementTagNameMap>(tag: K, attributes: Record<string, string> = {}, text = ''): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, value);
  if (text) node.textContent = text;
  return node;
}

export function diagnosticList(diagnostics: Diagnostic[]): HTMLElement {
  const list = element('ul', { class: 'diagnostics' });
  for (const diagnostic of diagnostics) {
    const item = element('li', { class: diagnostic.severity, 'data-code': diagnostic.code });
    item.append(element('span', { class: 'badge' }, diagnostic.severity), ' ', diagnostic.message);
    list.append(item);
  }
  return list;
}

export class Inspector {
  private categories: Category[] = [];
  // The page's answers to Merge and Split, which ask the server for the geometry.
  onMerge: (keep: string, other: string) => void = () => {};
  onSplit: (room: string) => void = () => {};

  constructor(private readonly root: HTMLElement, private readonly editor: Editor) {
    document.addEventListener('studio:focus-name', () => {
      window.setTimeout(() => {
        const input = this.root.querySelector<HTMLInputElement>('input[name="name"]');
        input?.focus();
        input?.select();
      }, 0);
    });
  }

  setCategories(categories: Category[]): void {
    this.categories = categories;
  }

  render(): void {
    const selection = this.editor.selection;
    this.root.replaceChildren();
    const entity = selection ? this.editor.find(selection) : undefined;
    if (!selection || !entity) {
      this.root.append(element('p', { class: 'hint' },
        'Select something on the map, or pick a tool: draw a room by clicking its corners, then click the first corner (or press Enter).'));
      return;
    }
    const kind = selection.kind;
    const header = element('div', { class: 'inspector-header' });
    header.append(element('span', { class: `kind kind-${kind}` }, kind), element('code', { class: 'entity-id' }, entity.id));
    this.root.append(header);

    const form = element('div', { class: 'form' });
    form.append(this.textField('Name', 'name', entity.name, (value) => {
      entity.name = value;
      if (kind === 'room') entity.proposed = false;  // a person who names a room has accepted it
    }));
    form.append(this.categoryField(kind, entity.category, (value) => { entity.category = value; }));
    form.append(this.textField('Synonyms', 'synonyms', entity.synonyms.join(', '), (value) => {
      entity.synonyms = value.split(',').map((s: string) => s.trim()).filter(Boolean);
    }));
    if (kind === 'location') this.locationFields(form, entity);
    if (kind === 'object') this.objectFields(form, entity);
    if (kind === 'person') this.personFields(form, entity);
    if (kind === 'door') this.doorFields(form, entity);
    if (kind === 'room') this.roomFields(form, entity);
    this.root.append(form);

    const findings = this.editor.diagnosticsOf(entity.id);
    if (findings.length > 0) {
      this.root.append(element('h3', {}, 'Problems'), diagnosticList(findings));
    }
    const remove = element('button', { class: 'danger', type: 'button', 'data-action': 'delete' }, `Delete ${kind}`);
    remove.addEventListener('click', () => this.editor.remove(selection));
    this.root.append(remove);
  }

  // Text fields commit on change (blur or Enter), so typing a name is one undo step.
  private textField(label: string, name: string, value: string, apply: (value: string) => void): HTMLElement {
    const row = element('label', { class: 'field' });
    const input = element('input', { name, type: 'text', value, autocomplete: 'off', spellcheck: 'false' });
    input.addEventListener('change', () => this.editor.edit(() => apply(input.value.trim())));
    input.addEventListener('keydown', (event) => { if (event.key === 'Enter') input.blur(); });
    row.append(element('span', {}, label), input);
    return row;
  }

  private selectField(label: string, name: string, value: string, options: [string, string][], apply: (value: string) => void): HTMLElement {
    const row = element('label', { class: 'field' });
    const select = element('select', { name });
    for (const [optionValue, text] of options) {
      const option = element('option', { value: optionValue }, text);
      if (optionValue === value) option.selected = true;
      select.append(option);
    }
    if (!options.some(([optionValue]) => optionValue === value)) {
      const option = element('option', { value }, value ? `${value} (unknown)` : '—');
      option.selected = true;
      select.prepend(option);
    }
    select.addEventListener('change', () => this.editor.edit(() => apply(select.value)));
    row.append(element('span', {}, label), select);
    return row;
  }

  private checkbox(label: string, name: string, checked: boolean, apply: (checked: boolean) => void): HTMLElement {
    const row = element('label', { class: 'check' });
    const input = element('input', { name, type: 'checkbox' });
    input.checked = checked;
    input.addEventListener('change', () => this.editor.edit(() => apply(input.checked)));
    row.append(input, ' ', label);
    return row;
  }

  private categoryField(kind: Kind, value: string, apply: (value: string) => void): HTMLElement {
    const roots = categoryRoots[kind];
    const preferred = this.categories.filter((c) => roots.includes(c.name) || c.ancestors.some((a) => roots.includes(a)));
    const others = this.categories.filter((c) => !preferred.includes(c));
    const row = element('label', { class: 'field' });
    const select = element('select', { name: 'category' });
    const known = this.categories.some((c) => c.name === value);
    if (!known) {
      const option = element('option', { value }, value ? `${value} (not in the knowledge base)` : '— choose a category —');
      select.append(option);
    }
    const group = (label: string, list: Category[]) => {
      if (list.length === 0) return;
      const optgroup = element('optgroup', { label });
      for (const category of [...list].sort((a, b) => a.name.localeCompare(b.name))) {
        optgroup.append(element('option', { value: category.name }, category.singular || category.name));
      }
      select.append(optgroup);
    };
    group(`${kind} categories`, preferred);
    group('all other categories', others);
    select.value = value;
    select.addEventListener('change', () => this.editor.edit(() => apply(select.value)));
    row.append(element('span', {}, 'Category'), select);
    return row;
  }

  // A proposed room is accepted as it is, renamed (which accepts it), merged with a neighbour
  // or split along a line.
  private roomFields(form: HTMLElement, room: any): void {
    form.append(element('p', { class: 'hint' }, `${room.outline.length} corners. Drag a corner to move it, double-click an edge to add one, right-click a corner to remove it.`));
    const suggestion = this.editor.suggestions.find((s) => s.room === room.id);
    if (suggestion && suggestion.category !== room.category) {
      const names = suggestion.because.map((id) => this.editor.layers.locations.find((l) => l.id === id)?.name ?? id);
      const hint = element('p', { class: 'suggestion' }, `Its furniture (${names.join(', ')}) says ${suggestion.category.replace(/_/g, ' ')}. `);
      const use = element('button', { type: 'button', 'data-action': 'use-suggestion' }, `Make it a ${suggestion.category.replace(/_/g, ' ')}`);
      use.addEventListener('click', () => this.editor.edit(() => { room.category = suggestion.category; room.proposed = false; }));
      hint.append(use);
      form.append(hint);
    }
    const actions = element('div', { class: 'row room-actions' });
    if (room.proposed) {
      form.prepend(element('p', { class: 'proposal' }, 'Proposed from the map. Accept it, rename it, merge it with a neighbour or split it.'));
      const accept = element('button', { type: 'button', 'data-action': 'accept' }, 'Accept');
      accept.addEventListener('click', () => this.editor.edit(() => { room.proposed = false; }));
      actions.append(accept);
    }
    const split = element('button', { type: 'button', 'data-action': 'split', title: 'Click two points of the line to cut along' }, 'Split…');
    split.addEventListener('click', () => this.onSplit(room.id));
    actions.append(split);
    form.append(actions);
    const others = this.editor.layers.rooms.filter((r) => r.id !== room.id);
    if (others.length === 0) return;
    // Neighbours through a door first: the rooms a proposal most likely belongs with.
    const neighbours = new Set(this.editor.layers.doors.flatMap((d) =>
      d.room_a === room.id ? [d.room_b] : d.room_b === room.id ? [d.room_a] : []));
    others.sort((a, b) => Number(neighbours.has(b.id)) - Number(neighbours.has(a.id)));
    const merge = element('div', { class: 'row merge-row' });
    const select = element('select', { name: 'merge-with', 'aria-label': 'Room to merge with' });
    for (const other of others) select.append(element('option', { value: other.id }, other.name || other.id));
    const button = element('button', { type: 'button', 'data-action': 'merge' }, 'Merge with');
    button.addEventListener('click', () => this.onMerge(room.id, select.value));
    merge.append(button, select);
    form.append(merge);
  }

  private roomOptions(): [string, string][] {
    return this.editor.layers.rooms.map((room) => [room.id, room.name || room.id]);
  }

  private locationFields(form: HTMLElement, location: any): void {
    form.append(this.selectField('Room', 'room', location.room, [['', '(by footprint)'], ...this.roomOptions()], (v) => { location.room = v; }));
    form.append(this.checkbox('objects may be put here', 'placeable', location.placeable, (v) => { location.placeable = v; }));
    form.append(this.checkbox('holds objects on top', 'volume-on', location.volumes.includes('on'), (v) => {
      location.volumes = v ? [...new Set([...location.volumes, 'on'])] : location.volumes.filter((x: string) => x !== 'on');
    }));
    form.append(this.checkbox('holds objects inside', 'volume-in', location.volumes.includes('in'), (v) => {
      location.volumes = v ? [...new Set([...location.volumes, 'in'])] : location.volumes.filter((x: string) => x !== 'in');
    }));
  }

  private objectFields(form: HTMLElement, object: any): void {
    const locations: [string, string][] = this.editor.layers.locations.map((l) => [l.id, l.name || l.id]);
    form.append(this.selectField('On / in', 'placement-location', object.placement.location, [['', '(the floor)'], ...locations], (v) => {
      object.placement.location = v;
      if (v) object.placement.position = null;
    }));
    form.append(this.selectField('Relation', 'placement-relation', object.placement.relation, [['on', 'on'], ['in', 'in']], (v) => {
      object.placement.relation = v;
    }));
  }

  private personFields(form: HTMLElement, person: any): void {
    const under = (root: string): [string, string][] => [['', '—'], ...this.categories
      .filter((c) => c.ancestors.includes(root))
      .map((c): [string, string] => [c.name, c.singular || c.name])];
    form.append(this.selectField('Pose', 'pose', person.pose, under('pose'), (v) => { person.pose = v; }));
    form.append(this.selectField('Gesture', 'gesture', person.gesture, under('gesture'), (v) => { person.gesture = v; }));
    const locations: [string, string][] = this.editor.layers.locations.map((l) => [l.id, l.name || l.id]);
    form.append(this.selectField('At', 'person-location', person.location, [['', '—'], ...locations], (v) => { person.location = v; }));
    form.append(this.textField('Facing (°)', 'yaw', String(Math.round((person.position.yaw * 180) / Math.PI)), (v) => {
      const degrees = Number(v);
      if (Number.isFinite(degrees)) person.position.yaw = Math.round(((degrees * Math.PI) / 180) * 1000) / 1000;
    }));
  }

  private doorFields(form: HTMLElement, door: any): void {
    const rooms = this.roomOptions();
    form.append(this.selectField('Room A', 'room_a', door.room_a, [['', '—'], ...rooms], (v) => { door.room_a = v; }));
    form.append(this.selectField('Room B', 'room_b', door.room_b, [['', '(outside)'], ...rooms], (v) => { door.room_b = v; }));
    form.append(this.checkbox('open', 'open', door.open, (v) => { door.open = v; }));
  }
}
