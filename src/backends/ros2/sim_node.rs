//! The built-in door world as a ROS 2 node speaking the HSR's topics and actions, so the
//! whole ROS 2 path runs on one machine. It paces simulated time against the wall clock
//! (`rate` simulated seconds per wall second) and publishes it on `/clock`, with joint
//! states, odometry, TF, the wrist wrench and, at `camera_hz`, the head camera's cloud,
//! image and CameraInfo; it serves the trajectory and grasp actions, `cmd_vel` and the
//! compliance service from the same simulator backend `jamb run` uses.
//!
//! Everything runs on one thread (a tokio `LocalSet`), which the simulator's clock needs.

use std::time::{Duration, Instant};

use futures::{FutureExt, StreamExt};
use ros2_client::action::{AsyncActionServer, GoalEndStatus};
use ros2_client::{ActionTypeName, Node, Publisher, ServiceMapping, ServiceTypeName};

use super::action_serve::{serve_action, Start};
use super::cloud_encode::encode_cloud;
use super::config::Ros2Config;
use super::context::{create_node, ros_name};
use super::msg::builtin::{Clock as ClockMsg, Time};
use super::msg::control::{
    FollowJointTrajectoryFeedback, FollowJointTrajectoryGoal, FollowJointTrajectoryResult,
    GripperApplyEffortGoal, GripperApplyEffortResult,
};
use super::msg::geometry::{
    Pose, PoseWithCovariance, Transform, TransformStamped, Twist, TwistWithCovariance, Vector3,
    Wrench as WrenchMsg, WrenchStamped,
};
use super::msg::jamb::{SetComplianceRequest, SetComplianceResponse};
use super::msg::nav::Odometry;
use super::msg::sensor::{CameraInfo, Image, JointState as JointStateMsg, PointCloud2};
use super::msg::std_msgs::Header;
use super::msg::tf2::TfMessage;
use super::msg::RosType;
use super::qos;
use super::sim_motion::{JointRoles, MotionQueue};
use super::Ros2Error;
use crate::backends::sim::SimBackend;
use crate::robot::interface::{
    frames, Arm, Base, BaseVelocity, Camera, CameraFrame, Clock, Compliance, ForceTorqueSensor,
    FrameLookup, Gripper, RobotError,
};

/// How the simulator node runs.
#[derive(Debug, Clone)]
pub struct SimNodeOptions {
    /// Names (topics, actions, joints) and the DDS domain.
    pub config: Ros2Config,
    /// Simulated seconds per wall second.
    pub rate: f64,
    /// Wall seconds between simulation steps (each advances `rate × tick` simulated s).
    pub tick: f64,
    /// Camera frames per simulated second.
    pub camera_hz: f64,
}

/// The frames published on `/tf`, each as a child of `odom`.
const TF_FRAMES: [&str; 4] = [
    frames::BASE_FOOTPRINT,
    frames::HAND_PALM,
    frames::WRIST_FT_SENSOR,
    frames::HEAD_RGBD_SENSOR_RGB,
];

fn create_err(what: &str) -> impl Fn(ros2_client::CreateError) -> Ros2Error + '_ {
    move |e| Ros2Error::Create {
        what: what.to_owned(),
        message: format!("{e:?}"),
    }
}

fn publisher<M: RosType + serde::Serialize>(
    node: &mut Node,
    topic: &str,
    qos: ros2_client::QosProfile,
) -> Result<Publisher<M>, Ros2Error> {
    let t = node
        .create_topic(&ros_name(topic)?, M::type_name(), &qos)
        .map_err(create_err(topic))?;
    node.create_publisher(&t, Some(qos))
        .map_err(create_err(topic))
}

type TrajectoryServer = AsyncActionServer<
    FollowJointTrajectoryGoal,
    FollowJointTrajectoryResult,
    FollowJointTrajectoryFeedback,
>;

fn trajectory_server(
    node: &mut Node,
    mapping: ServiceMapping,
    name: &str,
) -> Result<TrajectoryServer, Ros2Error> {
    Ok(AsyncActionServer::new(
        node.create_action_server(
            mapping,
            &ros_name(name)?,
            &ActionTypeName::new("control_msgs", "FollowJointTrajectory"),
            qos::action_server(),
        )
        .map_err(create_err(name))?,
    ))
}

/// The FollowJointTrajectory result for a simulator outcome.
fn trajectory_result(
    outcome: Result<(), RobotError>,
) -> (GoalEndStatus, FollowJointTrajectoryResult) {
    let r = |code, s: String| FollowJointTrajectoryResult {
        error_code: code,
        error_string: s,
    };
    match outcome {
        Ok(()) => (
            GoalEndStatus::Succeeded,
            r(FollowJointTrajectoryResult::SUCCESSFUL, String::new()),
        ),
        Err(RobotError::GraspLost(why)) => (
            GoalEndStatus::Aborted,
            r(
                FollowJointTrajectoryResult::PATH_TOLERANCE_VIOLATED,
                format!("grasp lost: {why}"),
            ),
        ),
        Err(e @ RobotError::UnknownJoint(_)) => (
            GoalEndStatus::Aborted,
            r(FollowJointTrajectoryResult::INVALID_JOINTS, e.to_string()),
        ),
        Err(e @ RobotError::Timeout { .. }) => (
            GoalEndStatus::Aborted,
            r(
                FollowJointTrajectoryResult::GOAL_TOLERANCE_VIOLATED,
                e.to_string(),
            ),
        ),
        Err(RobotError::Rejected { reason, .. }) => (
            GoalEndStatus::Aborted,
            r(FollowJointTrajectoryResult::INVALID_GOAL, reason),
        ),
        Err(e) => (
            GoalEndStatus::Aborted,
            r(FollowJointTrajectoryResult::INVALID_GOAL, e.to_string()),
        ),
    }
}

/// Serves one trajectory controller: goals go to the motion queue.
async fn serve_trajectories(server: TrajectoryServer, queue: MotionQueue, sim: SimBackend) {
    let start = move |goal: FollowJointTrajectoryGoal| {
        let t = goal.trajectory;
        let points: Vec<(f64, Vec<f64>)> = t
            .points
            .iter()
            .map(|p| (p.time_from_start.seconds(), p.positions.clone()))
            .collect();
        if t.joint_names.is_empty()
            || points.is_empty()
            || points.iter().any(|p| p.1.len() != t.joint_names.len())
        {
            return Start::Refuse(
                trajectory_result(Err(RobotError::rejected(
                    "trajectory",
                    "needs joint names and points sized to them",
                )))
                .1,
            );
        }
        let stamp = t.header.stamp.seconds();
        let start = if stamp > 0.0 {
            stamp.max(sim.now())
        } else {
            0.0
        };
        let done = queue.push(start, t.joint_names, points);
        Start::Run(
            async move {
                let outcome = done.await.unwrap_or_else(|_| {
                    Err(RobotError::Backend(
                        "the simulator dropped the motion".into(),
                    ))
                });
                trajectory_result(outcome)
            }
            .boxed_local(),
        )
    };
    let aborted = |why: &str| FollowJointTrajectoryResult {
        error_code: FollowJointTrajectoryResult::INVALID_GOAL,
        error_string: why.to_owned(),
    };
    serve_action(
        server,
        start,
        || aborted("preempted by a newer goal"),
        || aborted("cancelled"),
    )
    .await
}

/// Serves the grasp action.
async fn serve_grasp(
    server: AsyncActionServer<
        GripperApplyEffortGoal,
        GripperApplyEffortResult,
        GripperApplyEffortResult,
    >,
    sim: SimBackend,
    effort_per_newton: f64,
) {
    let start = move |goal: GripperApplyEffortGoal| {
        let force = goal.effort / effort_per_newton;
        let sim = sim.clone();
        Start::Run(
            async move {
                match sim.grasp(force).await {
                    Ok(holding) => (
                        GoalEndStatus::Succeeded,
                        GripperApplyEffortResult {
                            effort: goal.effort,
                            stalled: holding,
                            reached_goal: true,
                        },
                    ),
                    Err(_) => (GoalEndStatus::Aborted, GripperApplyEffortResult::default()),
                }
            }
            .boxed_local(),
        )
    };
    serve_action(
        server,
        start,
        GripperApplyEffortResult::default,
        GripperApplyEffortResult::default,
    )
    .await
}

/// Planar body-frame velocity from world-frame base joint velocities.
fn body_velocity(yaw: f64, v: [f64; 3]) -> [f64; 3] {
    let (s, c) = yaw.sin_cos();
    [c * v[0] + s * v[1], -s * v[0] + c * v[1], v[2]]
}

/// The state publishers of one step.
struct StatePublishers {
    clock: Publisher<ClockMsg>,
    joint_states: Publisher<JointStateMsg>,
    odometry: Publisher<Odometry>,
    tf: Publisher<TfMessage>,
    wrench: Publisher<WrenchStamped>,
}

impl StatePublishers {
    fn publish(&self, sim: &SimBackend, base_joints: &[String]) -> Result<(), RobotError> {
        let now = sim.now();
        let stamp = Time::from_seconds(now);
        let header = |frame: &str| Header {
            stamp,
            frame_id: frame.to_owned(),
        };
        let _ = self.clock.publish(ClockMsg { clock: stamp });
        let js = sim
            .joint_state()
            .now_or_never()
            .unwrap_or_else(|| Err(RobotError::Backend("joint state not ready".into())))?;
        let mut msg = JointStateMsg {
            header: header(""),
            ..Default::default()
        };
        let mut base = [0.0; 3];
        for (i, name) in js.names.iter().enumerate() {
            if let Some(k) = base_joints.iter().position(|b| b == name) {
                base[k] = js.velocities[i];
                continue;
            }
            msg.name.push(name.clone());
            msg.position.push(js.positions[i]);
            msg.velocity.push(js.velocities[i]);
        }
        let _ = self.joint_states.publish(msg);
        let pose = sim
            .pose()
            .now_or_never()
            .unwrap_or_else(|| Err(RobotError::Backend("pose not ready".into())))?;
        let v = body_velocity(pose.rotation.euler_angles().2, base);
        let _ = self.odometry.publish(Odometry {
            header: header(frames::ODOM),
            child_frame_id: frames::BASE_FOOTPRINT.into(),
            pose: PoseWithCovariance {
                pose: Pose::from(&pose),
                ..Default::default()
            },
            twist: TwistWithCovariance {
                twist: Twist {
                    linear: Vector3 {
                        x: v[0],
                        y: v[1],
                        z: 0.0,
                    },
                    angular: Vector3 {
                        x: 0.0,
                        y: 0.0,
                        z: v[2],
                    },
                },
                ..Default::default()
            },
        });
        let mut transforms = Vec::with_capacity(TF_FRAMES.len());
        for frame in TF_FRAMES {
            let t = sim.pose_of(frame, frames::ODOM)?;
            transforms.push(TransformStamped {
                header: header(frames::ODOM),
                child_frame_id: frame.into(),
                transform: Transform::from(&t),
            });
        }
        let _ = self.tf.publish(TfMessage { transforms });
        if let Some(Ok(w)) = sim.wrench().now_or_never() {
            let _ = self.wrench.publish(WrenchStamped {
                header: header(frames::WRIST_FT_SENSOR),
                wrench: WrenchMsg {
                    force: w.force.into(),
                    torque: w.torque.into(),
                },
            });
        }
        Ok(())
    }
}

/// The camera's messages of one frame; `None` for a frame without intrinsics or colours
/// (the simulator's frames have both).
fn camera_messages(frame: &CameraFrame) -> Option<(PointCloud2, Image, CameraInfo)> {
    let c = &frame.cloud;
    let (k, colours) = (c.intrinsics()?, c.colours()?);
    let (width, height) = (c.width() as u32, c.height() as u32);
    let header = Header::new(frame.stamp, frame.frame_id.clone());
    let cloud = encode_cloud(header.clone(), width, height, c.points(), colours);
    let image = Image {
        header: header.clone(),
        height,
        width,
        encoding: "rgb8".into(),
        is_bigendian: 0,
        step: 3 * width,
        data: colours.iter().flatten().copied().collect(),
    };
    let info = CameraInfo {
        header,
        height: k.height,
        width: k.width,
        distortion_model: "plumb_bob".into(),
        d: vec![0.0; 5],
        k: [k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0],
        r: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
        p: [
            k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0,
        ],
        ..Default::default()
    };
    Some((cloud, image, info))
}

/// A summary of what the camera would see change: joint positions and door openings.
fn scene_signature(sim: &SimBackend) -> Vec<f64> {
    let mut s = sim
        .joint_state()
        .now_or_never()
        .and_then(Result::ok)
        .map(|j| j.positions)
        .unwrap_or_default();
    let truth = sim.ground_truth();
    for name in truth.door_names() {
        if let Some(d) = truth.door(&name) {
            s.push(d.position);
        }
    }
    s
}

/// How often (simulated s) the camera loop looks whether a frame is due.
const CAMERA_POLL: f64 = 0.05;
/// Joint speeds below this (rad/s, m/s) count as standing still.
const STILL: f64 = 1e-3;

/// Publishes camera frames: a new rendering as soon as the robot stands still in a scene
/// that changed since the last one (a skill captures after its motion ends), at most `hz`
/// renderings a simulated second while it moves, and the last frame re-stamped at `hz`
/// while nothing changes. Ray casting every frame at a fixed rate would cost a core.
async fn camera_loop(
    sim: SimBackend,
    hz: f64,
    cloud: Publisher<PointCloud2>,
    image: Publisher<Image>,
    info: Publisher<CameraInfo>,
) {
    let mut last: Option<(Vec<f64>, (PointCloud2, Image, CameraInfo))> = None;
    let mut last_publish = f64::NEG_INFINITY;
    let mut last_render = f64::NEG_INFINITY;
    loop {
        let now = sim.now();
        let signature = scene_signature(&sim);
        let unchanged = last.as_ref().is_some_and(|(s, _)| {
            s.len() == signature.len()
                && s.iter().zip(&signature).all(|(a, b)| (a - b).abs() < 1e-5)
        });
        let still = sim
            .joint_state()
            .now_or_never()
            .and_then(Result::ok)
            .is_some_and(|j| j.velocities.iter().all(|v| v.abs() < STILL));
        let due = now - last_publish >= 1.0 / hz;
        let render = !unchanged && (still || now - last_render >= 1.0 / hz);
        if render {
            if let Some(messages) = sim.capture().await.ok().and_then(|f| camera_messages(&f)) {
                last = Some((signature, messages));
                last_render = now;
            }
        }
        if render || due {
            if let Some((_, (c, i, k))) = last.as_mut() {
                let stamp = Time::from_seconds(sim.now());
                c.header.stamp = stamp;
                i.header.stamp = stamp;
                k.header.stamp = stamp;
                let _ = info.publish(k.clone());
                let _ = image.publish(i.clone());
                let _ = cloud.publish(c.clone());
                last_publish = now;
            }
        }
        let _ = sim.sleep(CAMERA_POLL).await;
    }
}

/// Drives the base from `cmd_vel`: each message drives for `hold` simulated seconds (a
/// watchdog: the base stops when messages stop), a zero twist stops at once.
async fn cmd_vel_loop(sub: ros2_client::Subscription<Twist>, sim: SimBackend, hold: f64) {
    let stream = sub.async_stream();
    futures::pin_mut!(stream);
    let mut driving: Option<tokio::task::JoinHandle<()>> = None;
    while let Some(item) = stream.next().await {
        let Ok((t, _)) = item else { continue };
        if let Some(h) = driving.take() {
            h.abort();
        }
        let v = BaseVelocity {
            vx: t.linear.x,
            vy: t.linear.y,
            wz: t.angular.z,
        };
        if v.vx != 0.0 || v.vy != 0.0 || v.wz != 0.0 {
            let sim = sim.clone();
            driving = Some(tokio::task::spawn_local(async move {
                let _ = sim.drive(v, hold).await;
            }));
        }
    }
}

/// Serves SetCompliance from the simulator.
async fn compliance_loop(
    server: ros2_client::Server<SetComplianceRequest, SetComplianceResponse>,
    sim: SimBackend,
) {
    loop {
        let Ok((id, request)) = server.async_receive_request().await else {
            continue;
        };
        let compliance = request.enabled.then(|| Compliance {
            linear: request.linear.into(),
            angular: request.angular.into(),
        });
        let response = match sim.set_compliance(compliance).await {
            Ok(()) => SetComplianceResponse {
                accepted: true,
                message: String::new(),
            },
            Err(e) => SetComplianceResponse {
                accepted: false,
                message: e.to_string(),
            },
        };
        let _ = server.async_send_response(id, response).await;
    }
}

/// Reports on stderr when a simulated door opens or closes (the truth the node's users
/// cannot see through the robot interface: tests and demos read it).
struct DoorWatch {
    open: Vec<(String, bool)>,
}

impl DoorWatch {
    fn new(sim: &SimBackend) -> Self {
        let truth = sim.ground_truth();
        let open = truth
            .door_names()
            .into_iter()
            .map(|n| {
                let open = truth.door(&n).is_some_and(|d| d.open);
                (n, open)
            })
            .collect();
        DoorWatch { open }
    }

    fn report_changes(&mut self, sim: &SimBackend) {
        let truth = sim.ground_truth();
        for (name, was_open) in &mut self.open {
            if let Some(d) = truth.door(name) {
                if d.open != *was_open {
                    *was_open = d.open;
                    eprintln!(
                        "jamb sim-node: door `{name}` {} at {:.3} (t = {:.2} s)",
                        if d.open { "opened" } else { "closed" },
                        d.position,
                        truth.time()
                    );
                }
            }
        }
    }
}

/// Runs the simulator node until `stop` resolves. Call inside a tokio `LocalSet`.
pub async fn run_sim_node(
    sim: SimBackend,
    options: SimNodeOptions,
    stop: impl std::future::Future<Output = ()>,
) -> Result<(), Ros2Error> {
    let config = &options.config;
    let mut node = create_node(
        config.domain_id,
        config.localhost_only,
        &config.namespace,
        "jamb_sim",
    )?;
    let spinner = node.spinner().map_err(create_err("spinner"))?;
    tokio::task::spawn_local(async move {
        let _ = spinner.spin().await;
    });
    let t = &config.topics;
    let state = StatePublishers {
        clock: publisher(&mut node, &t.clock, qos::sensor_data())?,
        joint_states: publisher(&mut node, &t.joint_states, qos::sensor_data())?,
        odometry: publisher(&mut node, &t.odometry, qos::sensor_data())?,
        tf: publisher(&mut node, &t.tf, qos::reliable())?,
        wrench: publisher(&mut node, &t.wrist_wrench, qos::sensor_data())?,
    };
    let cloud = publisher(&mut node, &t.cloud, qos::sensor_data())?;
    let image = publisher(&mut node, &t.image, qos::sensor_data())?;
    let info = publisher(&mut node, &t.camera_info, qos::sensor_data())?;

    let queue = MotionQueue::default();
    let mapping = config.service_mapping.mapping();
    let a = &config.actions;
    for name in [&a.arm, &a.head, &a.base, &a.gripper] {
        let server = trajectory_server(&mut node, mapping, name)?;
        tokio::task::spawn_local(serve_trajectories(server, queue.clone(), sim.clone()));
    }
    let (package, type_name) = a
        .grasp_type
        .split_once('/')
        .unwrap_or(("tmc_control_msgs", "GripperApplyEffort"));
    let grasp = AsyncActionServer::new(
        node.create_action_server(
            mapping,
            &ros_name(&a.grasp)?,
            &ActionTypeName::new(package, type_name),
            qos::action_server(),
        )
        .map_err(create_err(&a.grasp))?,
    );
    tokio::task::spawn_local(serve_grasp(
        grasp,
        sim.clone(),
        config.gripper.effort_per_newton,
    ));
    let compliance = node
        .create_server(
            mapping,
            &ros_name(&config.services.compliance)?,
            &ServiceTypeName::new("jamb_interfaces", "SetCompliance"),
            qos::reliable(),
            qos::reliable(),
        )
        .map_err(create_err(&config.services.compliance))?;
    tokio::task::spawn_local(compliance_loop(compliance, sim.clone()));
    let cmd_topic = node
        .create_topic(&ros_name(&t.cmd_vel)?, Twist::type_name(), &qos::reliable())
        .map_err(create_err(&t.cmd_vel))?;
    let cmd_vel = node
        .create_subscription::<Twist>(&cmd_topic, None)
        .map_err(create_err(&t.cmd_vel))?;
    tokio::task::spawn_local(cmd_vel_loop(
        cmd_vel,
        sim.clone(),
        3.0 * config.motion.cmd_vel_period,
    ));
    tokio::task::spawn_local(camera_loop(
        sim.clone(),
        options.camera_hz,
        cloud,
        image,
        info,
    ));

    let roles = JointRoles {
        head: config.joints.head.clone(),
        hand: config.joints.hand.clone(),
        yaw: config.joints.base[2].clone(),
        hand_open: config.gripper.open_position,
    };
    let base_joints = config.joints.base.clone();
    let mut doors = DoorWatch::new(&sim);
    let step = options.rate * options.tick;
    let tick = Duration::from_secs_f64(options.tick);
    let pace = async {
        let mut next = Instant::now();
        loop {
            // Register this step's deadline first, so no other waiter advances past it
            // while the wall clock catches up.
            let mut wait = sim.sleep(step);
            let _ = futures::poll!(&mut wait);
            next += tick;
            let now = Instant::now();
            if next < now {
                next = now;
            }
            tokio::time::sleep_until(next.into()).await;
            let _ = wait.await;
            queue.start_due(sim.now(), &sim, &roles);
            let _ = state.publish(&sim, &base_joints);
            doors.report_changes(&sim);
        }
    };
    futures::pin_mut!(pace, stop);
    futures::future::select(pace, stop).await;
    let truth = sim.ground_truth();
    for name in truth.door_names() {
        if let Some(d) = truth.door(&name) {
            eprintln!(
                "jamb sim-node: door `{name}` at {:.3} ({}) when stopping",
                d.position,
                if d.open { "open" } else { "closed" }
            );
        }
    }
    drop(node);
    Ok(())
}
