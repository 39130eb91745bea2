# Open a cabinet door: the door tree with this class and target.
include: [open_door.yaml]
main: OpenCabinet
trees:
  OpenCabinet:
    root:
      OpenDoor: { door_class: "cabinet door", target: 1.4 }
