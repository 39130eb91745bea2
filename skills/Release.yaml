name: Release
description: Opens the gripper.
parameters:
  width_m: { type: float, default: 0.1 }
failures:
  ControllerRejected: the gripper did not open
