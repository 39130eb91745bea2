name: IsDoorOpen
category: condition
description: Succeeds when the opening reached meets the target for this door class.
ports:
  opening: { type: float, default: 0.0 }
  target: { type: float, description: "target opening: rad for hinged doors, m for drawers" }
failures:
  NotOpenYet: the target opening has not been reached
