# errand's simulated robot: speeds and durations of its skills, in metres and seconds of
# simulated time, and what it knows to say. docs/simulator.md describes every key.
robot:
  radius: 0.3            # obstacles are inflated by this for path planning
  speed: 0.5             # m/s along the planned path
  goal_tolerance: 0.25   # m
  reach: 1.2             # m from a footprint or a person that the arm and camera reach
  approach_distance: 0.8 # m: how far from a footprint a navigation goal may be
doors:
  width: 0.9             # gap a closed door blocks when its passage is a single point
  open_time: 8.0         # s to open a closed door the robot can open (handle within reach)
  help_wait: 30.0        # s the robot waits at a locked door after asking aloud for help
  help_time: 15.0        # s until someone who came has opened a locked door
arm:
  grasp_time: 4.0
  place_time: 3.0
  retract_time: 1.5
perception:
  time: 2.0              # one look: find, count, describe, recognize
  object_sight_range: 4.0  # m: a look around a room sees objects in sight this near
  person_sight_range: 7.0  # m: ... and people
speech:
  words_per_second: 3.0
  listen_time: 3.0
  hear_wait: 10.0        # hear gives up with "no_answer" after this long
  speaking_distance: 2.5 # m: a person farther away does not hear what the robot says
  hear_script: []        # answers hear takes when the caller scripted none
people:
  speed: 0.4             # people walking when followed or guided
  follow_distance: 1.0
team:
  name: errand
  country: Germany
  affiliation: the errand project
  self_introduction: "Hello, I am errand's robot. I can fetch things, guide people and answer questions."
clock:
  start_time: "10:00"    # clock time at simulated time 0
  date: "2026-07-01"
# The answer set: questions and quizzes the robot can answer (compared case-insensitively).
answers:
  - {question: "What is the capital of Korea?", answer: "Seoul is the capital of Korea."}
  - {question: "How many legs does a spider have?", answer: "A spider has eight legs."}
  - {question: "What is the highest mountain in the world?", answer: "Mount Everest is the highest mountain."}
  - {question: "Which planet is closest to the sun?", answer: "Mercury is closest to the sun."}
  - {question: "What is the boiling point of water?", answer: "Water boils at 100 degrees Celsius at sea level."}
  - {question: "Who painted the Mona Lisa?", answer: "Leonardo da Vinci painted the Mona Lisa."}
  - {question: "What is the largest ocean?", answer: "The Pacific is the largest ocean."}
  - {question: "How many continents are there?", answer: "There are seven continents."}
