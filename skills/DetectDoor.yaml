name: DetectDoor
description: Runs the door/handle detector on the head camera's RGB image and keeps the boxes of the wanted door class and of handles (thesis 4.1).
ports:
  door_class: { type: string, default: door, description: "door, cabinet door, refrigerator door or drawer" }
  detections: { direction: output, type: Detections, description: "boxes with classes and scores, and the frame they came from" }
  door_point: { direction: output, type: Point, description: "where the most confident door box lies in the cloud (odom; null without points there), to turn the camera to the whole door" }
  door_cut: { direction: output, type: bool, description: "whether that box reaches the image's left or right edge (the door, and maybe its handle, runs out of view)" }
parameters:
  score_threshold: { type: float, default: 0.25, description: minimum detection confidence }
  any_door_class: { type: bool, default: true, description: "when no box of the wanted class is in view, take boxes of the other door classes (the detector confuses door classes more than it misses doors)" }
  need_handle: { type: bool, default: true, description: "fail with NoHandleFound when no handle is in view (false when only the door is wanted, e.g. to approach it)" }
failures:
  DetectorFailed: the detector could not run on the frame
  NoDoorFound: no box of the wanted door class in view
  NoHandleFound: a door was found but no handle box
