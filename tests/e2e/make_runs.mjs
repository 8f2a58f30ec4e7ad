// Writes evaluation runs of the shapes errand's eval commands print, made up but deterministic,
// for the report's browser test and its size/opening-time figures (docs/performance.md):
//
//   node tests/e2e/make_runs.mjs run N OUT.jsonl     eval run lines (eval-contract shape, with
//                                                    parse, plan and event log for failures)
//   node tests/e2e/make_runs.mjs listen N OUT.json   an eval listen --json report
import { writeFileSync } from 'node:fs';

const [kind, countText, out] = process.argv.slice(2);
const count = Number(countText);
if (!kind || !Number.isInteger(count) || count <= 0 || !out) {
  console.error('usage: make_runs.mjs run|listen N OUT');
  process.exit(2);
}

let seed = 12345;
function random() {
  seed = (seed * 1103515245 + 12345) % 2147483648;
  return seed / 2147483648;
}
const pick = (list) => list[Math.floor(random() * list.length)];

const types = ['takeObjFromPlcmt', 'findPrsInRoom', 'meetPrsAtBeac', 'countObjOnPlcmt', 'tellPrsInfoInLoc', 'guideNameToBeac',
  'bringMeObjFromPlcmt', 'greetClothDscInRm', 'followNameFromBeacToRoom', 'talkInfoToGestPrsInRoom'];
const objects = ['plate', 'cup', 'apple', 'sponge', 'cereal box', 'red wine'];
const places = ['kitchen table', 'tv stand', 'bedside table', 'shelf', 'sink'];
const names = ['Robin', 'Jane', 'Axel', 'Morgan', 'Paris'];
const causes = ['not_found', 'misunderstood:object', 'fault:grasp', 'planner:timeout', 'misunderstood:person', 'unchecked'];

function runLines() {
  const lines = [];
  let ok = 0;
  for (let i = 1; i <= count; i += 1) {
    const type = pick(types);
    const object = pick(objects);
    const place = pick(places);
    const name = pick(names);
    const text = `Take a ${object} from the ${place} and deliver it to ${name}`;
    const solved = random() < 0.7;
    ok += solved ? 1 : 0;
    const frames = [{ task: 'grab', object, from: place }, { task: 'deliver', object, to: { name } }];
    const line = {
      id: `dev-${String(i).padStart(5, '0')}`, type, text, ok: solved,
      reason: solved ? '' : `the ${object} was not on the ${place}`,
      cause: solved ? '' : pick(causes), judged_from: 'expected', trivial: false,
      sim_time: Math.round((20 + random() * 80) * 10) / 10, oracle_time: Math.round((15 + random() * 40) * 10) / 10,
      frames_done: solved ? 2 : Math.floor(random() * 2), frames_total: 2,
      checks: [{ frame: 0, task: 'grab', done: true, what: `the ${object} in hand`, failure: '' },
        { frame: 1, task: 'deliver', done: solved, what: `the ${object} handed to ${name}`, failure: solved ? '' : 'nobody holds it' }],
      parse: frames, expected: frames,
    };
    if (!solved) {
      line.plan = [`navigate to the ${place}`, `find the ${object}`, `grab the ${object}`, `find ${name}`, `deliver the ${object}`];
      line.events = Array.from({ length: 25 }, (_, k) => `t=${(k * 2.5).toFixed(1)} step ${k}: ${k % 3 ? 'moving' : 'looking'} near the ${place}`);
    }
    lines.push(JSON.stringify(line));
  }
  lines.push(JSON.stringify({ summary: true, total: count, ok, rate: ok / count, trivial: 0, judged_from: 'expected', faults: 'none',
    scramble: true, seconds: count * 0.008, errand_version: '0.1.0', by_type: {}, causes: {} }));
  return `${lines.join('\n')}\n`;
}

function listenReport() {
  const voices = {};
  for (const voice of ['en-us', 'en-gb', 'en-us+f3']) {
    voices[voice] = { commands: count, frames_right: Math.floor(count * 0.8), frame_accuracy: 0.8 + random() * 0.1,
      word_error_rate: 0.02 + random() * 0.05, empty_results: 0, ask_backs: 2, acted_on_wrong_frames: 3, heard_by_language_model: 1,
      to_refuse: 4, refused_or_asked: 3, to_serve: count - 4, served_accuracy: 0.625,
      audio_seconds: count * 3, real_time_factor: 0.2 };
  }
  const failures = Array.from({ length: Math.ceil(count / 5) }, (_, i) => ({ id: `dev-${i + 1}`, voice: pick(Object.keys(voices)),
    text: `Greet ${pick(names)} in the kitchen`, heard: `greet ${pick(names)} in the kitchen`, heard_by: 'shapes', ask_back: '',
    words: [['greet', 1], ['jane', 0.42]], shapes_misfit: 16.4,
    why: '[1].person.name: expected "robin", got "jane"' }));
  return `${JSON.stringify({ corpus: 'dev.jsonl', speed: 175, noise_db: -45, seed: 1, voices,
    all: { commands: count * 3, frames_right: Math.floor(count * 2.4), frame_accuracy: 0.8, word_error_rate: 0.04 }, failures }, null, 2)}\n`;
}

const text = kind === 'run' ? runLines() : kind === 'listen' ? listenReport() : null;
if (text === null) {
  console.error(`make_runs.mjs: unknown kind ${kind}`);
  process.exit(2);
}
writeFileSync(out, text);
