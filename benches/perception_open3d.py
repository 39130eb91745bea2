#!/usr/bin/env python3
"""Times Open3D on the clouds that `cargo bench --bench perception` exports, for comparison.

    JAMB_BENCH_EXPORT=/tmp/jamb-bench cargo bench --bench perception
    OMP_NUM_THREADS=1 python3 benches/perception_open3d.py /tmp/jamb-bench

Same parameters as jamb's pipeline: statistical outlier removal k = 50, alpha = 1; voxel grid
15 mm; RANSAC plane with a 1 cm threshold, p = 0.99, at most 1000 iterations.
"""

import sys
import time

import numpy as np
import open3d as o3d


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


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "/tmp/jamb-bench"
    print("open3d", o3d.__version__)
    roi = o3d.io.read_point_cloud(f"{d}/door_roi.pcd", remove_nan_points=True)
    pts = np.asarray(roi.points)
    print(f"door ROI: {len(pts)} points")
    timed(f"outlier removal k=50 ({len(pts)} pts)", 30, lambda: roi.remove_statistical_outlier(50, 1.0))
    den, _ = roi.remove_statistical_outlier(50, 1.0)
    n_den = len(np.asarray(den.points))
    timed(f"voxel grid 15 mm ({n_den} pts)", 200, lambda: den.voxel_down_sample(0.015))
    filt = den.voxel_down_sample(0.015)
    n_f = len(np.asarray(filt.points))
    timed(
        f"RANSAC plane ({n_f} pts)",
        200,
        lambda: filt.segment_plane(distance_threshold=0.01, ransac_n=3, num_iterations=1000, probability=0.99),
    )
    # The whole door box of the organized frame (index = y*width + x), without the stride.
    import json
    import math

    frame = o3d.io.read_point_cloud(f"{d}/frame.pcd", remove_nan_points=False, remove_infinite_points=False)
    xyz = np.asarray(frame.points)
    width = 640
    box = json.load(open(f"{d}/boxes.json"))[0]["box"]
    x0, y0 = math.ceil(box["x1"] - 0.5), math.ceil(box["y1"] - 0.5)
    x1, y1 = math.ceil(box["x2"] - 0.5) - 1, math.ceil(box["y2"] - 0.5) - 1
    idx = [y * width + x for y in range(max(y0, 0), min(y1, 479) + 1) for x in range(max(x0, 0), min(x1, 639) + 1)]
    sel = xyz[idx]
    sel = sel[np.isfinite(sel).all(axis=1)]
    full = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(sel))
    timed(f"outlier removal k=50 ({len(sel)} pts)", 5, lambda: full.remove_statistical_outlier(50, 1.0))


if __name__ == "__main__":
    main()
