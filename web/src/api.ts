// Talking to the studio server: JSON requests with the bearer token when the studio has one,
// and server-sent events read through fetch (EventSource cannot send an Authorization header).

export class ApiError extends Error {
  constructor(readonly status: number, message: string, readonly body: Record<string, unknown>) {
    super(message);
  }
}

const tokenKey = 'errand-studio-token';

function initialToken(): string {
  const match = /(?:^#|&)token=([^&]+)/.exec(window.location.hash);
  if (match) {
    const token = decodeURIComponent(match[1]);
    sessionStorage.setItem(tokenKey, token);
    history.replaceState(null, '', window.location.pathname + window.location.search);  // keep it out of sight
    return token;
  }
  return sessionStorage.getItem(tokenKey) ?? '';
}

let token = initialToken();

function headers(extra: Record<string, string> = {}): Record<string, string> {
  return token ? { ...extra, Authorization: `Bearer ${token}` } : extra;
}

async function send(method: string, path: string, body?: unknown): Promise<Response> {
  const init: RequestInit = { method, headers: headers(body === undefined ? {} : { 'Content-Type': 'application/json' }) };
  if (body !== undefined) init.body = JSON.stringify(body);
  let response = await fetch(path, init);
  if (response.status === 401) {
    const given = window.prompt('This studio needs its access token (errand serve --token):');
    if (given) {
      token = given.trim();
      sessionStorage.setItem(tokenKey, token);
      init.headers = headers(body === undefined ? {} : { 'Content-Type': 'application/json' });
      response = await fetch(path, init);
    }
  }
  return response;
}

export async function request<T>(method: string, path: string, body?: unknown): Promise<T> {
  const response = await send(method, path, body);
  const text = await response.text();
  let parsed: Record<string, unknown> = {};
  try {
    parsed = text ? JSON.parse(text) : {};
  } catch {
    parsed = { error: text };
  }
  if (!response.ok) {
    const message = typeof parsed.error === 'string' ? parsed.error : `${response.status} ${response.statusText}`;
    throw new ApiError(response.status, message, parsed);
  }
  return parsed as T;
}

export async function fetchImage(path: string): Promise<HTMLImageElement> {
  const response = await send('GET', path);
  if (!response.ok) throw new ApiError(response.status, `cannot load ${path}`, {});
  const url = URL.createObjectURL(await response.blob());
  const image = new Image();
  image.src = url;
  await image.decode();
  return image;
}

export interface StreamEvent { id: number; type: string; data: any }

// Reads a text/event-stream response and calls onEvent for each event until the stream ends.
export async function followEvents(path: string, onEvent: (event: StreamEvent) => void, signal?: AbortSignal): Promise<void> {
  const response = await fetch(path, { headers: headers(), signal });
  if (!response.ok || !response.body) throw new ApiError(response.status, `cannot follow ${path}`, {});
  const reader = response.body.pipeThrough(new TextDecoderStream()).getReader();
  let buffer = '';
  for (;;) {
    const { value, done } = await reader.read();
    if (done) break;
    buffer += value;
    let end: number;
    while ((end = buffer.indexOf('\n\n')) >= 0) {
      const block = buffer.slice(0, end);
      buffer = buffer.slice(end + 2);
      const event: StreamEvent = { id: -1, type: 'message', data: null };
      const dataLines: string[] = [];
      for (const line of block.split('\n')) {
        if (line.startsWith(':')) continue;
        const colon = line.indexOf(':');
        const field = colon < 0 ? line : line.slice(0, colon);
        const value = colon < 0 ? '' : line.slice(colon + 1).replace(/^ /, '');
        if (field === 'id') event.id = Number(value);
        else if (field === 'event') event.type = value;
        else if (field === 'data') dataLines.push(value);
      }
      if (dataLines.length === 0) continue;
      try {
        event.data = JSON.parse(dataLines.join('\n'));
      } catch {
        event.data = dataLines.join('\n');
      }
      onEvent(event);
    }
  }
}
