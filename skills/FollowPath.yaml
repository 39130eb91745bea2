name: FollowPath
description: Drives the omni base through a path's poses in turn (e.g. from PlanThroughDoor).
ports:
  path: { type: Path, description: "base poses in odom" }
parameters:
  max_duration_s: { type: float, default: 120.0 }
failures:
  ControllerRejected: the base did not reach the path's end in time
