# Open a drawer: the door tree with this class and target.
include: [open_door.yaml]
main: OpenDrawer
trees:
  OpenDrawer:
    root:
      OpenDoor: { door_class: "drawer", target: 0.3 }
