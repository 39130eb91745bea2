# One drawer straight ahead, for prismatic-door tests.
name: drawer
seed: 3
room:
  min: [-1.5, -2.0]
  max: [2.5, 2.0]
  height: 2.5
doors:
  - name: drawer
    kind: prismatic
    pose: { xyz: [1.0, 0.0, 0.7], yaw_deg: 180 }
    panel: { width: 0.5, height: 0.22, thickness: 0.02 }
    travel: 0.4
    handle: { type: bar, orientation: horizontal, position: [0.0, 0.0], length: 0.2, standoff: 0.035, radius: 0.007 }
    friction: 2.0
    body: { depth: 0.45 }
