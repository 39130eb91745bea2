name: RecallDoor
category: condition
description: Looks up the semantic map for a known door of this class near the robot and returns its stored handle pose and learned model as a prior.
ports:
  door_class: { type: string, default: door }
  door: { direction: output, type: DoorRecord, description: "the stored door: id, handle pose, model, opening reached" }
  prior: { direction: output, type: KinematicModel, description: "the stored model, used as the first hypothesis" }
  opens: { direction: output, type: string, description: "which way the stored door opens (pull or push), when known: the way Unlatch tries first" }
  handle_position: { direction: output, type: Point, description: "the stored handle position in odom: where to look, which handle to take" }
parameters:
  max_distance_m: { type: float, default: 2.5, description: how far (in the floor plane) a stored handle may be from the robot to count as this door }
failures:
  StoreFailed: the semantic map could not be read
  UnknownDoor: no stored door of this class nearby
