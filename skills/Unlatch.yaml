name: Unlatch
description: "Unlatches the grasped handle without knowing its mechanism (thesis 5.2.2, 'if it moves, it works'): turns the wrist one way while watching the torque about the hand z axis, turns back and tries the other way if it passes the threshold, then moves the handle a little to confirm the door is free: pulled first (pushed first for a door known to open away), and the other way if the door resists."
ports:
  hold: { direction: inout, type: Hold, default: null, description: "the grasp (Grasp); its wrench zero is taken again once the handle is free. Without one, the trajectory starts empty" }
  opens: { direction: inout, type: string, default: null, description: "which way the door opens, pull or push: the way tried first (null: pull), then the way it moved" }
  turn: { direction: output, type: float, description: "the wrist turn that released the latch (rad, 0 for a fixed handle)" }
  trajectory: { direction: output, type: Trajectory, description: "the handle's path so far: the grasp and where the confirming pull left it" }
parameters:
  turn_angle_rad: { type: float, default: 0.7853981633974483, description: "target wrist turn (45 degrees)" }
  torque_threshold_nm: { type: float, default: 0.8, description: "torque about the hand z axis that stops a turn (below the grip's 1.2 N m slip torque)" }
  pull_distance_m: { type: float, default: 0.08, description: "length of the test move after unlatching (a pull or a push)" }
  pull_force_limit_n: { type: float, default: 5.0, description: "force along the test move above which the door is taken not to open that way" }
  min_displacement_m: { type: float, default: 0.02, description: handle displacement along the test move that confirms the door is free }
failures:
  IkUnreachable: the wrist turn or the pull is out of reach
  Latched: neither turn direction released the handle
  DoorBlocked: "the door resists both pulling and pushing (locked)"
  GripperSlipped: the handle slipped out of the gripper
