name: LookAt
description: Points the head RGB-D camera at a point (in odom), or at the default door-search pose when no target is given.
ports:
  target: { type: Point, default: null, description: "point to look at, [x, y, z] in odom; null looks straight ahead and slightly down" }
parameters:
  pan_rad: { type: float, default: 0.0, description: head pan used when no target is given (to search to the sides) }
  tilt_default_rad: { type: float, default: -0.35, description: "head tilt used when no target is given, or with pan_only" }
  pan_only: { type: bool, default: false, description: "turn only the pan toward the target and tilt to tilt_default_rad" }
  settle_s: { type: float, default: 0.3, description: wait after the head stops so the cloud is sharp }
failures:
  HeadUnreachable: the pan/tilt needed is outside the head's joint limits
