# How `jamb run` and the mission layer set up a robot. Paths are relative to this file.
# Every field is optional; the values below are the defaults.

# The robot backend: `sim` (the built-in door world) or `ros2` (the HSR over ROS 2, run by
# `jamb serve`).
backend: sim
# The door world the simulator loads (sim backend only).
world: worlds/default.yaml
# The robot's kinematic model.
urdf: ../urdf/hsrb.urdf
# The door detector: `auto` uses the ONNX model when the file exists and the model-free
# geometric detector otherwise; `onnx` requires the model; `geometric` never loads it.
detector: auto
model: ../models/door_detector.onnx
# Where the semantic map (semantic_map.sqlite) lives. JAMB_DATA_DIR overrides it.
data_dir: ../data
# Directories searched for trees started by name (`open_door` is trees/open_door.yaml).
trees: [../trees]
# Skill manifests.
skills: ../skills
# Learning settings (fit parameters of the kinematic models).
learning: learning.yaml
# The ROS 2 backend's topic and action names, max ages and timeouts.
ros2: hsr_ros2.yaml
