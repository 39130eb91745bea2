name: Grasp
description: Closes the gripper on the handle with a force and checks that something is held.
ports:
  handle: { type: Handle, default: null, description: "the handle being grasped (EstimateGrasp): the first one grasped in a run anchors the learner's priors" }
  hold: { direction: inout, type: Hold, default: null, description: "the grasp: wrench zero at rest, palm point, grasp number (one more than the hold it replaces) and the anchor frame" }
parameters:
  force_n: { type: float, default: 30.0, description: "grip force (the HSR grip then holds 0.8 x 30 = 24 N)" }
failures:
  GraspMissed: the gripper closed on nothing
