# Transient faults like a real robot's: each is drawn again on every try, so a retry can win.
unreachable_rate: 0.05        # a navigation finds its way blocked
unreachable_targets: []       # ids or names never reachable (none by default)
grasp_failure_rate: 0.15      # a grasp slips: "grasp_failed"
perception_miss_rate: 0.05    # each thing in view is overlooked
misclassification_rate: 0.03  # a wrong object is taken for the one sought
freeze_rate: 0.0              # a run never reports (the timeout ends it)
frozen_tasks: []              # task types whose every run freezes
false_detection_rate: 0.01    # a look reports something that is not there
closed_door_rate: 0.0         # doors closed at the start (see rough.yaml)
openable_door_share: 0.0
door_help_rate: 0.0           # someone opens a locked door the robot asks about
person_walks_away_rate: 0.0   # a person walks off while approached
mishear_rate: 0.0             # an answer is misheard
