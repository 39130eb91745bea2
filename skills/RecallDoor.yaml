name: RecallDoor
description: Looks up the semantic map for a known door of this class near the robot and returns its stored handle pose and learned model as a prior.
ports:
  door_class: { type: string, default: door }
  door: { direction: output, type: DoorRecord, description: "the stored door: id, handle pose, model, opening reached" }
  prior: { direction: output, type: KinematicModel, description: "the stored model, used as the first hypothesis" }
parameters:
  max_distance_m: { type: float, default: 1.5, description: how far a stored handle may be from the camera's view to count as this door }
failures:
  UnknownDoor: no stored door of this class nearby
