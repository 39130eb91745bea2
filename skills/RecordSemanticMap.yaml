name: RecordSemanticMap
description: Stores the door in the semantic map - class, the handle pose when first grasped, learned model and trajectory, opening reached - and adds the trajectory to the class's experiences (thesis Alg. 6.2).
ports:
  door_class: { type: string, default: door }
  model: { type: KinematicModel, default: null }
  trajectory: { type: Trajectory, default: null }
  opening: { type: float, default: 0.0 }
  door_id: { direction: output, type: string, description: the id the door is stored under }
failures:
  StoreFailed: the semantic map could not be written
