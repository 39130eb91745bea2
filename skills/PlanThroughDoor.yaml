name: PlanThroughDoor
description: "Plans a path for the base's disc footprint from where it stands, through the doorway of the door just opened, to a point beyond it. The doorway is estimated from the learned hinge, the handle frame first grasped (the door's plane), the opening reached and its direction; the wall is taken to run on in the door's plane."
ports:
  hold: { type: Hold, description: "the grasp (Grasp): its anchor, the handle frame when first grasped, gives the door's plane and the side the robot came from" }
  model: { type: KinematicModel, description: "the learned model: a revolute model's axis is the hinge" }
  opening: { type: float, description: "the door's opening now (rad)" }
  opens: { type: string, default: null, description: "which way the door opened, pull or push (Unlatch); null: pull" }
  path: { direction: output, type: Path, description: "base poses in odom, a few centimetres apart, ending beyond the doorway facing through it" }
parameters:
  beyond_m: { type: float, default: 1.0, description: "how far beyond the door's plane the path ends (m)" }
  lateral_m: { type: float, default: 0.0, description: "how far from the doorway's middle, towards the free edge, the path ends (m)" }
  robot_radius_m: { type: float, default: 0.215, description: "the base's footprint radius (the HSR: a 0.43 m disc)" }
  clearance_m: { type: float, default: 0.05, description: room kept beyond the footprint }
  push_to_rad: { type: float, default: 1.57, description: "a pushed door's panel is planned around where the base pushes it as it drives through (rad)" }
  edge_margin_m: { type: float, default: 0.05, description: "the handle's distance from the door's free edge, which the hinge-to-handle radius lacks" }
failures:
  NoModel: no revolute model or no grasp of the door
  NotARoomDoor: the model is not an upright hinge (a drawer, a flap)
  NoPath: no path keeps the footprint clear of the walls and the panel
