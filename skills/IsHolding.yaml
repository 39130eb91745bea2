name: IsHolding
category: condition
description: Succeeds while the gripper holds an object.
failures:
  NotHolding: the gripper is empty
