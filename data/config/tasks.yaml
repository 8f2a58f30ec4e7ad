# Timeouts of errand's task types, in seconds of the skill side's clock (simulated seconds in
# the simulator). A task that reports no outcome within its timeout goes to ERROR with reason
# "timeout" (thesis 3.2.6: "timed" tasks). 0 means untimed. A StartTask parameter "timeout"
# overrides these for one request.
default_timeout: 120
timeouts:
  navigate: 240
  find_object: 60
  grab: 60
  place: 60
  deliver: 240
  find_person: 90
  greet: 30
  follow: 600
  guide: 600
  talk: 60
  answer: 60
  count: 60
  describe: 60
  tell_info: 60
  learn: 60
  recognize: 60
  hear: 30
  wave: 20
  wait: 900
  open_door: 90
