# Go through a room door (the thesis's reason for opening one): open it, pulled or pushed,
# the base walking with the door off the wall and the panel, fold the arm, plan a path for
# the base's footprint through the doorway as the opening left it (the learned hinge, the
# door's plane, the panel where it now stands) and drive it to a point beyond the door. The
# door is left open.
include: [open_door.yaml]
main: GoThroughDoor
trees:
  GoThroughDoor:
    ports:
      door_class: { type: string, default: door, description: "the class of the door to go through" }
      target: { type: float, default: 1.5, description: "how far to open the door before going through (rad)" }
      beyond_m: { type: float, default: 1.0, description: "where to stop: this far beyond the door's plane, in front of the doorway's middle (m)" }
    root:
      Sequence:
        # A door that shuts by itself once let go is not driven through (keep_open: false
        # makes OpenDoor fail with DoorClosesByItself).
        - OpenDoor: { door_class: "{door_class}", target: "{target}", keep_open: false, walk_with_door: true, model: "{model}", opening: "{opening}", opens: "{opens}", hold: "{hold}" }
        - Retreat: { distance_m: 0.0, fold: true }
        - PlanThroughDoor: { hold: "{hold}", model: "{model}", opening: "{opening}", opens: "{opens}", beyond_m: "{beyond_m}", path: "{path}" }
        - FollowPath: { path: "{path}" }
