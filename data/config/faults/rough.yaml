# A rough day, as a sceptical referee sets it: doors closed (some the robot opens itself, some
# it must go around or give up on), skills that freeze, grasps that slip, people who walk away
# while the robot comes to them, answers misheard, things seen that are not there. Each fault
# is drawn again on every try, except the doors, which are closed once at the start.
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
person_walks_away_rate: 0.15
mishear_rate: 0.08
