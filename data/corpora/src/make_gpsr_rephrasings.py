#!/usr/bin/env python3
"""Builds data/corpora/gpsr-incheon2026-dev-rephrased.jsonl: every third command of the dev corpus with
three rephrasings, simpler each, as the GPSR operator gives them when the robot asks for one
(docs/gpsr-test.md). They are errand's own rewordings, written from the frames a command means:
  1. the steps as clauses joined by "then", with everyday verbs;
  2. one short sentence per step;
  3. the fewest words: what to fetch in one clause where that is how people say it.
The robot is not tuned to them: held-out rewordings are measured too."""
import json
from pathlib import Path

here = Path(__file__).resolve().parent
corpora = here.parent
vocabulary = (corpora / 'vocabularies' / 'incheon2026.yaml').read_text()
rooms = set(json.loads(vocabulary.split('rooms:', 1)[1].split('\n', 1)[0].strip()))

TOPICS = {'self_introduction': 'something about yourself', 'time': 'the time', 'date_today': 'what day today is',
          'date_tomorrow': 'what day tomorrow is', 'team_name': "your team's name", 'team_country': "your team's country",
          'team_affiliation': "your team's affiliation", 'weekday': 'the day of the week',
          'day_of_month': 'the day of the month'}
GESTURES = {'waving': 'waving', 'raising_left_arm': 'raising their left arm', 'raising_right_arm': 'raising their right arm',
            'pointing_left': 'pointing to the left', 'pointing_right': 'pointing to the right'}
PLURALS = {'fabric': 'fabrics', 'toy': 'toys', 'food': 'foods', 'fruit': 'fruits', 'drink': 'drinks', 'snack': 'snacks',
           'dish': 'dishes', 'cleaning supply': 'cleaning supplies', 'decoration': 'decorations'}


def where(place):
    return ('in the ' if place in rooms else 'at the ') + place


def thing(frame, definite=True):
    if frame.get('object'):
        return ('the ' if definite else 'a ') + frame['object']
    return ('the ' if definite else 'a ') + frame['category']


def person(p, with_place=True):
    if p == 'me':
        return 'me'
    if p.get('name'):
        text = p['name'].capitalize()
    elif p.get('gesture'):
        text = 'the person ' + GESTURES.get(p['gesture'], p['gesture'].replace('_', ' '))
    elif p.get('pose'):
        text = 'the ' + p['pose'] + ' person'
    elif p.get('clothing'):
        text = 'the person wearing a %s %s' % (p['clothing']['color'], p['clothing']['garment'])
    else:
        text = 'the person'
    if with_place and p.get('at'):
        text += ' ' + where(p['at'])
    return text


def clause(frame, previous):
    """One step in plain words; `previous` is the step before (for "it" and "them")."""
    task = frame['task']
    held = previous is not None and previous['task'] in ('grab', 'find_object')
    met = previous is not None and previous['task'] in ('find_person', 'greet')
    if task == 'navigate':
        return 'go to the ' + frame['to']
    if task == 'find_object':
        return 'find ' + thing(frame, False) + (' ' + where(frame['at']) if frame.get('at') else '')
    if task == 'grab':
        if held and not frame.get('from'):
            return 'pick it up'
        return 'take ' + thing(frame, False) + (' from the ' + frame['from'] if frame.get('from') else '')
    if task == 'place':
        return 'put it on the ' + frame['on']
    if task == 'deliver':
        to = frame['to']
        if isinstance(to, str) and to != 'me':
            return 'bring it to the ' + to
        return ('bring it to ' + person(to)) if to != 'me' else 'bring it to me'
    if task in ('find_person', 'greet'):
        verb = 'find' if task == 'find_person' else 'greet'
        return verb + ' ' + person(frame['person'])
    if task == 'follow':
        who = 'them' if met else person(frame['person'])
        text = 'follow ' + who
        if frame.get('from'):
            text += ' from the ' + frame['from']
        if frame.get('to'):
            text += ' to the ' + frame['to']
        return text
    if task == 'guide':
        who = 'them' if met else person(frame['person'])
        text = 'guide ' + who
        if frame.get('from'):
            text += ' from the ' + frame['from']
        return text + ' to the ' + frame['to']
    if task == 'talk':
        text = 'tell ' + TOPICS.get(frame.get('topic', ''), frame.get('text', ''))
        if frame.get('to'):
            text += ' to ' + person(frame['to'])
        return text
    if task == 'answer':
        text = 'answer a ' + frame['kind']
        if frame.get('person'):
            text = 'answer the %s of %s' % (frame['kind'], person(frame['person']))
        return text
    if task == 'count':
        if frame['what'] == 'objects':
            return 'tell me how many %s there are on the %s' % (PLURALS.get(frame['category'], frame['category'] + 's'),
                                                                frame['at'])
        p = frame.get('person', {})
        if p.get('clothing'):
            return 'tell me how many people %s are wearing %s %ss' % (where(frame['at']), p['clothing']['color'],
                                                                     p['clothing']['garment'])
        if p.get('gesture'):
            return 'tell me how many people are %s %s' % (GESTURES[p['gesture']], where(frame['at']))
        return 'tell me how many %s people are %s' % (p.get('pose', ''), where(frame['at']))
    if task == 'describe':
        what = frame.get('category', 'object')
        return 'tell me the %s %s on the %s' % (frame['property'], what, frame['at'])
    if task == 'tell_info':
        about = 'the person ' + where(frame['about']['at'])
        to = frame.get('to', 'me')
        if to == 'me':
            return 'tell me the %s of %s' % (frame['info'], about)
        return 'tell the %s of %s to the person %s' % (frame['info'], about, where(to['at']))
    raise ValueError('no words for task ' + task)


def clauses(frames):
    out, previous = [], None
    for frame in frames:
        out.append(clause(frame, previous))
        previous = frame
    return out


def capitalised(text):
    return text[0].upper() + text[1:]


def shortest(frames):
    """The fewest words: "bring me the X from the P", "put the X from the P on the Q"."""
    tasks = [f['task'] for f in frames]
    if tasks == ['grab', 'deliver'] and frames[0].get('from'):
        what, source, to = thing(frames[0], False), frames[0]['from'], frames[1]['to']
        if to == 'me':
            return 'Bring me %s from the %s' % (what, source)
        if isinstance(to, dict):
            return 'Bring %s from the %s to %s' % (what, source, person(to))
    if tasks == ['grab', 'place'] and frames[0].get('from'):
        return 'Put %s from the %s on the %s' % (thing(frames[0], False), frames[0]['from'], frames[1]['on'])
    return '. '.join(capitalised(c) for c in clauses(frames))


def rephrasings(frames):
    steps = clauses(frames)
    first = capitalised(', then '.join(steps))
    second = '. '.join(capitalised(c) for c in steps)
    distinct = []
    for text in (first, second, shortest(frames)):
        if text not in distinct:
            distinct.append(text)
    return distinct


# Every third command of the dev corpus (655, all 23 kinds): enough for a hundred tests of three.
out = []
for number, line in enumerate((corpora / 'gpsr-incheon2026-dev.jsonl').read_text().splitlines()):
    if number % 3:
        continue
    record = json.loads(line)
    record['rephrasings'] = rephrasings(record['expected'])
    out.append(json.dumps(record, separators=(',', ':')))
(corpora / 'gpsr-incheon2026-dev-rephrased.jsonl').write_text('\n'.join(out) + '\n')
print(len(out), 'commands with rephrasings')
