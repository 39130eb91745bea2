# A latched lever room door set in the wall 1.2 m ahead of the head camera, opening away from
# the robot into a corridor (a push door), for `trees/go_through.yaml`.
name: push_door
seed: 7
room:
  min: [-1.5, -2.0]
  max: [1.18, 2.0]
  height: 2.5
robot:
  base: [0.0, 0.0, 0.0]
  joints:
    wrist_flex_joint: -1.57
doors:
  - name: door
    kind: revolute
    pose: { xyz: [1.14, 0.0, 1.0], yaw_deg: 180 }
    panel: { width: 0.9, height: 2.0, thickness: 0.04 }
    hinge: right
    opens: push
    limit_deg: 110
    handle: { type: lever, orientation: horizontal, position: [-0.37, -0.05], length: 0.12 }
    latch: { turn_deg: 40, direction: clockwise }
    friction: 0.8
    spring: 0.5
    in_wall: true
