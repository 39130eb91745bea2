# Model card of door_detector.onnx. `classes`, `input_size` and the thresholds are read by
# jamb (src/perception/model_card.rs); the rest is for people.
name: jamb-door-detector
classes: [door, handle, cabinet door, refrigerator door]
input_size: [416, 416]
score_threshold: 0.25
iou_threshold: 0.45

architecture:
  summary: >-
    EfficientNet-Lite0 (ImageNet weights, frozen) cut after its first stride-32 block;
    its stride-8/16/32 features (40/112/192 channels) feed a top-down neck (1x1 laterals,
    nearest upsampling, depthwise-separable smoothing, 64 channels) and a YOLOv8-style
    anchor-free decoupled head per stride (2 depthwise-separable convs per branch).
  parameters: 1022808
  file_size_mb: 4.2
  input: "images [1, 3, 416, 416], RGB in [0, 1], letterboxed with grey 114 (ImageNet normalisation is inside the graph)"
  output: "output0 [1, 8, 3549]: centre-xywh in input pixels, then 4 sigmoid class scores (the YOLOv8/YOLO11 export layout)"
  boxes: "distances left/top/right/bottom from each anchor point, softplus x stride"
  onnx: "opset 13, torch.onnx.export(dynamo=False), fp32"

training:
  script: models/tools/train_detector.py
  assignment: "YOLOv8 task-aligned (s^0.5 * IoU^6, top 10 anchors inside each box)"
  losses: "BCE on class scores (targets = normalised alignment), GIoU on boxes"
  optimiser: "AdamW, one-cycle lr 3e-3, weight decay 5e-4, batch 32, 14 epochs"
  augmentation: "one extra copy of each real image: scale x0.55-1.35, random placement, horizontal flip, brightness/contrast/saturation +-35%"
  hardware: "one CPU thread (OMP_NUM_THREADS=1), another build sharing the machine"
  time_min: { feature_cache: 12.7, head_training: 26.6, total: 39.3 }

data:
  real: >-
    DoorDetect (../shared/data/doordetect, 1,000 photographs). Held out: the 182 images
    whose sha1(file name)[:8] / 2^32 < 0.15, listed in door_detector.split.txt and never
    trained on; the other 818 are trained on (plain + 1 augmented copy).
  sim: >-
    900 frames of the built-in simulator (render_sim_frames.py --seed 1: the home world
    with varied colours, handle types, hinge sides, robot placements, head poses and door
    openings, and the lone-door world), labels from its ground truth (jamb sim render
    --labels). Held out: 150 frames from --seed 2.

evaluation:
  method: "jamb detect --labels: PASCAL VOC 2012 AP per class, IoU > 0.5, monotone precision, area under the curve; score threshold 0.001"
  real_held_out:
    images: 182
    map: 0.357
    ap: { door: 0.303, handle: 0.173, cabinet door: 0.444, refrigerator door: 0.509 }
    ground_truth: { door: 87, handle: 607, cabinet door: 651, refrigerator door: 106 }
    reference: "thesis YOLOv3 at 608x608 on its own 200-image test split: 0.45"
  sim_held_out:
    images: 150
    map: 0.894
    ap: { door: 0.912, handle: 0.901, cabinet door: 0.898, refrigerator door: 0.866 }
  latency_ms:
    note: "letterbox + inference + decode + NMS, release build, measured while other builds shared the machine's two cores"
    bench_640x480: "cargo bench --bench perception: median 88 ms wall, 98 ms CPU a run"
    jamb_detect_real_median: 72.8
    jamb_detect_sim_640x480_median: 81.7
    alternative: "the same recipe at --size 320 --epochs 16 (25 min) gave mAP 0.302 real (handle 0.078), 0.875 sim, 47 ms CPU a frame"

limitations: >-
  Handles in real photographs are small and thin; with a frozen backbone their AP is low
  (0.17), so on real images trust door-class boxes more than handle boxes. In the
  simulator handles are found well (AP 0.90).

reproduce: |
  python3 -m venv /tmp/venv && /tmp/venv/bin/pip install -r models/tools/requirements.txt
  cargo build --release
  /tmp/venv/bin/python models/tools/render_sim_frames.py --jamb target/release/jamb --out /tmp/sim_train --count 900 --seed 1
  /tmp/venv/bin/python models/tools/render_sim_frames.py --jamb target/release/jamb --out /tmp/sim_val --count 150 --seed 2
  OMP_NUM_THREADS=1 /tmp/venv/bin/python models/tools/train_detector.py --data ../shared/data/doordetect --sim /tmp/sim_train --out models/door_detector.onnx --split-out models/door_detector.split.txt
  cargo run --release -- detect --model models/door_detector.onnx --images ../shared/data/doordetect/images --labels ../shared/data/doordetect/labels --list models/door_detector.split.txt
  cargo run --release -- detect --model models/door_detector.onnx --images /tmp/sim_val/images --labels /tmp/sim_val/labels
