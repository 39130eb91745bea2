# The ROS 2 backend: the HSR's topic, action and service names, how old each topic's latest
# message may be, and how long commands may take. Every field is optional; the values below
# are the defaults. `jamb serve` reads it through `ros2:` in the mission configuration.

# DDS domain (ROS_DOMAIN_ID overrides it).
domain_id: 0
# Restrict DDS to 127.0.0.1 (ROS_LOCALHOST_ONLY=1 also does).
localhost_only: false
# Take time from /clock (a simulator) instead of the wall clock.
use_sim_time: false
# Request ids of services and actions on the wire: `enhanced` (ROS 2 with Fast DDS or RTI
# Connext) or `cyclone` (ROS 2 with Cyclone DDS, i.e. RMW_IMPLEMENTATION=rmw_cyclonedds_cpp).
service_mapping: enhanced
node_name: jamb
namespace: /

topics:
  joint_states: /joint_states
  odometry: /omni_base_controller/odom
  cmd_vel: /omni_base_controller/cmd_vel
  wrist_wrench: /wrist_wrench/raw
  cloud: /head_rgbd_sensor/depth_registered/rectified_points
  image: /head_rgbd_sensor/rgb/image_rect_color
  camera_info: /head_rgbd_sensor/rgb/camera_info
  tf: /tf
  tf_static: /tf_static
  clock: /clock

actions:
  arm: /arm_trajectory_controller/follow_joint_trajectory
  head: /head_trajectory_controller/follow_joint_trajectory
  base: /omni_base_controller/follow_joint_trajectory
  gripper: /gripper_controller/follow_joint_trajectory
  grasp: /gripper_controller/grasp
  # The type of the grasp action (package/Name).
  grasp_type: tmc_control_msgs/GripperApplyEffort

services:
  # jamb_interfaces/srv/SetCompliance: hand impedance (an adapter on the robot, the
  # simulator node in tests).
  compliance: /jamb/set_compliance

joints:
  arm: [arm_lift_joint, arm_flex_joint, arm_roll_joint, wrist_flex_joint, wrist_roll_joint]
  head: [head_pan_joint, head_tilt_joint]
  base: [odom_x, odom_y, odom_t]
  hand: hand_motor_joint

# Seconds (wall clock) after which a topic's latest message is stale: reading it then is an
# error the skills turn into a failure rather than acting on old data.
max_age:
  joint_states: 1.0
  odometry: 1.0
  wrist_wrench: 1.0
  cloud: 5.0
  tf: 1.0
  clock: 2.0

# Seconds (wall clock) before a call gives up.
timeouts:
  # Waiting for an action server or service to be discovered.
  discovery: 15.0
  # Waiting for a goal to be accepted or a service to answer.
  response: 5.0
  # Time a motion may take beyond its nominal duration (robot clock).
  motion_margin: 10.0
  gripper: 10.0
  # Waiting for a camera frame newer than the request.
  capture: 10.0

gripper:
  # hand_motor_joint angle of the open and of the closed hand (rad).
  open_position: 1.2
  closed_position: -0.798
  # Fingertip opening at open_position (m); linear in the angle.
  open_width: 0.132
  # Grasp effort per newton of grip force (negative closes).
  effort_per_newton: -0.01
  # Seconds the opening motion takes.
  open_seconds: 1.0
  # Fingertip opening (m) at or below which the fingers hold nothing: a grasp reads as lost
  # once a slipped handle lets them close this far.
  empty_width: 0.005

motion:
  # Speeds that time base and head goals (m/s, rad/s).
  base_linear_speed: 0.2
  base_angular_speed: 0.5
  head_speed: 1.0
  # A motion split over several controllers (arm + base) is stamped this far ahead
  # (robot clock, s) so that they start together.
  start_delay: 0.1
  # Period (s) of cmd_vel messages while driving.
  cmd_vel_period: 0.1

# The mission-layer action server.
run_tree:
  action: /jamb/run_tree
  # Feedback messages per second at most.
  feedback_hz: 5.0
  # A new goal while one runs: `reject` it, or `preempt` (cancel the running one).
  busy: reject
