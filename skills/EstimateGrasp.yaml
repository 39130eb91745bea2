name: EstimateGrasp
description: Computes the grasp pose of the handle from the detections and the organized point cloud (thesis Alg. 5.2) - ROI, outlier removal, voxel grid, RANSAC door plane, handle points as plane outliers.
ports:
  detections: { type: Detections }
  near: { type: Point, default: null, description: "prefer the handle nearest this point in odom (a known door's stored handle)" }
  grasp: { direction: output, type: Pose, description: hand pose in odom that grasps the handle }
  handle: { direction: output, type: Handle, description: "handle centroid, orientation and door normal" }
  handle_point: { direction: output, type: Point, description: "the handle centroid in odom (for example to look at it again)" }
parameters:
  outlier_k: { type: int, default: 50, description: neighbours for statistical outlier removal (thesis) }
  outlier_alpha: { type: float, default: 1.0, description: standard deviations above the mean distance that count as outliers (thesis) }
  voxel_m: { type: float, default: 0.015, description: voxel grid leaf size (thesis) }
  plane_threshold_m: { type: float, default: 0.01, description: RANSAC inlier distance to the door plane }
  grasp_depth_m: { type: float, default: 0.05, description: "distance from the palm to the centre of the closed fingers: the grasp pose stands this far back from the handle along the door normal (thesis 5.1.2: the hand's offset)" }
  handle_box_margin: { type: float, default: 0.4, description: "handle boxes are grown by this fraction of their size on each side, so the plane fit sees the door around the handle" }
failures:
  StaleFrame: the detections are not of the latest captured frame
  NoHandleFound: no handle points stand out of the door plane
  DegenerateCloud: too few valid points in the boxes to fit a plane
