name: Retreat
description: Moves the hand back out of the door's swept volume and folds the arm.
parameters:
  distance_m: { type: float, default: 0.15 }
failures:
  ControllerRejected: the motion was refused or aborted
