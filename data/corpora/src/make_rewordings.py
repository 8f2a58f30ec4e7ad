#!/usr/bin/env python3
"""Builds data/corpora/rewordings.jsonl from rewordings.txt: each hand-written rewording of a dev
command gets that command's type and expected frames (a rewording means the same frames)."""
import json
from pathlib import Path

here = Path(__file__).resolve().parent
dev = {}
for line in (here.parent / 'gpsr-incheon2026-dev.jsonl').read_text().splitlines():
    record = json.loads(line)
    dev[record['id']] = record
out = []
for number, line in enumerate((here / 'rewordings.txt').read_text().splitlines(), 1):
    if not line.strip() or line.startswith('#'):
        continue
    source, text = (part.strip() for part in line.split('|', 1))
    record = dev[source]
    out.append(json.dumps({'id': 'reword-%04d' % (len(out) + 1), 'source': source, 'type': record['type'],
                           'original': record['text'], 'text': text, 'expected': record['expected']}))
(here.parent / 'rewordings.jsonl').write_text('\n'.join(out) + '\n')
print(len(out), 'rewordings')
