#!/usr/bin/env python3
"""Renders labelled simulator frames for detector training: varied worlds (door, wall, floor
and handle colours, handle types, hinge sides), robot placements in front of the room door,
the cabinet and drawer, the fridge, or a lone door, head poses and door openings. Each frame is
`jamb sim render --labels --rgb-only`, so the labels are the simulator's ground truth.

Output: OUT/images/sim_NNNNN.png and OUT/labels/sim_NNNNN.txt (YOLO format, classes
0 door, 1 handle, 2 cabinet door, 3 refrigerator door). Deterministic given --seed.

Usage:
  python3 models/tools/render_sim_frames.py --jamb target/release/jamb --out /tmp/sim_train --count 900 --seed 1
  python3 models/tools/render_sim_frames.py --jamb target/release/jamb --out /tmp/sim_val --count 150 --seed 2
"""

import argparse
import copy
import json
import math
import os
import random
import shutil
import subprocess
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
WOODS = [[160, 118, 78], [120, 80, 50], [190, 150, 105], [95, 65, 45], [205, 175, 130]]
PAINTS = [[235, 235, 230], [200, 205, 210], [150, 160, 170], [90, 110, 130], [170, 60, 50], [60, 90, 70]]
WALLS = [[215, 212, 200], [235, 235, 235], [200, 210, 220], [225, 210, 185], [180, 190, 175], [245, 240, 225]]
FLOORS = [[150, 140, 125], [110, 90, 70], [180, 170, 150], [90, 90, 95], [200, 195, 185]]
METALS = [[190, 190, 195], [60, 60, 65], [180, 150, 80], [215, 215, 220], [30, 30, 30]]


def load(name):
    with open(os.path.join(ROOT, "config", "worlds", name)) as f:
        return yaml.safe_load(f)


def jitter(colour, rng, amount=15):
    return [max(0, min(255, c + rng.randint(-amount, amount))) for c in colour]


def vary_handle(door, rng, allow_latch):
    h = door["handle"]
    h["colour"] = jitter(rng.choice(METALS), rng, 10)
    if not allow_latch:
        return
    kind = rng.choices(["lever", "knob", "bar"], [0.6, 0.2, 0.2])[0]
    if kind == "knob":
        h.update(type="knob", length=rng.uniform(0.05, 0.07))
        h.pop("standoff", None)
    elif kind == "bar":
        h.update(type="bar", orientation=rng.choice(["vertical", "horizontal"]), length=rng.uniform(0.15, 0.35), standoff=0.05, radius=0.012)
        door.pop("latch", None)
    else:
        h["length"] = rng.uniform(0.1, 0.15)


def flip_hinge(door):
    door["hinge"] = "left" if door.get("hinge") == "right" else "right"
    door["handle"]["position"][0] *= -1.0


def home_world(rng):
    w = load("default.yaml")
    w["room"]["wall_colour"] = jitter(rng.choice(WALLS), rng)
    w["room"]["floor_colour"] = jitter(rng.choice(FLOORS), rng)
    doors = {d["name"]: d for d in w["doors"]}
    room = doors["room_door"]
    room["colour"] = jitter(rng.choice(WOODS + PAINTS), rng)
    if rng.random() < 0.4:
        flip_hinge(room)
    vary_handle(room, rng, allow_latch=True)
    furniture = jitter(rng.choice(PAINTS + WOODS), rng)
    for name in ("cabinet", "drawer"):
        doors[name]["colour"] = furniture
        doors[name]["body"]["colour"] = jitter(furniture, rng, 8)
        vary_handle(doors[name], rng, allow_latch=False)
    fridge = jitter(rng.choice([[240, 240, 242], [200, 200, 205], [230, 230, 225], [60, 60, 65]]), rng, 8)
    doors["fridge"]["colour"] = fridge
    doors["fridge"]["body"]["colour"] = fridge
    vary_handle(doors["fridge"], rng, allow_latch=False)
    frame = jitter(rng.choice([[245, 245, 245], [120, 85, 55], [200, 200, 200]]), rng, 8)
    for b in w["boxes"]:
        b["colour"] = frame
    return w


def scenario(rng):
    """A world, a base pose, head angles and door openings."""
    kind = rng.choices(["room_door", "cabinet", "fridge", "single"], [0.5, 0.2, 0.15, 0.15])[0]
    opens = {}
    if kind == "single":
        w = load("single_door.yaml")
        w["room"]["wall_colour"] = jitter(rng.choice(WALLS), rng)
        w["room"]["floor_colour"] = jitter(rng.choice(FLOORS), rng)
        d = w["doors"][0]
        d["colour"] = jitter(rng.choice(WOODS + PAINTS), rng)
        if rng.random() < 0.4:
            flip_hinge(d)
        vary_handle(d, rng, allow_latch=True)
        base = [rng.uniform(-1.0, 0.2), rng.uniform(-0.5, 0.5), rng.uniform(-25, 25)]
        if rng.random() < 0.3:
            opens["door"] = rng.uniform(0.1, 1.4)
    else:
        w = home_world(rng)
        if kind == "room_door":
            base = [rng.uniform(1.5, 3.1), rng.uniform(-0.6, 0.6), rng.uniform(-25, 25)]
            if rng.random() < 0.35:
                opens["room_door"] = rng.uniform(0.1, 1.5)
        elif kind == "cabinet":
            base = [rng.uniform(1.2, 3.0), rng.uniform(0.2, 1.1), 90 + rng.uniform(-30, 30)]
            if rng.random() < 0.3:
                opens["cabinet"] = rng.uniform(0.1, 1.6)
            if rng.random() < 0.3:
                opens["drawer"] = rng.uniform(0.05, 0.35)
        else:
            base = [rng.uniform(1.3, 2.7), rng.uniform(-0.9, -0.1), -90 + rng.uniform(-30, 30)]
            if rng.random() < 0.3:
                opens["fridge"] = rng.uniform(0.1, 1.6)
    w["robot"] = w.get("robot") or {}
    w["robot"]["base"] = [round(v, 4) for v in base]
    pan = rng.uniform(-0.5, 0.5)
    tilt = rng.uniform(-0.55, 0.15)
    return w, pan, tilt, opens


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--jamb", default=os.path.join(ROOT, "target", "release", "jamb"))
    ap.add_argument("--out", required=True)
    ap.add_argument("--count", type=int, default=900)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    os.makedirs(os.path.join(args.out, "images"), exist_ok=True)
    os.makedirs(os.path.join(args.out, "labels"), exist_ok=True)
    done = failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        while done < args.count:
            world, pan, tilt, opens = scenario(rng)
            wpath = os.path.join(tmp, "world.yaml")
            with open(wpath, "w") as f:
                json.dump(world, f)  # JSON is YAML
            frame = os.path.join(tmp, "frame")
            cmd = [args.jamb, "sim", "render", "--world", wpath, "--out", frame, "--pan", f"{pan:.4f}", "--tilt", f"{tilt:.4f}", "--labels", "--rgb-only"]
            for name, value in opens.items():
                cmd += ["--open", f"{name}={value:.4f}"]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode != 0:
                failed += 1
                if failed > 50 + args.count // 10:
                    raise SystemExit(f"too many failed renders, last: {r.stderr.strip()}")
                continue
            stem = f"sim_{done:05d}"
            shutil.move(os.path.join(frame, "rgb.png"), os.path.join(args.out, "images", stem + ".png"))
            shutil.move(os.path.join(frame, "labels.txt"), os.path.join(args.out, "labels", stem + ".txt"))
            done += 1
    print(f"{done} frames in {args.out} ({failed} scenarios rejected by the simulator)")


if __name__ == "__main__":
    main()
