// The side panel listing what the arena's files named but the map does not place yet
// (`world import-robocup --map`): rooms, furniture and objects, each dragged onto the map, or
// clicked and then put down with a click (for a keyboard, a touch screen, or a steady hand).
import type { Editor } from './editor';
import type { UnplacedKind } from './rooms';

const groups: { kind: UnplacedKind; title: string; hint: string }[] = [
  { kind: 'room', title: 'Rooms', hint: 'drop on the proposed room it is' },
  { kind: 'location', title: 'Furniture', hint: 'drop where it stands' },
  { kind: 'object', title: 'Objects', hint: 'drop on the furniture it is on' },
];

export class UnplacedPanel {
  constructor(private readonly section: HTMLElement, private readonly list: HTMLElement, private readonly editor: Editor) {}

  render(): void {
    const { unplaced } = this.editor.layers;
    const entities = { room: unplaced.rooms, location: unplaced.locations, object: unplaced.objects };
    const total = unplaced.rooms.length + unplaced.locations.length + unplaced.objects.length;
    this.section.hidden = total === 0;
    this.list.replaceChildren();
    for (const group of groups) {
      const items = entities[group.kind];
      if (items.length === 0) continue;
      const heading = document.createElement('h3');
      heading.textContent = `${group.title} (${items.length}) `;
      const hint = document.createElement('span');
      hint.className = 'muted';
      hint.textContent = `· ${group.hint}`;
      heading.append(hint);
      const ul = document.createElement('ul');
      ul.className = 'unplaced';
      for (const entity of items) ul.append(this.item(group.kind, entity));
      this.list.append(heading, ul);
    }
  }

  private item(kind: UnplacedKind, entity: { id: string; name: string; category: string; room?: string; placement?: { location: string } }): HTMLElement {
    const li = document.createElement('li');
    li.draggable = true;
    li.dataset.kind = kind;
    li.dataset.id = entity.id;
    li.tabIndex = 0;
    const armed = this.editor.tool === 'place' && this.editor.placing?.id === entity.id;
    li.classList.toggle('armed', armed);
    const where = kind === 'location' && entity.room ? ` · ${entity.room}` : kind === 'object' && entity.placement?.location ? ` · usually ${entity.placement.location}` : '';
    li.textContent = entity.name || entity.id;
    const detail = document.createElement('span');
    detail.className = 'muted';
    detail.textContent = ` ${entity.category}${where}`;
    li.append(detail);
    li.title = 'Drag onto the map, or click and then click the map';
    li.addEventListener('dragstart', (event) => {
      event.dataTransfer?.setData('text/x-errand-unplaced', `${kind} ${entity.id}`);
      event.dataTransfer!.effectAllowed = 'move';
    });
    const arm = () => {
      this.editor.placing = { kind, id: entity.id };
      this.editor.setTool('place');
    };
    li.addEventListener('click', arm);
    li.addEventListener('keydown', (event) => { if (event.key === 'Enter') arm(); });
    return li;
  }
}
