name: UpdateModel
description: Refits the door's kinematic model (rigid, prismatic, revolute) to the handle trajectory by MLESAC and BIC (thesis ch. 6), with priors of the door class, and outputs the most probable hypothesis not yet ruled out.
ports:
  trajectory: { type: Trajectory }
  door_class: { type: string, default: door }
  prior: { type: KinematicModel, default: null }
  hold: { type: Hold, default: null, description: "the grasp (Grasp): its anchor is the frame the class's experiences are recalled in; without one no experience is merged" }
  mismatch: { type: bool, default: false, description: the last step reported a mismatch; rule the hypothesis out }
  model: { direction: inout, type: KinematicModel, description: "the hypothesis the last step followed in, the one the next step follows out" }
  opening: { direction: output, type: float, description: "the opening the trajectory shows along the output model (rad, m, or the straight distance without one)" }
parameters:
  sigma_m: { type: float, default: 0.005, description: observation noise }
  min_radius_m: { type: float, default: 0.15, description: smallest plausible hinge-to-handle radius; tighter circles are not followed }
failures:
  NoModel: every hypothesis has been ruled out
