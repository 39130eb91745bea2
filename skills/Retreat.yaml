name: Retreat
description: Moves the hand back out of the door's swept volume and folds the arm.
parameters:
  distance_m: { type: float, default: 0.15, description: how far to back the hand out along the palm's -z }
  fold: { type: bool, default: true, description: fold the arm into the transport pose afterwards }
failures:
  IkUnreachable: the backed-out pose is out of reach
  ControllerRejected: the motion was refused or aborted
