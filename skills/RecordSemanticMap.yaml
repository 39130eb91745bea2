name: RecordSemanticMap
description: Stores the door in the semantic map - class, the handle pose when first grasped, learned model and trajectory, opening reached - and adds the trajectory to the class's experiences (thesis Alg. 6.2).
ports:
  door_class: { type: string, default: door }
  door: { type: DoorRecord, default: null, description: "the stored door this was (RecallDoor): it is updated instead of a new one added" }
  hold: { type: Hold, description: "the grasp (Grasp): its anchor is the handle pose stored, and the frame the experience is stored in" }
  model: { type: KinematicModel, default: null }
  trajectory: { type: Trajectory, default: null }
  opening: { type: float, default: 0.0 }
  self_closing: { type: bool, default: null, description: "whether the door pulls itself shut (FeelCloser); null keeps what is stored" }
  opens: { type: string, default: null, description: "which way the door opens, pull or push (Unlatch); null keeps what is stored" }
  door_id: { direction: output, type: string, description: the id the door is stored under }
failures:
  StoreFailed: the semantic map could not be written
