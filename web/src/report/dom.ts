// Small DOM helpers for the report page.
export function element<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attributes: Record<string, string> = {},
  ...children: (Node | string | null | undefined)[]
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (key === 'class') node.className = value;
    else node.setAttribute(key, value);
  }
  for (const child of children) {
    if (child === null || child === undefined) continue;
    node.append(typeof child === 'string' ? document.createTextNode(child) : child);
  }
  return node;
}

export function section(parent: HTMLElement, title: string, id?: string): HTMLElement {
  const node = element('section', id ? { id } : {}, element('h2', {}, title));
  parent.append(node);
  return node;
}

export function percent(share: number | null | undefined): string {
  if (share === null || share === undefined || !Number.isFinite(share)) return '–';
  return `${(share * 100).toFixed(1)}%`;
}

export function seconds(value: number | null | undefined): string {
  if (value === null || value === undefined || !Number.isFinite(value)) return '–';
  return `${value.toFixed(1)} s`;
}

export function json(value: unknown): string {
  if (value === null || value === undefined) return '';
  if (typeof value === 'string') return value;
  return JSON.stringify(value, null, 2);
}

export interface Column<T> {
  title: string;
  value: (row: T) => Node | string;
  numeric?: boolean;
}

export function table<T>(rows: T[], columns: Column<T>[], attributes: Record<string, string> = {}): HTMLTableElement {
  const head = element('tr', {}, ...columns.map((c) => element('th', c.numeric ? { class: 'num' } : {}, c.title)));
  const body = element('tbody');
  for (const row of rows) {
    body.append(element('tr', {}, ...columns.map((c) => element('td', c.numeric ? { class: 'num' } : {}, c.value(row)))));
  }
  return element('table', attributes, element('thead', {}, head), body);
}
