# The built-in home: a room with a latched room door (set in the wall, a corridor behind) ahead of the robot, a cabinet and a
# drawer on its left, a fridge on its right. Door frames: x is the outward normal of the
# closed panel's front face, y to the viewer's right, z up (see src/backends/sim/world.rs).
name: default
seed: 1
room:
  min: [-1.0, -2.5]
  max: [4.0, 2.5]
  height: 2.5
robot:
  base: [2.3, 0.0, 0.0]
  joints:
    head_tilt_joint: -0.35
    arm_flex_joint: 0.0
    wrist_flex_joint: -1.57
doors:
  - name: room_door
    kind: revolute
    pose: { xyz: [3.96, 0.0, 1.0], yaw_deg: 180 }
    in_wall: true
    panel: { width: 0.9, height: 2.0, thickness: 0.04 }
    hinge: right
    opens: pull
    limit_deg: 100
    handle: { type: lever, orientation: horizontal, position: [-0.37, -0.02], length: 0.12 }
    latch: { turn_deg: 40, direction: clockwise }
    friction: 0.8
    spring: 0.5
  - name: cabinet
    kind: revolute
    pose: { xyz: [1.6, 2.03, 0.45], yaw_deg: -90 }
    panel: { width: 0.5, height: 0.7, thickness: 0.02 }
    colour: [225, 225, 220]
    hinge: left
    opens: pull
    limit_deg: 110
    handle: { type: bar, orientation: vertical, position: [0.19, 0.15], length: 0.16, standoff: 0.035, radius: 0.007 }
    friction: 0.2
    body: { depth: 0.45 }
  - name: drawer
    kind: prismatic
    pose: { xyz: [2.6, 2.03, 0.62], yaw_deg: -90 }
    panel: { width: 0.5, height: 0.22, thickness: 0.02 }
    colour: [225, 225, 220]
    travel: 0.4
    handle: { type: bar, orientation: horizontal, position: [0.0, 0.0], length: 0.2, standoff: 0.035, radius: 0.007 }
    friction: 2.0
    body: { depth: 0.45 }
  - name: fridge
    kind: revolute
    pose: { xyz: [2.0, -1.83, 0.85], yaw_deg: 90 }
    panel: { width: 0.6, height: 1.7, thickness: 0.05 }
    colour: [240, 240, 242]
    hinge: right
    opens: pull
    limit_deg: 120
    handle: { type: bar, orientation: vertical, position: [-0.26, 0.2], length: 0.3, standoff: 0.04 }
    friction: 0.5
    spring: 1.0
    body: { depth: 0.6, colour: [240, 240, 242] }
boxes:
  - name: door_frame_left
    pose: { xyz: [3.97, -0.5, 1.05], yaw_deg: 0 }
    size: [0.06, 0.1, 2.1]
    colour: [245, 245, 245]
  - name: door_frame_right
    pose: { xyz: [3.97, 0.5, 1.05], yaw_deg: 0 }
    size: [0.06, 0.1, 2.1]
    colour: [245, 245, 245]
  - name: door_frame_top
    pose: { xyz: [3.97, 0.0, 2.05], yaw_deg: 0 }
    size: [0.06, 1.1, 0.1]
    colour: [245, 245, 245]
