name: OpenWithTSR
description: One opening step - moves the handle by an increment along the current kinematic-model hypothesis inside its Task Space Region, with the hand compliant across the motion; records the handle trajectory and the wrench.
ports:
  model: { type: KinematicModel, default: null, description: "the hypothesis to follow; null assumes a prismatic pull along the door normal (thesis)" }
  trajectory: { direction: inout, type: Trajectory, description: "observed handle positions, extended by this step" }
  opening: { direction: output, type: float, description: "opening reached so far (rad or m)" }
parameters:
  step_rad: { type: float, default: 0.08, description: increment for revolute hypotheses }
  step_m: { type: float, default: 0.03, description: increment for prismatic hypotheses }
  mismatch_force_n: { type: float, default: 18.0, description: constraint force that marks the hypothesis as wrong (below the slip limit) }
failures:
  ModelMismatch: the constraint force grew past the threshold
  GripperSlipped: the handle slipped out of the gripper
  IkUnreachable: the next step along the region is out of reach
