#!/usr/bin/env python3
"""Builds a tiny ONNX graph with the output layout of a YOLOv8/YOLO11 export, for testing the
detector runtime (letterbox, decode, NMS) end to end without a trained model.

Input  `images`: [1, 3, 64, 64] float RGB in [0, 1].
Output `output0`: [1, 4 + 4, 64], i.e. [1, 4 + classes, anchors] with centre-xywh boxes in
input pixels. Anchors are the cells of an 8x8 grid (stride 8, row-major); each anchor's box is
a 24x24 square centred on its cell. Class scores are sigmoids of the cell's mean colour:
  door              <- red    (20R - 20G - 20B - 5)
  handle            <- green  (20G - 20R - 20B - 5)
  cabinet door      <- blue   (20B - 20R - 20G - 5)
  refrigerator door <- never  (-20)
So a saturated colour patch in the image gives confident boxes over it, and a grey letterbox
border (114/255) gives none.

Usage: python3 models/tools/make_tiny_yolo_fixture.py tests/fixtures/tiny_yolo.onnx
Needs only the `onnx` pip package (and numpy, which it pulls in).
"""

import sys

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

SIZE, STRIDE, BOX = 64, 8, 24.0
CLASSES = ["door", "handle", "cabinet door", "refrigerator door"]


def build() -> onnx.ModelProto:
    cells = SIZE // STRIDE
    anchors = cells * cells
    rows, cols = np.divmod(np.arange(anchors), cells)
    boxes = np.stack(
        [
            (cols + 0.5) * STRIDE,
            (rows + 0.5) * STRIDE,
            np.full(anchors, BOX),
            np.full(anchors, BOX),
        ]
    ).astype(np.float32)[None]  # [1, 4, anchors]
    weight = np.array(
        [[20, -20, -20], [-20, 20, -20], [-20, -20, 20], [0, 0, 0]], dtype=np.float32
    ).reshape(4, 3, 1, 1)
    bias = np.array([-5, -5, -5, -20], dtype=np.float32)
    init = [
        numpy_helper.from_array(boxes, "boxes"),
        numpy_helper.from_array(weight, "w"),
        numpy_helper.from_array(bias, "b"),
        numpy_helper.from_array(np.array([1, len(CLASSES), anchors], dtype=np.int64), "shape"),
    ]
    nodes = [
        helper.make_node("AveragePool", ["images"], ["cell"], kernel_shape=[STRIDE, STRIDE], strides=[STRIDE, STRIDE]),
        helper.make_node("Conv", ["cell", "w", "b"], ["logits"]),
        helper.make_node("Sigmoid", ["logits"], ["scores_grid"]),
        helper.make_node("Reshape", ["scores_grid", "shape"], ["scores"]),
        helper.make_node("Concat", ["boxes", "scores"], ["output0"], axis=1),
    ]
    graph = helper.make_graph(
        nodes,
        "tiny_yolo_layout",
        [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, SIZE, SIZE])],
        [helper.make_tensor_value_info("output0", TensorProto.FLOAT, [1, 4 + len(CLASSES), anchors])],
        init,
    )
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 13)], producer_name="jamb-fixture")
    model.ir_version = 8
    onnx.checker.check_model(model)
    return model


def main() -> None:
    out = sys.argv[1] if len(sys.argv) > 1 else "tests/fixtures/tiny_yolo.onnx"
    onnx.save(build(), out)
    card = out[: -len(".onnx")] + ".card.yaml"
    with open(card, "w") as f:
        f.write("# Test fixture, not a trained model: see models/tools/make_tiny_yolo_fixture.py\n")
        f.write("name: tiny-yolo-layout-fixture\n")
        f.write("classes: [" + ", ".join(CLASSES) + "]\n")
        f.write(f"input_size: [{SIZE}, {SIZE}]\n")
        f.write("score_threshold: 0.5\n")
        f.write("iou_threshold: 0.45\n")
    print(out, card)


if __name__ == "__main__":
    main()
