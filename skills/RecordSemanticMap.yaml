name: RecordSemanticMap
description: Stores the door in the semantic map - class, handle pose, learned model and trajectory, opening reached, and the outcome.
ports:
  door_class: { type: string, default: door }
  handle: { type: Handle, default: null }
  model: { type: KinematicModel, default: null }
  trajectory: { type: Trajectory, default: null }
  opening: { type: float, default: 0.0 }
failures:
  StoreFailed: the semantic map could not be written
