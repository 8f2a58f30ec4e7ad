# A rough day, as a sceptical referee sets it: doors closed (some the robot opens itself, some
# locked: it goes around, asks aloud for someone to open them, or gives up), skills that
# freeze, grasps that slip, people who walk away while the robot comes to them, answers
# misheard, things seen that are not there. Each fault is drawn again on every try, except
# the doors, which are closed once at the start.
unreachable_rate: 0.05
unreachable_targets: []
grasp_failure_rate: 0.25
perception_miss_rate: 0.08
misclassification_rate: 0.05
freeze_rate: 0.03
frozen_tasks: []
false_detection_rate: 0.03
closed_door_rate: 0.3
openable_door_share: 0.85
door_help_rate: 0.5        # at a locked door the robot asks aloud; half the time someone comes
person_walks_away_rate: 0.15
mishear_rate: 0.08
