#!/usr/bin/env python3
"""Open3D on a frame that `cargo bench --bench perception` writes, for comparison.

The bench runs this itself when a Python with open3d is found; by hand:

    JAMB_BENCH_EXPORT=/tmp/jamb-bench cargo bench --bench perception
    OMP_NUM_THREADS=1 python3 benches/perception_open3d.py /tmp/jamb-bench/door_1_5m

The same steps and parameters as jamb's pipeline (Alg. 5.2) without its stride: the door box
cropped from the organized frame, statistical outlier removal k = 50, alpha = 1, voxel grid
15 mm, RANSAC plane (1 cm, p = 0.99, at most 1000 iterations); the handle box cropped, the
same filter and RANSAC, the points more than 2 cm in front of the plane, their largest
Euclidean cluster (DBSCAN, eps 2 cm, one point) and its centroid. Prints each stage, the
whole pipeline's median (the line the bench reads) and its accuracy against truth.json.
"""

import json
import math
import sys
import time

import numpy as np
import open3d as o3d

WIDTH = 640


def timed(name, runs, fn):
    fn()
    samples = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        samples.append(time.perf_counter() - t0)
    samples.sort()
    med = samples[len(samples) // 2] * 1e3
    p99 = samples[min(len(samples) - 1, round((len(samples) - 1) * 0.99))] * 1e3
    print(f"{name:<44} median {med:9.3f} ms   p99 {p99:9.3f} ms   ({runs} runs)")
    return med


def pixels(box, height):
    """The pixel indices whose centres lie in the box (jamb's PixelBox::covering)."""
    x0, y0 = math.ceil(box["x1"] - 0.5), math.ceil(box["y1"] - 0.5)
    x1, y1 = math.ceil(box["x2"] - 0.5) - 1, math.ceil(box["y2"] - 0.5) - 1
    xs = np.arange(max(x0, 0), min(x1, WIDTH - 1) + 1)
    ys = np.arange(max(y0, 0), min(y1, height - 1) + 1)
    return (ys[:, None] * WIDTH + xs[None, :]).ravel()


def crop(xyz, idx):
    sel = xyz[idx]
    sel = sel[np.isfinite(sel).all(axis=1)]
    return o3d.geometry.PointCloud(o3d.utility.Vector3dVector(sel))


def door(xyz, idx):
    roi = crop(xyz, idx)
    den, _ = roi.remove_statistical_outlier(50, 1.0)
    filt = den.voxel_down_sample(0.015)
    plane, inliers = filt.segment_plane(
        distance_threshold=0.01, ransac_n=3, num_iterations=1000, probability=0.99
    )
    pts = np.asarray(filt.points)[inliers]
    normal = np.asarray(plane[:3]) / np.linalg.norm(plane[:3])
    centroid = pts.mean(axis=0)
    if normal.dot(centroid) < 0:  # away from the camera at the origin
        normal = -normal
    return normal, centroid


def handle(xyz, idx):
    roi = crop(xyz, idx)
    den, _ = roi.remove_statistical_outlier(50, 1.0)
    plane, _ = den.segment_plane(
        distance_threshold=0.01, ransac_n=3, num_iterations=1000, probability=0.99
    )
    n, d = np.asarray(plane[:3]), plane[3]
    scale = np.linalg.norm(n)
    n, d = n / scale, d / scale
    if d < 0:  # signed distance of the camera (origin) positive: towards the camera
        n, d = -n, -d
    pts = np.asarray(den.points)
    front = pts[pts @ n + d > 0.02]
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(front))
    labels = np.asarray(cloud.cluster_dbscan(eps=0.02, min_points=1))
    largest = np.bincount(labels[labels >= 0]).argmax()
    return front[labels == largest].mean(axis=0)


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "/tmp/jamb-bench/door_1_5m"
    print("open3d", o3d.__version__)
    frame = o3d.io.read_point_cloud(
        f"{d}/frame.pcd", remove_nan_points=False, remove_infinite_points=False
    )
    xyz = np.asarray(frame.points)
    height = len(xyz) // WIDTH
    boxes = json.load(open(f"{d}/boxes.json"))
    truth = json.load(open(f"{d}/truth.json"))
    door_idx, handle_idx = pixels(boxes[0]["box"], height), pixels(boxes[1]["box"], height)
    roi = crop(xyz, door_idx)
    n = len(roi.points)
    timed("crop (door box)", 20, lambda: crop(xyz, door_idx))
    timed(f"outlier removal k=50 ({n} pts)", 5, lambda: roi.remove_statistical_outlier(50, 1.0))
    den, _ = roi.remove_statistical_outlier(50, 1.0)
    timed(f"voxel grid 15 mm ({len(den.points)} pts)", 50, lambda: den.voxel_down_sample(0.015))
    filt = den.voxel_down_sample(0.015)
    timed(
        f"RANSAC plane ({len(filt.points)} pts)",
        50,
        lambda: filt.segment_plane(
            distance_threshold=0.01, ransac_n=3, num_iterations=1000, probability=0.99
        ),
    )
    timed("handle box (crop, filter, plane, cluster)", 20, lambda: handle(xyz, handle_idx))
    timed("whole pipeline", 5, lambda: (door(xyz, door_idx), handle(xyz, handle_idx)))
    normal, _ = door(xyz, door_idx)
    centroid = handle(xyz, handle_idx)
    truth_normal = np.asarray(truth["door_normal"])
    cos = np.clip(normal.dot(truth_normal) / np.linalg.norm(truth_normal), -1.0, 1.0)
    err_mm = np.linalg.norm(centroid - np.asarray(truth["handle_visible_centroid"])) * 1e3
    print(
        f"accuracy (open3d): door normal {math.degrees(math.acos(cos)):.4f}°, "
        f"handle centroid {err_mm:.2f} mm"
    )


if __name__ == "__main__":
    main()
