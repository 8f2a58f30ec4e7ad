# errand's English language file: the words of commands that are not names of things in a world.
# Names of rooms, locations, objects, categories, people and person attributes come from the
# world and the knowledge base. Phrases are lower case; apostrophes are dropped ("i'd" -> "id").
# A phrase may appear under several keys: the parser decides by the words around it (the verb
# "take" is grab with an object and guide with a person). See docs/language.md.

# Verb classes. The parser knows what each class means; add words to a class freely.
verbs:
  navigate: [go, navigate, move, drive, walk, head, proceed, travel, "make your way", "get yourself",
             going, "head over", "go over", "come", gone, went, been, "come back", "get back"]
  find: [find, locate, "look for", "search for", "seek", "spot", "look around for", "search the room for",
         "try to find", finding, locating, "look out for", "find out where", detect, "check for",
         found, located, see, spot, "look around", "looked for", "searched for"]
  meet: [meet, "meet with", "go meet", "meet up with", meeting, met, approach, "go up to", "walk up to", "come up to"]
  grab: [take, grab, grasp, grip, get, fetch, "pick up", collect, obtain, "pick", taking,
         grabbing, retrieve, fetching, getting, "get hold of", "take hold of", took, taken, grabbed, got, fetched,
         "picked up", collected, clear, "clear away"]
  bring: [bring, deliver, give, hand, carry, serve, "hand over", "pass", bringing, delivering,
          giving, "bring over", "bring back", return, brought, delivered, gave, given, handed, carried, served]
  want: ["i want", "i need", "i would like", "id like", "i wish to have", "i would love"]
  place: [put, place, set, release, drop, leave, "put down", "set down", store, placing, putting,
          "put away", placed, stored, dropped]
  greet: [greet, salute, "say hello to", "say hi to", "introduce yourself to", "introduce yourself",
          "present yourself to", "present yourself", "wave to", "wave at", "greeting", greeted, "said hello to",
          saluted, "introduced yourself to"]
  follow: [follow, "go after", "walk behind", "walk after", following, "come after", followed, "tail", trail]
  guide: [guide, escort, lead, take, bring, accompany, "show the way", guiding, escorting, leading,
          taking, accompanying, conduct, usher, walk, guided, escorted, led, took, accompanied]
  talk: [say, tell, speak, talk, state, inform, report, "let know", announce, telling, saying, share, "find out"]
  answer: [answer, "respond to", "reply to", respond, reply, answering, "solve", answered]
  count: [count, counting]
  hear: [hear, listen, "listen to"]
  stop: [stop, abort, halt, cancel, "stop everything"]
  continue: [continue, resume, "go on", "carry on", "keep going"]
  # Version 2: wait for a person ("wait until Jane comes") or for a time ("wait 30 seconds").
  wait: [wait, "hang on", "hold on", stay, "wait around", remain, waiting, "stay put"]

# Tasks whose frame is just the task and one person or object: add a task here to get
# {"task": <task>, "person": ...} or {"task": <task>, "object": ...} with no code change.
simple_tasks:
  learn: [learn, memorize, memorise, remember, "get to know", "learn the face of"]
  recognize: [recognize, recognise, identify, "find out who"]

# Tasks said of one place, or of none (then the place is where the robot stands): add a task
# here to get {"task": <task>, "at": ...} or {"task": <task>} with no code change. A person or
# a thing in the clause is refused. The planner decides what the place means for the task
# ("open the door to the kitchen": the kitchen's door on the robot's way).
place_tasks:
  open_door: ["open the door", "open a door", "open that door", "open this door", "open the doorway",
              "open up the door", "get the door", open, "open up"]
  wave: [wave, "wave your arm", "wave your hand", "wave goodbye"]

prepositions:
  to: [to, into, towards, toward, "over to", "up to", "to go to", "all the way to", until, till]
  from: [from, "out of", "off", "away from", "off of"]
  on: [on, onto, upon, "on top of", "over"]
  at: [at, in, inside, near, by, beside, "next to", within, "close to", around, "located at",
       "located in", "standing at", "standing by", "sitting at", "over at", "in the area of", "close by"]
  of: [of]
  with: [with]
  for: [for]

pronouns:
  it: [it, "that one", "this one"]
  person: [them, him, her, they, he, she, "that person", "this person", "the same person"]
  me: [me, myself, "to me", "us", "the operator", "the user"]
  here: [here, "in front of you", "in front of the robot", "right here"]
  there: [there, "that place", "that spot", "over there"]
  self: [yourself, you]

words:
  article: [the, a, an, some, any, one, these, those, my, their, his, your, another, "a single", "an available"]
  filler: [please, kindly, now, quickly, "right now", robot, "hey robot", "ok robot", "okay robot", hey,
           "could you", "can you", "would you", "will you", "could you please", "can you please",
           "would you please", "would you kindly", "i would like you to", "id like you to",
           "i want you to", "i need you to", "would you mind", "be so kind as to", "go ahead and",
           just, "first", "first of all", "start by", "begin by", "to start", "once there", "when you get there",
           "once you are there", "when there", "there are", "there is", "are there", "is there",
           "what", "which", "what is", "whats", "which is",
           "make sure to", "make sure you", "try to", "i", "go and",
           "exactly", "currently", "located",
           "actually", "immediately",
           "again", "back", "pls", "thanks", "thank you", "available", "up",
           um, uh, erm, hmm, well, oh, so, okay, ok, "though", still, left, "right now", "for us", "tonight",
           "do you know", "any idea", "id like to know", "i would like to know", "i want to know",
           "i wonder", "can you check", check, "you can", "you could", "you are able to", "youre able to",
           "that instead", "instead", "we", "do you", theres, "there was", "there were",
           "dont forget to", "do not forget to", "remember to", "be sure to", "never forget to"]
  connective: [and, then, "and then", "after that", afterwards, afterward, next, finally, "once done",
               "when done", "after which", "once you have done that", "when you are done", "lastly",
               also, plus, "followed by", "and after that", "then please", "once finished",
               "subsequently", "once youve done that", "after this", "and finally", "and also", but, "but also"]
  person_noun: [person, someone, somebody, man, woman, guy, lady, individual, human, guest, visitor,
                anyone, anybody, whoever, "the one", "people", persons, men, women, guests,
                individuals, humans, visitors, folks, "everyone", "everybody", "ones", "kid",
                "child", "boy", "girl", "gentleman"]
  person_plural: [people, persons, men, women, guests, individuals, humans, visitors, folks, everyone,
                  everybody, ones]
  object_noun: [object, objects, thing, things, item, items, something, anything, stuff]
  wearing: [wearing, "dressed in", wears, "who wears", "that wears", "clad in", "who has on",
            "that has on", "sporting", "having on", "who is wearing", "wear"]
  relative: [who, that, which, whos, thats, "who is", "that is", is, are, "who are", "that are", "who has",
             "which is", "which are",
             "that has", "who have", has, have, having,
             "somewhere", "while", "being"]
  how_many: ["how many", "the number of", "number of", "how much", "the amount of", "count of"]
  condition: [if, "in case", "should", "check if", "check whether", "see if", "see whether", "if you see",
              "if you find", "in case you find"]
  negation: [cannot, cant, "can not", "are unable to", "fail to", "dont", "do not", "couldnt", "could not",
             not, "are not able to", "arent able to", "unable to", "fails to", "doesnt", "does not",
             "no", "wont", "is not", "isnt", "there is no", "theres no", "dont bother", "dont bother to",
             "do not bother", "no need to", "theres no need to", "there is no need to", "you dont have to",
             "dont have to", "you do not have to", "you dont need to", "dont need to", "never"]
  otherwise: [otherwise, "or else", "if not", else, "if that fails", "if you cant",
              "if you cannot", "failing that", "if it fails", "if this fails", "if that is not possible",
              "if it is not possible", "if not possible", "alternatively", "if you can not"]
  # Version 2 (docs/language.md). A correction replaces what was said just before in the same
  # role ("bring me the coke, no, the pepsi"); "except" names what must not be chosen.
  correction: ["no", sorry, "i mean", "i meant", actually, rather, "or rather", "make that", "make it",
               "no wait", "wait no", "sorry i mean", "no sorry", oops, "scratch that", "correction",
               "or actually", "no no", "not that", "change that to"]
  except: ["but not", except, "except for", "anything but", "just not", "other than", "apart from",
           "excluding", "anything except", "but no", "only not", "any but", "but never", "instead of",
           "rather than", "in place of"]
  # Word order: "but first X" and "before that, X" happen before what was said; "before X, Y"
  # puts Y first; "after you X", "once you X" put X first.
  first: ["but first", "but before that", "before that", "but before", "first though"]
  before: [before, "before you", "before youve", "before you have"]
  after: ["after you", "after youve", "after you have", "after youre", "once you", "once youve", "once youre",
          "once you have", "once you are", "when you", "when youve", "when youre", "when you have", "as soon as",
          "as soon as you", "as soon as youve", "whenever you", "after having", "when", once, whenever, after]
  # Wait until a person comes: the words for coming, and those for the operator coming back.
  arrival: [comes, arrives, "shows up", "turns up", "gets here", "gets there", "comes back", "returns", "is back",
            "is here", "appears", "come", "arrive", "show up", "gets back", "walks in", "comes in"]
  arrival_me: ["i come", "i come back", "im back", "i am back", "i return", "i get back", "i arrive", "i get here",
               "i am here", "im here", "i call you", "i tell you", "i get there"]
  # Never taken for a misheard name: ordinary words that happen to be close to one.
  known_words: [waiting, being, living, lounge, dining, kitchen, bring, give, bottle, please, carefully, politely, nearby, near, there, where, when,
                while, kind, room, spot, area, place, table, cool, look, book, good, food, moving, making,
                taking, waking, calling, sitting, saying, telling, having, holding, hiding, liking,
                person, persons, arm, arms, hand, hands, left, right, up, down, raised, lifted, raising,
                lifting, pointing, waving, standing, lying, laying, seated, sat, sit, stand, lie, after,
                before, what, which, whom, whose, there, their, his, her, its, your, our, time, today,
                tomorrow, day, date, week, month, team, name, names, country, affiliation, about,
                something, joke, hello, hi, goodbye, bye, lisa, next, task, yes, no, okay, alright,
                sure, thanks, thank, you, yourself, let, lets, know, want, need, like, would, could,
                should, shall, will, must, may, might, can, cant, cannot, also, every, each, all, both,
                either, neither, other, others, another, same, different, front, back, behind,
                beside, inside, outside, top, bottom, side, them, they, those, these, this, that,
                gone, done, went, been, seen, had, has, have, having, did, does, do, doing, was, were, are, is,
                youve, youre, ive, im, weve, were, theyre, theyve, id, youd, hes, shes, thats, whats, wheres,
                dont, doesnt, didnt, isnt, arent, wasnt, wont, cant, shouldnt, wouldnt, couldnt, need, needs,
                bother, touch, open, close, turn, cook, clean, wash, make, switch, call, play, buy, order, fix]

properties:
  biggest: [biggest, "the biggest"]
  largest: [largest]
  smallest: [smallest, tiniest, littlest]
  heaviest: [heaviest]
  lightest: [lightest]
  thinnest: [thinnest, slimmest, skinniest, narrowest]

info:
  name: [name, "name of", called]
  pose: [pose, posture, "body pose", position]
  gesture: [gesture, "hand gesture"]

answer_kinds:
  question: [question, questions, "question of", "inquiry"]
  quiz: [quiz, quizzes, "quiz question", riddle, trivia]

# Version 2: how many things ("both cups", "all the drinks"): "all" or a whole number >= 2.
quantities:
  all: [all, "all the", "all of the", every, each, "all of", "every single", "each of the", "each and every"]
  "2": [both, "both of", "both the", "both of the", "a couple of", "a couple", "a pair of", couple]
  "3": ["a few"]

# Numbers said as words (digits are read as numbers too).
numbers:
  "1": ["a single"]
  "2": [two]
  "3": [three]
  "4": [four]
  "5": [five]
  "6": [six]
  "7": [seven]
  "8": [eight]
  "9": [nine]
  "10": [ten]
  "11": [eleven]
  "12": [twelve]
  "15": [fifteen]
  "20": [twenty]
  "30": [thirty]
  "40": [forty]
  "45": [forty five]
  "50": [fifty]
  "60": [sixty]
  "90": [ninety]

# Units of time for "wait 30 seconds", "wait a minute and a half".
durations:
  second: [second, seconds, sec, secs]
  minute: [minute, minutes, min, mins]
  hour: [hour, hours]
  half: ["and a half", "half"]

# Questions the robot answers (tell_info): where a thing or person is, what is on a place, and
# whether a thing or person is somewhere. "is" and "are" ask about presence only at the start of
# a question ("is Jane in the kitchen?").
asking:
  location: [where, wheres, "where is", "where are", "where can i find", "where i can find", "where did i put",
             "where did i leave", "where do i find", "where could i find", "where can we find", "where to find",
             "where we can find", "where did you see", "where you saw", "where is located", "the location of",
             "where might i find", "where would i find", "where have i put", "where i put", "where i left",
             "where did we put", "where do we keep", "where we keep", "where he can find", "where she can find",
             "where they can find", "where you can find", "where can he find", "where can she find"]
  contents: ["whats on", "what is on", "whats in", "what is in", "what is there on", "what is there in",
             "whats there on", "whats there in", "what have we got in", "what have we got on", "what do we have in",
             "what do we have on", "whats inside", "what is inside", "what is lying on", "what is on top of",
             "whats on top of", "what can be found on", "what can be found in", "what is sitting on", "what things are on",
             "what things are in", "what objects are on", "what objects are in", "what items are on",
             "what items are in", "what is stored in", "whats stored in", "what lies on", "what there is on",
             "what there is in", "what is currently on", "what is currently in"]
  presence: ["is there", "are there", "is there any", "are there any", "is there a", "is there an", "do we have",
             "do we have any", "do we still have", "do you see", "do you see any", "whether", "whether there is",
             "whether theres", "whether there are", "whether there is any", "whether there are any", "is", "are",
             "is there still", "are there still", "do we have a", "can you see", "have we got", "have we got any",
             "let me know if", "let me know whether", "tell me if", "can you tell me if", "could you tell me if",
             "find out if", "find out whether"]

# Extra ways to say knowledge-base attributes (the knowledge base lists the usual ones).
# "their" in a phrase also matches "his", "her", "the" and nothing.
attribute_phrases:
  gesture:
    waving: [waving, "waving their hand", "waving their hands", "who waves", "waves", "waving at me",
             "waving hello", "that waves", "with a waving hand"]
    raising_left_arm: ["raising their left arm", "raising their left hand", "with their left arm up",
                       "with their left arm raised", "with their left hand up", "with their left hand raised",
                       "left arm raised", "left arm up", "left hand up", "left hand raised",
                       "lifting their left arm", "holding up their left arm", "holding their left arm up",
                       "who raises their left arm", "that raises their left arm", "raises their left arm",
                       "with a raised left arm", "with raised left arm", "with their left arm in the air", "their left arm raised", "their left arm up", "their left hand up",
                       "their left hand raised"]
    raising_right_arm: ["raising their right arm", "raising their right hand", "with their right arm up",
                        "with their right arm raised", "with their right hand up", "with their right hand raised",
                        "right arm raised", "right arm up", "right hand up", "right hand raised",
                        "lifting their right arm", "holding up their right arm", "holding their right arm up",
                        "who raises their right arm", "that raises their right arm", "raises their right arm",
                        "with a raised right arm", "with raised right arm", "with their right arm in the air", "their right arm raised", "their right arm up", "their right hand up",
                        "their right hand raised"]
    pointing_left: ["pointing to the left", "pointing left", "pointing leftward", "pointing leftwards",
                    "who points left", "points to the left", "points left", "pointing towards the left",
                    "pointing at the left", "pointing to their left"]
    pointing_right: ["pointing to the right", "pointing right", "pointing rightward", "pointing rightwards",
                     "who points right", "points to the right", "points right", "pointing towards the right",
                     "pointing at the right", "pointing to their right"]
  pose:
    sitting: [sitting, seated, "sitting down", "who sits", "sits", "sat down", "taking a seat"]
    standing: [standing, "standing up", "who stands", "stands", "on their feet", upright]
    lying: [lying, "lying down", laying, "laying down", "who lies", "lies", "lying on the floor",
            "reclining"]
  topic:
    self_introduction: ["something about yourself", "about yourself", "who you are", "your introduction",
                        "a few words about yourself", "introduce yourself", "your self introduction",
                        "a bit about yourself", "something about you"]
    time: ["the time", time, "what time it is", "the current time", "what the time is", "the hour",
           "whats the time", "what time is it"]
    date_today: ["what day is today", "what day it is today", "todays date", "the date today",
                 "the date of today", "the date", "what day it is", "what today is", "the current date",
                 "today", "what the date is", "whats the date", "what is the date", "what date it is"]
    date_tomorrow: ["what day is tomorrow", "what day it is tomorrow", "tomorrows date", "the date tomorrow",
                    "the date of tomorrow", "what tomorrow is", "tomorrow", "what day tomorrow is",
                    "what date it will be tomorrow", "what day it will be tomorrow"]
    team_name: ["your teams name", "the name of your team", "your team name", "the team name",
                "what your team is called", "your team s name", "the teams name"]
    team_country: ["your teams country", "the country of your team", "your team country",
                   "where your team is from", "which country your team is from", "the teams country",
                   "what country your team is from", "your teams home country"]
    team_affiliation: ["your teams affiliation", "the affiliation of your team", "your team affiliation",
                       "your affiliation", "the teams affiliation", "what your team is affiliated with",
                       "which institution your team belongs to", "your teams institution"]
    weekday: ["the day of the week", "what day of the week it is", "the weekday", "which day of the week it is",
              "what day of the week is it", "the current weekday", "day of the week", "what weekday it is"]
    day_of_month: ["the day of the month", "what day of the month it is", "which day of the month it is",
                   "day of the month", "the date of the month", "what day of the month is it"]

# What the robot asks back when a slot is missing; {thing} is the object, person or place known.
questions:
  navigate.to: "Where should I go?"
  find.target: "What should I look for?"
  grab.object: "What should I take?"
  bring.object: "What should I bring?"
  place.object: "What should I put down?"
  place.on: "Where should I put {thing}?"
  greet.person: "Whom should I greet?"
  follow.person: "Whom should I follow?"
  guide.person: "Whom should I guide?"
  guide.to: "Where should I guide {thing}?"
  talk.content: "What should I say?"
  answer.kind: "Should I answer a question or a quiz?"
  count.what: "What should I count?"
  count.at: "Where should I count {thing}?"
  describe.at: "Where should I look?"
  tell_info.about: "Whom should I tell about?"
  task.person_or_object: "Whom or what do you mean?"
  task.place: "Where do you mean?"
  hear.text: "What should I listen for?"
  wait.what: "Whom should I wait for, or for how long?"
  ask.about: "What do you want to know about?"
  unknown_word: "I do not know '{thing}'. What do you mean?"
  unknown_task: "I cannot do that. What else should I do?"
  unused_verb: "I did not understand the part with '{thing}'. What should I do?"
  unused_time: "I did not understand what the time is for. What should I do?"
  unused_half: "I cannot do the part with '{thing}'. How many do you mean?"
  unused_name: "I did not understand what '{thing}' is for. What should I do?"
  how_many_things: "How many {thing} do you mean?"
  negated_detail: "I cannot do the part with '{thing}'. What should I do?"
  thing_as_place: "I did not understand the part with 'from the {thing}'. Where should I take it from?"
  condition.then: "What should I do if so?"
  declined.what: "What should I not do?"
  person_by_person: "I can only find a person by their name, look or place. Where is {thing}?"
  reference: "Which one do you mean by '{thing}'?"
  did_you_mean: "Did you mean '{thing}'?"
  none: "What should I do?"

# Understood when typed, not listened for: each sounds like a phrase commands say far more often,
# and a recogniser that may hear it hears it mostly for that one ("tail" for "tell").
unheard: [tail]

# The shapes commands are usually said in: what the robot listens for first (docs/voice.md). These
# are the RoboCup@Home GPSR generator's command shapes in errand's words. Each rule is a list of
# alternatives made of words, {rule} references and [optional parts]; "command" is a whole
# command. A {name} is a rule of this section; else the usual form of a world or knowledge list:
# room, location, placement (locations things are put on), object, category, categories, name,
# color, garment, garments, topic, property, info, answer_kind, gesture_word / gesture_phrase and
# pose_word / pose_phrase (one-word and longer phrases); else a list of this file: v_<verb class>,
# p_<preposition>, r_<pronoun>, w_<words>. Reworded commands outside these shapes are still
# heard, by the broader grammar of clauses made from the lists above.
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
