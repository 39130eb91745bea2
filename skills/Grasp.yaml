name: Grasp
description: Closes the gripper on the handle with a force and checks that something is held.
parameters:
  force_n: { type: float, default: 30.0, description: "grip force (the HSR grip then holds 0.8 x 30 = 24 N)" }
failures:
  GraspMissed: the gripper closed on nothing
