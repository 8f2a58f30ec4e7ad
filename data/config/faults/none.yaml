# No faults: every skill does what the ground truth allows.
unreachable_rate: 0.0
unreachable_targets: []
grasp_failure_rate: 0.0
perception_miss_rate: 0.0
misclassification_rate: 0.0
freeze_rate: 0.0
frozen_tasks: []
