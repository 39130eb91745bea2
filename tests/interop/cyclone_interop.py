#!/usr/bin/env python3
"""Interop with an independent DDS implementation, Eclipse Cyclone DDS (Python binding), on
127.0.0.1 only:

1. Cyclone publishes an HSR-style sensor_msgs/JointState and an organized
   sensor_msgs/PointCloud2 (point padding, row padding, NaN points); `jamb ros2-echo` must
   decode them.
2. Cyclone calls /jamb/run_tree on `jamb serve` (service_mapping: cyclone, the request
   header rmw_cyclonedds puts in front of each request): a goal naming ../../etc/passwd must
   be accepted and aborted with a "rejected: tree: ..." reason.

Skips (exit 0 with a message) when the `cyclonedds` package is not installed.

    python3 tests/interop/cyclone_interop.py [path/to/jamb]

The jamb binary defaults to $JAMB, else target/debug/jamb under $CARGO_TARGET_DIR or the
repository.
"""

import math
import os
import random
import struct
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass

try:
    from cyclonedds.domain import DomainParticipant
    from cyclonedds.idl import IdlStruct
    import cyclonedds.idl.types as types
    from cyclonedds.pub import DataWriter
    from cyclonedds.qos import Policy, Qos
    from cyclonedds.topic import Topic
except ImportError:
    print("SKIP: the Python cyclonedds package is not installed (pip install cyclonedds)")
    sys.exit(0)


@dataclass
class Time(IdlStruct, typename="builtin_interfaces::msg::dds_::Time_"):
    sec: types.int32
    nanosec: types.uint32


@dataclass
class Header(IdlStruct, typename="std_msgs::msg::dds_::Header_"):
    stamp: Time
    frame_id: str


@dataclass
class JointState(IdlStruct, typename="sensor_msgs::msg::dds_::JointState_"):
    header: Header
    name: types.sequence[str]
    position: types.sequence[types.float64]
    velocity: types.sequence[types.float64]
    effort: types.sequence[types.float64]


@dataclass
class PointField(IdlStruct, typename="sensor_msgs::msg::dds_::PointField_"):
    name: str
    offset: types.uint32
    datatype: types.uint8
    count: types.uint32


@dataclass
class PointCloud2(IdlStruct, typename="sensor_msgs::msg::dds_::PointCloud2_"):
    header: Header
    height: types.uint32
    width: types.uint32
    fields: types.sequence[PointField]
    is_bigendian: bool
    point_step: types.uint32
    row_step: types.uint32
    data: types.sequence[types.uint8]
    is_dense: bool


@dataclass
class RunTreeGoal(IdlStruct, typename="jamb_interfaces::action::dds_::RunTree_Goal_"):
    tree: str
    main: str
    params_yaml: str


@dataclass
class RunTreeResult(IdlStruct, typename="jamb_interfaces::action::dds_::RunTree_Result_"):
    success: bool
    failure_reason: str
    report_yaml: str


# rmw_cyclonedds puts (last 8 bytes of the client GUID, sequence number) before a request
# and the same before its reply.
@dataclass
class SendGoalRequest(IdlStruct, typename="jamb_interfaces::action::dds_::RunTree_SendGoal_Request_"):
    guid: types.array[types.uint8, 8]
    seq_high: types.int32
    seq_low: types.uint32
    goal_id: types.array[types.uint8, 16]
    goal: RunTreeGoal


@dataclass
class SendGoalResponse(IdlStruct, typename="jamb_interfaces::action::dds_::RunTree_SendGoal_Response_"):
    guid: types.array[types.uint8, 8]
    seq_high: types.int32
    seq_low: types.uint32
    accepted: bool
    stamp: Time


@dataclass
class GetResultRequest(IdlStruct, typename="jamb_interfaces::action::dds_::RunTree_GetResult_Request_"):
    guid: types.array[types.uint8, 8]
    seq_high: types.int32
    seq_low: types.uint32
    goal_id: types.array[types.uint8, 16]


@dataclass
class GetResultResponse(IdlStruct, typename="jamb_interfaces::action::dds_::RunTree_GetResult_Response_"):
    guid: types.array[types.uint8, 8]
    seq_high: types.int32
    seq_low: types.uint32
    status: types.int8
    result: RunTreeResult


def jamb_binary():
    if len(sys.argv) > 1:
        return sys.argv[1]
    if os.environ.get("JAMB"):
        return os.environ["JAMB"]
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(repo, "target"))
    return os.path.join(target, "debug", "jamb")


ARM = ["arm_lift_joint", "arm_flex_joint", "arm_roll_joint", "wrist_flex_joint", "wrist_roll_joint"]
ARM_POSITIONS = [0.1, -0.5, 0.0, -1.57, 0.25]


def organized_cloud(stamp):
    """4x3 points: x y z FLOAT32, 4 bytes padding, rgb UINT32 at 16; 8 bytes padding per row;
    points 1 and 6 have no return (NaN)."""
    width, height, step = 4, 3, 20
    row_step = width * step + 8
    data = bytearray(row_step * height)
    for v in range(height):
        for u in range(width):
            i = v * width + u
            x, y, z = (0.1 * u, 0.2 * v, 1.0 + 0.01 * i)
            if i in (1, 6):
                x = y = z = math.nan
            rgb = (10 * u + 5) << 16 | (20 * v + 7) << 8 | (i + 1)
            struct.pack_into("<fff4xI", data, v * row_step + u * step, x, y, z, rgb)
    fields = [
        PointField("x", 0, 7, 1),
        PointField("y", 4, 7, 1),
        PointField("z", 8, 7, 1),
        PointField("rgb", 16, 6, 1),
    ]
    return PointCloud2(
        Header(stamp, "head_rgbd_sensor_rgb_frame"), height, width, fields, False, step,
        row_step, list(data), False)


def call_run_tree(participant, jamb, tmp, domain):
    """Starts `jamb serve` and sends it a goal from Cyclone; returns an error text or None."""
    from cyclonedds.sub import DataReader
    repo = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ros2 = os.path.join(tmp, "serve_ros2.yaml")
    with open(ros2, "w") as f:
        f.write(f"domain_id: {domain}\nlocalhost_only: true\nservice_mapping: cyclone\n"
                "timeouts: {discovery: 1.0}\n")
    mission = os.path.join(tmp, "mission.yaml")
    with open(mission, "w") as f:
        f.write("backend: ros2\ndetector: geometric\n"
                f"data_dir: {tmp}/data\ntrees: [{repo}/trees]\nskills: {repo}/skills\n"
                f"urdf: {repo}/urdf/hsrb.urdf\nlearning: {repo}/config/learning.yaml\nros2: {ros2}\n")
    log = open(os.path.join(tmp, "serve.log"), "w+")
    env = dict(os.environ)
    env.pop("ROS_DOMAIN_ID", None)
    serve = subprocess.Popen([jamb, "serve", "--config", mission], stdout=subprocess.DEVNULL,
                             stderr=log, env=env)
    try:
        reliable = Qos(Policy.Reliability.Reliable(max_blocking_time=1_000_000_000), Policy.History.KeepLast(10))
        topic = lambda name, t: Topic(participant, f"{name}", t)
        goal_w = DataWriter(participant, topic("rq/jamb/run_tree/_action/send_goalRequest", SendGoalRequest), reliable)
        goal_r = DataReader(participant, topic("rr/jamb/run_tree/_action/send_goalReply", SendGoalResponse), reliable)
        result_w = DataWriter(participant, topic("rq/jamb/run_tree/_action/get_resultRequest", GetResultRequest), reliable)
        result_r = DataReader(participant, topic("rr/jamb/run_tree/_action/get_resultReply", GetResultResponse), reliable)
        guid = list(random.randbytes(8))
        goal_id = list(random.randbytes(16))
        started = time.time()
        while time.time() - started < 60:
            log.seek(0)
            if "ready" in log.read():
                break
            time.sleep(0.2)
        else:
            return "jamb serve did not become ready"
        # Send until the goal is answered (requests written before discovery are lost).
        accepted = None
        started = time.time()
        while accepted is None and time.time() - started < 30:
            goal_w.write(SendGoalRequest(guid, 0, 1, goal_id, RunTreeGoal("../../etc/passwd", "", "")))
            time.sleep(0.5)
            for r in goal_r.take(N=10):
                if list(r.guid) == guid:
                    accepted = r.accepted
        if accepted is None:
            return "no answer to the goal"
        if not accepted:
            return "the goal was not accepted"
        result = None
        started = time.time()
        while result is None and time.time() - started < 30:
            result_w.write(GetResultRequest(guid, 0, 2, goal_id))
            time.sleep(0.5)
            for r in result_r.take(N=10):
                if list(r.guid) == guid:
                    result = r
        if result is None:
            return "no result"
        reason = result.result.failure_reason
        print(f"run_tree from Cyclone: status {result.status}, success {result.result.success}, "
              f"failure_reason: {reason}")
        if result.result.success or not reason.startswith("rejected: tree:"):
            return f"unexpected result {result}"
        return None
    finally:
        serve.kill()
        serve.wait()


def main():
    jamb = jamb_binary()
    if not os.path.exists(jamb):
        print(f"FAIL: no jamb binary at {jamb} (build it or pass its path)")
        return 1
    domain = random.randint(150, 229)
    os.environ["CYCLONEDDS_URI"] = (
        "<CycloneDDS><Domain><General><Interfaces>"
        '<NetworkInterface address="127.0.0.1"/></Interfaces>'
        "<AllowMulticast>false</AllowMulticast></General>"
        '<Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address="127.0.0.1"/>'
        "</Peers></Discovery></Domain></CycloneDDS>")
    participant = DomainParticipant(domain)
    sensor = Qos(Policy.Reliability.BestEffort, Policy.History.KeepLast(5))
    js_writer = DataWriter(participant, Topic(participant, "rt/joint_states", JointState), sensor)
    cloud_writer = DataWriter(
        participant,
        Topic(participant, "rt/head_rgbd_sensor/depth_registered/rectified_points", PointCloud2),
        sensor)

    with tempfile.TemporaryDirectory() as tmp:
        config = os.path.join(tmp, "hsr_ros2.yaml")
        with open(config, "w") as f:
            f.write(f"domain_id: {domain}\nlocalhost_only: true\n")
        env = dict(os.environ)
        env.pop("ROS_DOMAIN_ID", None)
        echo = subprocess.Popen(
            [jamb, "ros2-echo", "--ros2-config", config, "--count", "1", "--timeout", "30"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
        started = time.time()
        while echo.poll() is None and time.time() - started < 40:
            now = time.time()
            stamp = Time(int(now), int((now % 1) * 1e9))
            js_writer.write(JointState(Header(stamp, ""), ARM, ARM_POSITIONS, [0.0] * 5, []))
            cloud_writer.write(organized_cloud(stamp))
            time.sleep(0.1)
        if echo.poll() is None:
            echo.kill()
        out, err = echo.communicate()
        call_error = call_run_tree(participant, jamb, tmp, domain)
    print(out, end="")
    expected = [
        "joint_states: 5 joints: arm_lift_joint=0.1000 arm_flex_joint=-0.5000",
        "wrist_flex_joint=-1.5700 wrist_roll_joint=0.2500",
        "cloud: 4x3 10 valid of 12; first valid Some([0.0, 0.0, 1.0]) colour Some([5, 7, 1])",
    ]
    missing = [e for e in expected if e not in out]
    if echo.returncode != 0 or missing:
        print(f"FAIL: jamb ros2-echo exited {echo.returncode}; missing {missing}\n{err}")
        return 1
    print(f"PASS: jamb decoded Cyclone DDS's JointState and organized PointCloud2 (domain {domain})")
    if call_error:
        print(f"FAIL: /jamb/run_tree from Cyclone: {call_error}")
        return 1
    print("PASS: Cyclone DDS called /jamb/run_tree and got the rejection with its reason")
    return 0


if __name__ == "__main__":
    sys.exit(main())
