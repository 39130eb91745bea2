name: Release
description: Opens the gripper fully.
failures:
  ControllerRejected: the gripper did not open
