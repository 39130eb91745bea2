name: ApproachDoor
description: Computes where the base should stand to open a detected door - in front of its handle (or its centre), standoff_m back along the door's normal, facing it - from the door plane in the detections' frame.
ports:
  detections: { type: Detections }
  goal: { direction: output, type: Pose, description: the base pose in odom to drive to }
parameters:
  standoff_m: { type: float, default: 0.8, description: distance of the base from the handle along the door normal }
failures:
  NoDoorFound: no door plane could be fitted in the boxes
  StaleFrame: the detections are not of the latest captured frame
  DegenerateCloud: the door plane is missing or not vertical
