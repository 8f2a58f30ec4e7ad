# How errand's planner monitors and recovers the tasks it runs (see docs/planner.md).
# Times are in seconds of robot time (simulated time in `errand run`).

# Restarts of a failed step (RestartTask) before the planner moves on or tries an alternative.
max_retries: 3
# Seconds between CheckTaskStatus messages while a step runs.
status_check_period: 1.0
# Seconds without any TaskStatus for the running step before the planner stops waiting for it.
watchdog_timeout: 10.0
# Planner-side limit on one step, whatever the skill reports; per task type below.
step_timeout: 600.0
step_timeouts:
  navigate: 300.0
  wait: 900.0
  follow: 900.0
  guide: 900.0
# Seconds a running step may report no change in progress or info before the planner takes it
# for stuck (a frozen skill that still answers), stops it and tries again; 0 turns it off.
stall_timeout: 30.0
stall_timeouts:
  follow: 0     # waits for the person as long as it takes
  hear: 0       # waits for someone to speak
  wait: 0       # waits as long as it was told to, or for the person
  guide: 90.0   # waits for the person to keep up
# Seconds to wait for a stopped task to report that it is ready again.
stop_timeout: 5.0
# The name a person learned without a name gets.
default_learn_name: operator
# How many rooms a person search visits at most, nearest first.
max_search_rooms: 8
# How many candidate objects a category grab tries at most.
max_candidates: 6
# How many more surfaces a grab or object search looks at (nearest rooms first) when the thing
# was at none of its candidates and no place was said: it was moved. 0 turns it off.
max_search_places: 6
