name: Grasp
description: Closes the gripper on the handle with a force and checks that something is held.
parameters:
  force_n: { type: float, default: 20.0, description: grip force }
failures:
  GraspMissed: the gripper closed on nothing
