name: IsDoorOpen
category: condition
description: Succeeds when the opening reached, measured along a confirmed model of the kind the door class opens by, meets the target.
ports:
  opening: { type: float, default: 0.0 }
  target: { type: float, description: "target opening: rad for hinged doors, m for drawers" }
  model: { type: KinematicModel, default: null, description: the model the opening was measured along }
  door_class: { type: string, default: door, description: "the class: drawers open prismatically, the others revolute" }
parameters:
  min_posterior: { type: float, default: 0.95, description: posterior the model needs before its opening counts }
failures:
  NotOpenYet: the target opening has not been reached
