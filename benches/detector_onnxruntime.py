#!/usr/bin/env python3
"""onnxruntime beside tract, for `cargo bench --bench perception` (benchmark-only reference).

Usage: detector_onnxruntime.py MODEL INPUT.f32 OUTPUT.f32 RUNS

INPUT.f32 is the letterboxed, normalised [1, 3, H, W] tensor the bench fed tract (little-endian
f32); OUTPUT.f32 is tract's output on it. The script runs the same model with onnxruntime on one
thread (intra- and inter-op), RUNS times after three warm-up runs, and prints one line:
`median_ms P50 min_ms MIN cpu_ms C max_abs_diff D`: wall-clock median and minimum, the mean
process CPU time a run (over the warm-up and timed runs, as the bench counts tract's), and D the
largest difference from tract's output.
onnxruntime is not a dependency of jamb: `pip install onnxruntime` in any Python to enable it.
"""

import sys
import time

import numpy as np
import onnxruntime as ort


def main():
    model, input_path, output_path, runs = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    options = ort.SessionOptions()
    options.intra_op_num_threads = 1
    options.inter_op_num_threads = 1
    options.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
    session = ort.InferenceSession(model, options, providers=["CPUExecutionProvider"])
    inp = session.get_inputs()[0]
    shape = [d if isinstance(d, int) else 1 for d in inp.shape]
    x = np.fromfile(input_path, dtype="<f4").reshape(shape)
    theirs = np.fromfile(output_path, dtype="<f4")
    cpu0 = time.process_time()
    for _ in range(3):
        out = session.run(None, {inp.name: x})[0]
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        out = session.run(None, {inp.name: x})[0]
        times.append((time.perf_counter() - t) * 1000.0)
    cpu_ms = (time.process_time() - cpu0) * 1000.0 / (runs + 3)
    diff = float(np.max(np.abs(out.reshape(-1) - theirs))) if out.size == theirs.size else float("inf")
    print(f"median_ms {np.median(times):.3f} min_ms {min(times):.3f} cpu_ms {cpu_ms:.3f} max_abs_diff {diff:.3e}")


if __name__ == "__main__":
    main()
