# How `jamb run` and the mission layer set up a robot. Paths are relative to this file;
# `builtin:/...` names a file built into the binary (`builtin:/urdf/hsrb.urdf`).
# Every field is optional; the values below are the defaults. Without --config, jamb uses
# $JAMB_CONFIG, else ./config/default.yaml, else ~/.config/jamb/config.yaml, else this file
# as built into the binary.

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
# Where the semantic map (semantic_map.sqlite) lives. JAMB_DATA_DIR overrides it; the
# built-in configuration keeps it in the user's data directory (~/.local/share/jamb).
data_dir: ../data
# Directories searched for trees started by name (`open_door` is trees/open_door.yaml).
trees: [../trees]
# Skill manifests.
skills: ../skills
# Learning settings (fit parameters of the kinematic models).
learning: learning.yaml
# The ROS 2 backend's topic and action names, max ages and timeouts.
ros2: hsr_ros2.yaml
# The robot interface's low-level recovery, in front of every backend: a frame or joint
# state older than its max age (or no frame) is read again for sensor_retry_s, a lost link
# is waited out for reconnect_s, a goal refused at once (or timed out with nothing moved) is
# sent again once, and a free arm motion whose joints stop under way or whose wrist feels
# contact_force_n more than before its first try (an unexpected contact) is stopped, waited out
# (contact_wait_s, doubling) and resent contact_retries times.
recovery:
  max_frame_age_s: 0.5
  max_joint_state_age_s: 0.1
  sensor_retry_s: 3.0
  reconnect_s: 3.0
  contact_retries: 2
  contact_wait_s: 1.0
  contact_force_n: 25.0
# The HTTP mission API (`jamb serve --http ADDR`; --http overrides `bind`).
http:
  # Loopback only unless a token is configured: another address without a token is refused.
  bind: 127.0.0.1:8470
  # The bearer token every route but /healthz requires: read from `token_file` when set,
  # else from the environment variable `token_env`. With neither, only loopback is served
  # and requests need no token.
  # token_file: /etc/jamb/http_token
  token_env: JAMB_HTTP_TOKEN
  # Whether `"preempt": true` may cancel the running mission to start another.
  allow_preempt: false
  # The largest request body accepted (bytes).
  body_limit_bytes: 16384
# Home Assistant over MQTT discovery (`jamb serve --mqtt mqtt://HOST:PORT`; --mqtt
# overrides `url`). Home Assistant's MQTT integration then shows the robot as a device: a
# button per runnable tree, a mission sensor, a cancel button.
mqtt:
  # The broker; mqtts:// connects with TLS.
  # url: mqtt://homeassistant.local:1883
  # username: jamb
  # The password: read from `password_file` when set, else from `password_env`.
  # password_file: /etc/jamb/mqtt_password
  password_env: JAMB_MQTT_PASSWORD
  # TLS: the broker's CA (PEM; default: the system's roots) and an optional client
  # certificate and key (PEM).
  # ca_file: /etc/jamb/mqtt_ca.pem
  # client_cert_file: /etc/jamb/mqtt_client.pem
  # client_key_file: /etc/jamb/mqtt_client.key
  discovery_prefix: homeassistant
  # jamb's own topics: BASE/availability, BASE/mission, BASE/report, BASE/start,
  # BASE/cancel, BASE/response.
  base_topic: jamb
  device_id: jamb_hsr
  device_name: HSR
  # Progress messages per second at most while a mission runs.
  progress_hz: 2
