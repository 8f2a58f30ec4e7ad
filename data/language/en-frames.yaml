# What the spoken shapes of en.yaml mean, as task frames (docs/command-frames.md): the data
# `errand generate` writes its commands and their expected frames from (docs/gpsr-test.md).
#
# Each key is a rule of en.yaml's `spoken` section; under it, each alternative of that rule by its
# exact shape text (the generator refuses a shape it has no meaning for, and a meaning for a shape
# that is not there). An alternative has one of:
#   frames: a list of frame templates (rules that say what to do: command, *_next);
#   value:  what the alternative stands for (a place, a thing, a person) in its parent's frames.
# An alternative without either and with exactly one {reference} stands for that reference's
# value; a word list or world list reference stands for its canonical value (a world name, a
# gesture id, a category's singular, ...).
# In a template a string "{name}" is the value of the shape's reference of that name (the second
# {location} of a shape is "{location.2}"), or of a `let` name; a reference left out by an
# [optional part] leaves its field out. "<<" merges an object's fields into the frame. A frames
# value that is itself a list of frames (a *_next rule) is spliced into the list.
#   let:  names the rules after this alternative's own references see: "it" (the thing a
#         later clause says "it" for), "them" (the person said "them" for, without where they
#         are).
#   type: the generator's command kind (command alternatives only).
# `pick_by_next_word: vowel` on a rule: its first alternative before a consonant, its second
# before a vowel (a / an).

a:
  pick_by_next_word: vowel

thing:
  "{object}": {value: {object: "{object}"}}
  "{category}": {value: {category: "{category}"}}

gesture_person:
  "{gesture_word} person": {value: {gesture: "{gesture_word}"}}
  "person {gesture_phrase}": {value: {gesture: "{gesture_phrase}"}}

described_person:
  "{pose_word} person": {value: {pose: "{pose_word}"}}
  "person {pose_phrase}": {value: {pose: "{pose_phrase}"}}

described_persons:
  "{gesture_word} persons": {value: {gesture: "{gesture_word}"}}
  "persons {gesture_phrase}": {value: {gesture: "{gesture_phrase}"}}
  "{pose_word} persons": {value: {pose: "{pose_word}"}}
  "persons {pose_phrase}": {value: {pose: "{pose_phrase}"}}

clothed_person:
  "person wearing {a} {color} {garment}": {value: {clothing: {color: "{color}", garment: "{garment}"}}}

command:
  "{v_navigate} to the {place} then {there_next}":
    type: goToLoc
    frames: [{task: navigate, to: "{place}"}, "{there_next}"]
  "{v_grab} {a} {thing} from the {placement} and {holding_next}":
    type: takeObjFromPlcmt
    let: {it: "{thing}"}
    frames: [{task: grab, "<<": "{thing}", from: "{placement}"}, "{holding_next}"]
  "{v_find} {a} {thing} in the {room} then {found_object_next}":
    type: findObjInRoom
    let: {it: "{thing}"}
    frames: [{task: find_object, "<<": "{thing}", at: "{room}"}, "{found_object_next}"]
  "{v_find} a {described_person} in the {room} and {found_person_next}":
    type: findPrsInRoom
    let: {them: "{described_person}"}
    frames: [{task: find_person, person: {"<<": "{described_person}", at: "{room}"}}, "{found_person_next}"]
  "{v_meet} {name} in the {room} and {found_person_next}":
    type: meetPrsAtBeac
    let: {them: {name: "{name}"}}
    frames: [{task: find_person, person: {name: "{name}", at: "{room}"}}, "{found_person_next}"]
  "{v_greet} {name} in the {room} and {found_person_next}":
    type: greetNameInRm
    let: {them: {name: "{name}"}}
    frames: [{task: greet, person: {name: "{name}", at: "{room}"}}, "{found_person_next}"]
  "{v_greet} the {clothed_person} in the {room} and {found_person_next}":
    type: greetClothDscInRm
    let: {them: "{clothed_person}"}
    frames: [{task: greet, person: {"<<": "{clothed_person}", at: "{room}"}}, "{found_person_next}"]
  "{v_meet} {name} at the {location} then {v_find} them in the {room}":
    type: meetNameAtLocThenFindInRm
    frames:
      - {task: find_person, person: {name: "{name}", at: "{location}"}}
      - {task: find_person, person: {name: "{name}", at: "{room}"}}
  "{v_bring} me {a} {object} from the {placement}":
    type: bringMeObjFromPlcmt
    frames:
      - {task: grab, object: "{object}", from: "{placement}"}
      - {task: deliver, object: "{object}", to: me}
  "{v_talk} me how many {categories} there are on the {placement}":
    type: countObjOnPlcmt
    frames: [{task: count, what: objects, category: "{categories}", at: "{placement}"}]
  "{v_talk} me how many {described_persons} are in the {room}":
    type: countPrsInRoom
    frames: [{task: count, what: persons, person: "{described_persons}", at: "{room}"}]
  "{v_talk} me how many people in the {room} are wearing {color} {garments}":
    type: countClothPrsInRoom
    frames: [{task: count, what: persons, person: {clothing: {color: "{color}", garment: "{garments}"}}, at: "{room}"}]
  "{v_talk} me what is the {property} object on the {placement}":
    type: tellObjPropOnPlcmt
    frames: [{task: describe, property: "{property}", at: "{placement}"}]
  "{v_talk} me what is the {property} {category} on the {placement}":
    type: tellCatPropOnPlcmt
    frames: [{task: describe, property: "{property}", category: "{category}", at: "{placement}"}]
  "{v_talk} me the {info} of the person {in_room_or_at_location}":
    type: tellPrsInfoInLoc
    frames: [{task: tell_info, info: "{info}", about: {at: "{in_room_or_at_location}"}, to: me}]
  "{v_talk} the {info} of the person at the {location} to the person at the {location}":
    type: tellPrsInfoAtLocToPrsAtLoc
    frames: [{task: tell_info, info: "{info}", about: {at: "{location}"}, to: {at: "{location.2}"}}]
  "{v_talk} {topic} to the {gesture_person} in the {room}":
    type: talkInfoToGestPrsInRoom
    frames: [{task: talk, topic: "{topic}", to: {"<<": "{gesture_person}", at: "{room}"}}]
  "{v_answer} the {answer_kind} of the {gesture_person} in the {room}":
    type: answerToGestPrsInRoom
    frames: [{task: answer, kind: "{answer_kind}", person: {"<<": "{gesture_person}", at: "{room}"}}]
  "{v_follow} {name} from the {location} to the {place}":
    type: followNameFromBeacToRoom
    frames: [{task: follow, person: {name: "{name}"}, from: "{location}", to: "{place}"}]
  "{v_follow} the {described_person} {in_room_or_at_location}":
    type: followPrsAtLoc
    frames: [{task: follow, person: {"<<": "{described_person}", at: "{in_room_or_at_location}"}}]
  "{v_guide} {name} from the {location} to the {place}":
    type: guideNameFromBeacToBeac
    frames: [{task: guide, person: {name: "{name}"}, from: "{location}", to: "{place}"}]
  "{v_guide} the {described_person} from the {location} to the {place}":
    type: guidePrsFromBeacToBeac
    frames: [{task: guide, person: "{described_person}", from: "{location}", to: "{place}"}]
  "{v_guide} the {clothed_person} from the {location} to the {place}":
    type: guideClothPrsFromBeacToBeac
    frames: [{task: guide, person: "{clothed_person}", from: "{location}", to: "{place}"}]

there_next:
  "{v_find} {a} {thing} and {found_object_next}":
    let: {it: "{thing}"}
    frames: [{task: find_object, "<<": "{thing}"}, "{found_object_next}"]
  "{v_find} the {described_person} and {found_person_next}":
    let: {them: "{described_person}"}
    frames: [{task: find_person, person: "{described_person}"}, "{found_person_next}"]
  "{v_meet} {name} and {found_person_next}":
    let: {them: {name: "{name}"}}
    frames: [{task: find_person, person: {name: "{name}"}}, "{found_person_next}"]

found_object_next:
  "{v_grab} it and {holding_next}":
    frames: [{task: grab, "<<": "{it}"}, "{holding_next}"]

holding_next:
  "{v_place} it on the {placement}":
    frames: [{task: place, "<<": "{it}", on: "{placement}"}]
  "{v_bring} it to me":
    frames: [{task: deliver, "<<": "{it}", to: me}]
  "{v_bring} it to {name} in the {room}":
    frames: [{task: deliver, "<<": "{it}", to: {name: "{name}", at: "{room}"}}]
  "{v_bring} it to the {described_person} in the {room}":
    frames: [{task: deliver, "<<": "{it}", to: {"<<": "{described_person}", at: "{room}"}}]

found_person_next:
  "{v_talk} {topic}":
    frames: [{task: talk, topic: "{topic}"}]
  "{v_answer} a {answer_kind}":
    frames: [{task: answer, kind: "{answer_kind}"}]
  "{v_follow} them [to the {place}]":
    frames: [{task: follow, person: "{them}", to: "{place}"}]
  "{v_guide} them to the {place}":
    frames: [{task: guide, person: "{them}", to: "{place}"}]
