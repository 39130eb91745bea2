# Open a refrigerator door: the door tree with this class and target.
include: [open_door.yaml]
main: OpenFridge
trees:
  OpenFridge:
    root:
      OpenDoor: { door_class: "refrigerator door", target: 1.4 }
