verbs:
  navigate: [go]
  find: [find]
spoken:
  command:
    - "{v_navigate} to the {place} then {there_next}"
    - "{v_grab} {a} {thing} from the {placement} and {holding_next}"
    - "{v_find} {a} {thing} in the {room} then {found_object_next}"
    - "{v_find} a {described_person} in the {room} and {found_person_next}"
    - "{v_meet} {name} in the {room} and {found_person_next}"
    - "{v_greet} {name} in the {room} and {found_person_next}"
    - "{v_greet} the {clothed_person} in the {room} and {found_person_next}"
    - "{v_meet} {name} at the {location} then {v_find} them in the {room}"
    - "{v_bring} me {a} {object} from the {placement}"
    - "{v_talk} me how many {categories} there are on the {placement}"
    - "{v_talk} me how many {described_persons} are in the {room}"
    - "{v_talk} me how many people in the {room} are wearing {color} {garments}"
    - "{v_talk} me what is the {property} object on the {placement}"
    - "{v_talk} me what is the {property} {category} on the {placement}"
    - "{v_talk} me the {info} of the person {in_room_or_at_location}"
    - "{v_talk} the {info} of the person at the {location} to the person at the {location}"
    - "{v_talk} {topic} to the {gesture_person} in the {room}"
    - "{v_answer} the {answer_kind} of the {gesture_person} in the {room}"
    - "{v_follow} {name} from the {location} to the {place}"
    - "{v_follow} the {described_person} {in_room_or_at_location}"
    - "{v_guide} {name} from the {location} to the {place}"
    - "{v_guide} the {described_person} from the {location} to the {place}"
    - "{v_guide} the {clothed_person} from the {location} to the {place}"
  there_next:
    - "{v_find} {a} {thing} and {found_object_next}"
    - "{v_find} the {described_person} and {found_person_next}"
    - "{v_meet} {name} and {found_person_next}"
  found_object_next:
    - "{v_grab} it and {holding_next}"
  holding_next:
    - "{v_place} it on the {placement}"
    - "{v_bring} it to me"
    - "{v_bring} it to {name} in the {room}"
    - "{v_bring} it to the {described_person} in the {room}"
  found_person_next:
    - "{v_talk} {topic}"
    - "{v_answer} a {answer_kind}"
    - "{v_follow} them [to the {place}]"
    - "{v_guide} them to the {place}"
  place: ["{room}", "{location}"]
  thing: ["{object}", "{category}"]
  a: [a, an]
  in_room_or_at_location: ["in the {room}", "at the {location}"]
  gesture_person: ["{gesture_word} person", "person {gesture_phrase}"]
  described_person: ["{gesture_person}", "{pose_word} person", "person {pose_phrase}"]
  described_persons: ["{gesture_word} persons", "persons {gesture_phrase}", "{pose_word} persons", "persons {pose_phrase}"]
  clothed_person: ["person wearing {a} {color} {garment}"]
