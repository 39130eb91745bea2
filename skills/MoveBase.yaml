name: MoveBase
description: Drives the omni base to a pose in odom.
ports:
  goal: { type: Pose }
parameters:
  max_duration_s: { type: float, default: 30.0 }
failures:
  ControllerRejected: the base could not reach the goal
