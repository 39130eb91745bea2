name: FeelCloser
description: With the opening reached and the handle held by a stiff hand, averages the wrist force along the door's motion - a door that pulls back towards shut by more than the threshold closes by itself once let go.
ports:
  hold: { type: Hold, default: null, description: "the grasp (Grasp, Unlatch): the wrench zero taken as the fingers closed, before the door was pulled; without one the wrench is zeroed now, which hides a pull already there" }
  model: { type: KinematicModel, description: the learned model the door moves along }
  opens: { type: string, default: null, description: "which way the door opens from the grasp, pull or push (Unlatch); null: pull" }
  self_closing: { direction: output, type: bool, description: the door pulls itself shut }
  pull_back_n: { direction: output, type: float, description: "mean force pulling the handle towards shut (N; negative leans open)" }
parameters:
  threshold_n: { type: float, default: 1.0, description: "pull towards shut (N) above which the door closes by itself: several times the averaged sensor noise" }
  samples: { type: int, default: 10, description: wrist readings averaged }
failures:
  NoModel: no model to feel the pull along
  BadParameter: samples or threshold not positive
  GripperSlipped: the handle slipped out of the gripper
