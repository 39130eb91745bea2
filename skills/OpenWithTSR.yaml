name: OpenWithTSR
description: One opening step - moves the handle by an increment along the current kinematic-model hypothesis inside its Task Space Region, with the hand compliant across the motion; records the handle trajectory and the wrench.
ports:
  hold: { type: Hold, default: null, description: "the grasp (Grasp, Unlatch): its wrench zero shows the force built up over the steps; without one the wrench is zeroed now" }
  model: { type: KinematicModel, default: null, description: "the hypothesis to follow; null assumes a straight pull (or push) along the door normal (thesis)" }
  opens: { type: string, default: null, description: "which way the door opens from the grasp, pull or push (Unlatch); null: pull" }
  trajectory: { direction: inout, type: Trajectory, description: "observed handle positions, extended by this step" }
  opening: { direction: output, type: float, description: "opening reached so far (rad or m)" }
  handle_at: { direction: output, type: Point, description: "where the handle is now (odom): where to look after a slip" }
parameters:
  step_rad: { type: float, default: 0.17453292519943295, description: "increment for revolute hypotheses (10 degrees)" }
  step_m: { type: float, default: 0.05, description: increment for prismatic hypotheses and the straight pull }
  walk_with_door: { type: bool, default: false, description: "along a hinged door, the base first carries the arm unchanged with the hand (walking with the door, the panel keeping its distance), kept off the wall beside the doorway and the panel" }
  mismatch_force_n: { type: float, default: 10.0, description: "constraint force across the motion that marks the hypothesis as wrong (well below the 24 N slip limit)" }
failures:
  ModelMismatch: the constraint force grew past the threshold
  GripperSlipped: the handle slipped out of the gripper
  IkUnreachable: the next step along the region is out of reach
