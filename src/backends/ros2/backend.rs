//! The HSR over ROS 2 as a robot backend: joint states, odometry, the wrist wrench, the head
//! RGB-D cloud (+ image, CameraInfo) and TF are cached from their topics; the arm, head, base
//! and gripper are commanded through their `follow_joint_trajectory` and grasp actions; the
//! base also takes `cmd_vel`; hand compliance goes through the SetCompliance service.
//!
//! Every read refuses data older than the topic's max age, every call is bounded (discovery,
//! goal response, a deadline on the robot clock), and dropping a command's future cancels
//! its goal, so a halted skill stops the robot and nothing waits forever.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use futures::future::try_join_all;
use futures::FutureExt;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use ros2_client::action::{ActionClient, GoalStatusEnum};
use ros2_client::{ActionTypeName, Node, Publisher, ServiceMapping, ServiceTypeName};

use super::action_call::{call_action, Finished};
use super::clock::RosClock;
use super::cloud_decode::decode_cloud;
use super::config::Ros2Config;
use super::context::{create_node, ros_name, NodeError};
use super::latest::Latest;
use super::msg::builtin::{Clock as ClockMsg, Duration as DurationMsg};
use super::msg::control::{
    FollowJointTrajectoryFeedback, FollowJointTrajectoryGoal, FollowJointTrajectoryResult,
    GripperApplyEffortGoal, GripperApplyEffortResult,
};
use super::msg::geometry::{Twist, Vector3 as Vector3Msg, WrenchStamped};
use super::msg::jamb::{SetComplianceRequest, SetComplianceResponse};
use super::msg::nav::Odometry;
use super::msg::sensor::{CameraInfo, Image, JointState as JointStateMsg, PointCloud2};
use super::msg::std_msgs::Header;
use super::msg::tf2::TfMessage;
use super::msg::trajectory::{JointTrajectory as TrajectoryMsg, JointTrajectoryPoint};
use super::msg::RosType;
use super::qos;
use super::tf::TfBuffer;
use crate::geometry::wrap_angle;
use crate::robot::interface::{
    frames, Arm, Base, BaseVelocity, Camera, CameraFrame, CameraIntrinsics, Clock, Compliance,
    ForceTorqueSensor, FrameLookup, Gripper, GripperState, JointState, JointTrajectory,
    OrganizedCloud, Robot, RobotError, RobotFuture, TrajectoryPoint, Wrench,
};

type TrajectoryClient = ActionClient<
    FollowJointTrajectoryGoal,
    FollowJointTrajectoryResult,
    FollowJointTrajectoryFeedback,
>;
type GraspClient =
    ActionClient<GripperApplyEffortGoal, GripperApplyEffortResult, GripperApplyEffortResult>;
type ComplianceClient = ros2_client::Client<SetComplianceRequest, SetComplianceResponse>;

/// Why the backend could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum Ros2Error {
    #[error(transparent)]
    Node(#[from] NodeError),
    #[error("creating {what}: {message}")]
    Create { what: String, message: String },
}

/// The odometry: `base_footprint` in `odom` and the body-frame velocity.
#[derive(Debug, Clone, Copy)]
struct BaseState {
    pose: Isometry3<f64>,
    velocity: [f64; 3],
}

/// A decoded camera frame, or why the latest cloud could not be used.
#[derive(Debug, Clone)]
struct CloudEntry {
    /// Robot time of the cloud's stamp.
    stamp: f64,
    frame: Result<Arc<CameraFrame>, RobotError>,
}

/// Which controller drives a joint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Controller {
    Arm,
    Head,
    Base,
}

/// The HSR over ROS 2.
pub struct Ros2Backend {
    config: Ros2Config,
    node: Node,
    clock: RosClock,
    joint_states: Arc<Latest<JointStateMsg>>,
    odometry: Arc<Latest<BaseState>>,
    wrench: Arc<Latest<WrenchStamped>>,
    cloud: Arc<Latest<CloudEntry>>,
    camera_info: Arc<Latest<CameraIntrinsics>>,
    tf: Arc<TfBuffer>,
    arm: TrajectoryClient,
    head: TrajectoryClient,
    base: TrajectoryClient,
    gripper: TrajectoryClient,
    grasp: GraspClient,
    compliance: ComplianceClient,
    cmd_vel: Publisher<Twist>,
    holding: AtomicBool,
}

impl std::fmt::Debug for Ros2Backend {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Ros2Backend")
            .field("node", &self.config.node_name)
            .field("domain_id", &self.config.domain_id)
            .finish_non_exhaustive()
    }
}

fn create_err(what: &str) -> impl Fn(ros2_client::CreateError) -> Ros2Error + '_ {
    move |e| Ros2Error::Create {
        what: what.to_owned(),
        message: format!("{e:?}"),
    }
}

/// Camera intrinsics from a CameraInfo's `k` (`[fx 0 cx; 0 fy cy; 0 0 1]`).
pub fn intrinsics_from_camera_info(info: &CameraInfo) -> Option<CameraIntrinsics> {
    let k = info.k;
    let ok = info.width > 0 && info.height > 0 && k[0] > 0.0 && k[4] > 0.0;
    ok.then_some(CameraIntrinsics {
        width: info.width,
        height: info.height,
        fx: k[0],
        fy: k[4],
        cx: k[2],
        cy: k[5],
    })
}

/// Colours from an `rgb8`/`bgr8`/`rgba8`/`bgra8` image of the cloud's size.
fn colours_from_image(image: &Image, width: u32, height: u32) -> Option<Vec<[u8; 3]>> {
    let (channels, bgr) = match image.encoding.as_str() {
        "rgb8" => (3, false),
        "bgr8" => (3, true),
        "rgba8" => (4, false),
        "bgra8" => (4, true),
        _ => return None,
    };
    if image.width != width || image.height != height {
        return None;
    }
    let step = image.step as usize;
    if step < width as usize * channels || image.data.len() < step * height as usize {
        return None;
    }
    let mut out = Vec::with_capacity((width * height) as usize);
    for v in 0..height as usize {
        for u in 0..width as usize {
            let p = &image.data[v * step + u * channels..];
            out.push(if bgr {
                [p[2], p[1], p[0]]
            } else {
                [p[0], p[1], p[2]]
            });
        }
    }
    Some(out)
}

impl Ros2Backend {
    /// Creates the node, subscribes and creates the clients. Must be called inside a tokio
    /// runtime: the subscriptions are served by spawned tasks.
    pub fn connect(config: Ros2Config) -> Result<Arc<Self>, Ros2Error> {
        let mut node = create_node(
            config.domain_id,
            config.localhost_only,
            &config.namespace,
            &config.node_name,
        )?;
        let spinner = node.spinner().map_err(create_err("spinner"))?;
        tokio::spawn(async move {
            let _ = spinner.spin().await;
        });
        let t = &config.topics;

        let joint_states = Arc::new(Latest::new(t.joint_states.clone()));
        subscribe::<JointStateMsg, _>(&mut node, &t.joint_states, qos::sensor_data(), {
            let l = joint_states.clone();
            move |m| l.set(m)
        })?;
        let odometry = Arc::new(Latest::new(t.odometry.clone()));
        subscribe::<Odometry, _>(&mut node, &t.odometry, qos::sensor_data(), {
            let l = odometry.clone();
            move |m| {
                if let Ok(pose) = Isometry3::try_from(&m.pose.pose) {
                    let tw = m.twist.twist;
                    l.set(BaseState {
                        pose,
                        velocity: [tw.linear.x, tw.linear.y, tw.angular.z],
                    })
                }
            }
        })?;
        let wrench = Arc::new(Latest::new(t.wrist_wrench.clone()));
        subscribe::<WrenchStamped, _>(&mut node, &t.wrist_wrench, qos::sensor_data(), {
            let l = wrench.clone();
            move |m| l.set(m)
        })?;
        let tf = Arc::new(TfBuffer::new());
        subscribe::<TfMessage, _>(&mut node, &t.tf, qos::reliable(), {
            let tf = tf.clone();
            move |m| tf.insert(&m.transforms, false)
        })?;
        subscribe::<TfMessage, _>(&mut node, &t.tf_static, qos::tf_static(), {
            let tf = tf.clone();
            move |m| tf.insert(&m.transforms, true)
        })?;
        let clock = if config.use_sim_time {
            let source = Arc::new(Latest::new(t.clock.clone()));
            subscribe::<ClockMsg, _>(&mut node, &t.clock, qos::sensor_data(), {
                let l = source.clone();
                move |m| l.set(m.clock.seconds())
            })?;
            RosClock::simulated(source, config.max_age.clock)
        } else {
            RosClock::wall()
        };
        let camera_info = Arc::new(Latest::new(t.camera_info.clone()));
        subscribe::<CameraInfo, _>(&mut node, &t.camera_info, qos::sensor_data(), {
            let l = camera_info.clone();
            move |m| {
                if let Some(k) = intrinsics_from_camera_info(&m) {
                    l.set(k)
                }
            }
        })?;
        let image = Arc::new(Latest::new(t.image.clone()));
        subscribe::<Image, _>(&mut node, &t.image, qos::sensor_data(), {
            let l = image.clone();
            move |m| l.set(Arc::new(m))
        })?;
        let cloud = Arc::new(Latest::new(t.cloud.clone()));
        subscribe::<PointCloud2, _>(&mut node, &t.cloud, qos::sensor_data(), {
            let (l, tf, info, image, clock) = (
                cloud.clone(),
                tf.clone(),
                camera_info.clone(),
                image.clone(),
                clock.clone(),
            );
            let tf_age = config.max_age.tf;
            move |m: PointCloud2| {
                let stamp = clock.time_of_stamp(m.header.stamp.seconds());
                let frame = camera_frame(&m, stamp, &tf, tf_age, &info, &image);
                l.set(CloudEntry { stamp, frame });
            }
        })?;

        let fjt = ActionTypeName::new("control_msgs", "FollowJointTrajectory");
        let a = &config.actions;
        let mapping = config.service_mapping.mapping();
        let arm = trajectory_client(&mut node, mapping, &a.arm, &fjt)?;
        let head = trajectory_client(&mut node, mapping, &a.head, &fjt)?;
        let base = trajectory_client(&mut node, mapping, &a.base, &fjt)?;
        let gripper = trajectory_client(&mut node, mapping, &a.gripper, &fjt)?;
        let (package, name) = a
            .grasp_type
            .split_once('/')
            .unwrap_or(("tmc_control_msgs", "GripperApplyEffort"));
        let grasp = node
            .create_action_client(
                mapping,
                &ros_name(&a.grasp)?,
                &ActionTypeName::new(package, name),
                qos::action_client(),
            )
            .map_err(create_err(&a.grasp))?;
        let compliance = node
            .create_client(
                mapping,
                &ros_name(&config.services.compliance)?,
                &ServiceTypeName::new("jamb_interfaces", "SetCompliance"),
                qos::reliable(),
                qos::reliable(),
            )
            .map_err(create_err(&config.services.compliance))?;
        let topic = node
            .create_topic(&ros_name(&t.cmd_vel)?, Twist::type_name(), &qos::reliable())
            .map_err(create_err(&t.cmd_vel))?;
        let cmd_vel = node
            .create_publisher(&topic, None)
            .map_err(create_err(&t.cmd_vel))?;

        Ok(Arc::new(Ros2Backend {
            config,
            node,
            clock,
            joint_states,
            odometry,
            wrench,
            cloud,
            camera_info,
            tf,
            arm,
            head,
            base,
            gripper,
            grasp,
            compliance,
            cmd_vel,
            holding: AtomicBool::new(false),
        }))
    }

    /// The robot handle skills receive.
    pub fn robot(self: &Arc<Self>) -> Robot {
        Robot::from_backend(self.clone())
    }

    pub fn config(&self) -> &Ros2Config {
        &self.config
    }

    /// The ROS 2 node (to add the mission layer's action server next to the backend).
    pub fn node(&self) -> &Node {
        &self.node
    }

    /// Waits until joint states, odometry and the clock have arrived (at most `timeout`
    /// wall seconds): the robot is there.
    pub async fn wait_until_connected(&self, timeout: f64) -> Result<(), RobotError> {
        self.joint_states.wait_for(timeout, |_| true).await?;
        self.odometry.wait_for(timeout, |_| true).await?;
        Ok(())
    }

    fn controller_of(&self, joint: &str) -> Option<Controller> {
        let j = &self.config.joints;
        if j.arm.iter().any(|n| n == joint) {
            Some(Controller::Arm)
        } else if j.head.iter().any(|n| n == joint) {
            Some(Controller::Head)
        } else if j.base.iter().any(|n| n == joint) {
            Some(Controller::Base)
        } else {
            None
        }
    }

    fn client(&self, c: Controller) -> (&TrajectoryClient, &str) {
        let a = &self.config.actions;
        match c {
            Controller::Arm => (&self.arm, a.arm.as_str()),
            Controller::Head => (&self.head, a.head.as_str()),
            Controller::Base => (&self.base, a.base.as_str()),
        }
    }

    /// A deadline `seconds` of robot time from now.
    async fn deadline(&self, seconds: f64) -> Result<f64, RobotError> {
        self.clock.sleep(seconds).await?;
        Ok(seconds)
    }

    /// Sends one FollowJointTrajectory goal and maps its outcome onto [`RobotError`].
    async fn run_trajectory(
        &self,
        client: &TrajectoryClient,
        what: &str,
        trajectory: TrajectoryMsg,
        duration: f64,
    ) -> Result<(), RobotError> {
        let t = &self.config.timeouts;
        let goal = FollowJointTrajectoryGoal {
            trajectory,
            ..Default::default()
        };
        let Finished { status, result } = call_action(
            &self.node,
            client,
            what,
            goal,
            t.discovery,
            t.response,
            self.deadline(duration + self.config.motion.start_delay + t.motion_margin),
        )
        .await?;
        trajectory_outcome(what, status, &result)
    }

    fn trajectory_msg(
        &self,
        names: Vec<String>,
        points: Vec<JointTrajectoryPoint>,
        start: f64,
    ) -> TrajectoryMsg {
        TrajectoryMsg {
            header: Header::new(
                if start > 0.0 {
                    self.clock.stamp_of(start)
                } else {
                    0.0
                },
                "",
            ),
            joint_names: names,
            points,
        }
    }

    /// The hand's current motor angle.
    fn hand_position(&self) -> Result<f64, RobotError> {
        let js = self.joint_states.fresh(self.config.max_age.joint_states)?;
        let hand = &self.config.joints.hand;
        js.name
            .iter()
            .position(|n| n == hand)
            .and_then(|i| js.position.get(i).copied())
            .ok_or_else(|| RobotError::UnknownJoint(hand.clone()))
    }
}

/// Maps a FollowJointTrajectory outcome: success, a lost grasp (path tolerance violated with
/// a `grasp lost` reason), a preemption or cancellation, or a refusal.
fn trajectory_outcome(
    what: &str,
    status: GoalStatusEnum,
    result: &FollowJointTrajectoryResult,
) -> Result<(), RobotError> {
    let reason = if result.error_string.is_empty() {
        format!("error code {}", result.error_code)
    } else {
        result.error_string.clone()
    };
    match (status, result.error_code) {
        (GoalStatusEnum::Succeeded, FollowJointTrajectoryResult::SUCCESSFUL) => Ok(()),
        (GoalStatusEnum::Canceled, _) => Err(RobotError::rejected(what, "preempted or cancelled")),
        (_, FollowJointTrajectoryResult::PATH_TOLERANCE_VIOLATED)
            if reason.starts_with("grasp lost") =>
        {
            Err(RobotError::GraspLost(
                reason.trim_start_matches("grasp lost: ").to_owned(),
            ))
        }
        (_, FollowJointTrajectoryResult::INVALID_JOINTS) => Err(RobotError::rejected(what, reason)),
        _ => Err(RobotError::rejected(what, reason)),
    }
}

fn trajectory_client(
    node: &mut Node,
    mapping: ServiceMapping,
    name: &str,
    action_type: &ActionTypeName,
) -> Result<TrajectoryClient, Ros2Error> {
    node.create_action_client(mapping, &ros_name(name)?, action_type, qos::action_client())
        .map_err(create_err(name))
}

/// Subscribes to `topic` and hands every message to `on_message` from a spawned task.
fn subscribe<M, F>(
    node: &mut Node,
    topic: &str,
    qos: ros2_client::QosProfile,
    mut on_message: F,
) -> Result<(), Ros2Error>
where
    M: RosType + ros2_client::Message + Send + Sync + 'static,
    F: FnMut(M) + Send + 'static,
{
    let t = node
        .create_topic(&ros_name(topic)?, M::type_name(), &qos)
        .map_err(create_err(topic))?;
    let sub = node
        .create_subscription::<M>(&t, Some(qos))
        .map_err(create_err(topic))?;
    tokio::spawn(async move {
        loop {
            if let Ok((m, _info)) = sub.async_take().await {
                on_message(m);
            }
        }
    });
    Ok(())
}

/// Decodes a cloud into a camera frame: points from the cloud, colours from its rgb field or
/// the latest image of the same size, intrinsics from CameraInfo, pose from TF.
fn camera_frame(
    m: &PointCloud2,
    stamp: f64,
    tf: &TfBuffer,
    tf_age: f64,
    info: &Latest<CameraIntrinsics>,
    image: &Latest<Arc<Image>>,
) -> Result<Arc<CameraFrame>, RobotError> {
    let unavailable = |reason: String| RobotError::SensorUnavailable {
        sensor: "head camera".into(),
        reason,
    };
    let decoded = decode_cloud(m).map_err(|e| unavailable(format!("PointCloud2: {e}")))?;
    let frame_id = m.header.frame_id.trim_start_matches('/').to_owned();
    let camera_pose = tf.lookup(&frame_id, frames::ODOM, tf_age)?;
    let intrinsics = info
        .any()
        .filter(|k| k.width == decoded.width && k.height == decoded.height)
        .ok_or_else(|| unavailable("no CameraInfo of the cloud's size".into()))?;
    let n = decoded.points.len();
    let colours = decoded
        .colours
        .or_else(|| {
            image
                .any()
                .and_then(|i| colours_from_image(&i, decoded.width, decoded.height))
        })
        .unwrap_or_else(|| vec![[128; 3]; n]);
    let cloud = OrganizedCloud::new(
        decoded.width as usize,
        decoded.height as usize,
        decoded.points,
        Some(colours),
        camera_pose,
    )
    .and_then(|c| c.with_intrinsics(intrinsics))
    .map_err(|e| unavailable(format!("PointCloud2: {e}")))?;
    Ok(Arc::new(CameraFrame {
        stamp,
        frame_id,
        cloud,
    }))
}

fn point(positions: Vec<f64>, time_from_start: f64) -> JointTrajectoryPoint {
    JointTrajectoryPoint {
        positions,
        time_from_start: DurationMsg::from_seconds(time_from_start),
        ..Default::default()
    }
}

fn planar(pose: &Isometry3<f64>) -> [f64; 3] {
    [
        pose.translation.x,
        pose.translation.y,
        pose.rotation.euler_angles().2,
    ]
}

impl Clock for Ros2Backend {
    fn now(&self) -> f64 {
        self.clock.now()
    }

    fn sleep(&self, seconds: f64) -> RobotFuture<'_, ()> {
        self.clock.sleep(seconds).boxed()
    }
}

impl Base for Ros2Backend {
    fn pose(&self) -> RobotFuture<'_, Isometry3<f64>> {
        let r = self
            .odometry
            .fresh(self.config.max_age.odometry)
            .map(|b| b.pose);
        async move { r }.boxed()
    }

    fn move_to(&self, goal: Isometry3<f64>) -> RobotFuture<'_, ()> {
        async move {
            let [x, y, yaw] = planar(&goal);
            if ![x, y, yaw].iter().all(|v| v.is_finite()) {
                return Err(RobotError::rejected("base goal", "not finite"));
            }
            let now = planar(&self.odometry.fresh(self.config.max_age.odometry)?.pose);
            let m = &self.config.motion;
            let distance = ((x - now[0]).powi(2) + (y - now[1]).powi(2)).sqrt();
            let turn = wrap_angle(yaw - now[2]).abs();
            let seconds = (distance / m.base_linear_speed)
                .max(turn / m.base_angular_speed)
                .max(0.5);
            let msg = self.trajectory_msg(
                self.config.joints.base.clone(),
                vec![point(
                    vec![x, y, now[2] + wrap_angle(yaw - now[2])],
                    seconds,
                )],
                0.0,
            );
            let (client, name) = self.client(Controller::Base);
            self.run_trajectory(client, name, msg, seconds).await
        }
        .boxed()
    }

    fn drive(&self, velocity: BaseVelocity, seconds: f64) -> RobotFuture<'_, ()> {
        async move {
            velocity.check_command(seconds)?;
            /// Publishes a zero twist when dropped (a halted drive stops the base).
            struct StopOnDrop<'a>(&'a Publisher<Twist>);
            impl Drop for StopOnDrop<'_> {
                fn drop(&mut self) {
                    let _ = self.0.publish(Twist::default());
                }
            }
            let twist = Twist {
                linear: Vector3Msg {
                    x: velocity.vx,
                    y: velocity.vy,
                    z: 0.0,
                },
                angular: Vector3Msg {
                    x: 0.0,
                    y: 0.0,
                    z: velocity.wz,
                },
            };
            let _stop = StopOnDrop(&self.cmd_vel);
            let end = self.clock.now() + seconds;
            let period = self.config.motion.cmd_vel_period;
            while self.clock.now() < end {
                self.cmd_vel
                    .publish(twist)
                    .map_err(|e| RobotError::Backend(format!("cmd_vel: {e:?}")))?;
                self.clock.sleep(period.min(end - self.clock.now())).await?;
            }
            Ok(())
        }
        .boxed()
    }

    fn stop(&self) -> RobotFuture<'_, ()> {
        let cancelled = self.base.cancel_all_goals();
        let published = self.cmd_vel.publish(Twist::default());
        async move {
            cancelled.map_err(|e| RobotError::Backend(format!("base goals: {e:?}")))?;
            published.map_err(|e| RobotError::Backend(format!("cmd_vel: {e:?}")))
        }
        .boxed()
    }
}

impl Arm for Ros2Backend {
    fn joint_state(&self) -> RobotFuture<'_, JointState> {
        let result = (|| {
            let js = self.joint_states.fresh(self.config.max_age.joint_states)?;
            let base = self.odometry.fresh(self.config.max_age.odometry)?;
            let mut state = JointState {
                stamp: self.clock.time_of_stamp(js.header.stamp.seconds()),
                names: js.name.clone(),
                positions: js.position.clone(),
                velocities: js.velocity.clone(),
            };
            state.velocities.resize(state.names.len(), 0.0);
            state.positions.resize(state.names.len(), f64::NAN);
            let planar = planar(&base.pose);
            for (i, name) in self.config.joints.base.iter().enumerate() {
                if !state.names.contains(name) {
                    state.names.push(name.clone());
                    state.positions.push(planar[i]);
                    state.velocities.push(base.velocity[i]);
                }
            }
            Ok(state)
        })();
        async move { result }.boxed()
    }

    fn follow_trajectory(&self, trajectory: JointTrajectory) -> RobotFuture<'_, ()> {
        async move {
            trajectory
                .validate()
                .map_err(|reason| RobotError::rejected("trajectory", reason))?;
            // Split the joints over the controllers, keeping each one's columns.
            let mut parts: Vec<(Controller, Vec<usize>)> = Vec::new();
            for (i, name) in trajectory.joint_names.iter().enumerate() {
                if *name == self.config.joints.hand {
                    return Err(RobotError::rejected(
                        "trajectory",
                        "the hand motor is driven by the gripper",
                    ));
                }
                let c = self
                    .controller_of(name)
                    .ok_or_else(|| RobotError::UnknownJoint(name.clone()))?;
                match parts.iter_mut().find(|(k, _)| *k == c) {
                    Some((_, cols)) => cols.push(i),
                    None => parts.push((c, vec![i])),
                }
            }
            let start = if parts.len() > 1 {
                self.clock.now() + self.config.motion.start_delay
            } else {
                0.0
            };
            let duration = trajectory.duration();
            let calls = parts.into_iter().map(|(c, cols)| {
                let names = cols
                    .iter()
                    .map(|&i| trajectory.joint_names[i].clone())
                    .collect();
                let points = trajectory
                    .points
                    .iter()
                    .map(|p: &TrajectoryPoint| {
                        point(
                            cols.iter().map(|&i| p.positions[i]).collect(),
                            p.time_from_start,
                        )
                    })
                    .collect();
                let msg = self.trajectory_msg(names, points, start);
                let (client, name) = self.client(c);
                self.run_trajectory(client, name, msg, duration)
            });
            // One failing part drops (and so cancels) the others.
            let result = try_join_all(calls).await.map(|_| ());
            if matches!(result, Err(RobotError::GraspLost(_))) {
                self.holding.store(false, Ordering::SeqCst);
            }
            result
        }
        .boxed()
    }

    fn stop(&self) -> RobotFuture<'_, ()> {
        for client in [&self.arm, &self.head, &self.base] {
            let _ = client.cancel_all_goals();
        }
        let _ = self.cmd_vel.publish(Twist::default());
        async { Ok(()) }.boxed()
    }

    fn set_compliance(&self, compliance: Option<Compliance>) -> RobotFuture<'_, ()> {
        async move {
            let request = match compliance {
                Some(c) => {
                    c.validate()
                        .map_err(|reason| RobotError::rejected("compliance", reason))?;
                    SetComplianceRequest {
                        enabled: true,
                        linear: [c.linear.x, c.linear.y, c.linear.z],
                        angular: [c.angular.x, c.angular.y, c.angular.z],
                    }
                }
                None => SetComplianceRequest::default(),
            };
            let t = &self.config.timeouts;
            let name = &self.config.services.compliance;
            super::discovery::wait_for_service(
                &self.node,
                &self.compliance,
                std::time::Duration::from_secs_f64(t.discovery),
            )
            .await
            .map_err(|_| RobotError::Timeout {
                what: format!("discovering {name}"),
                seconds: t.discovery,
            })?;
            let response = tokio::time::timeout(
                std::time::Duration::from_secs_f64(t.response),
                super::requests::call_service(&self.compliance, request),
            )
            .await
            .map_err(|_| RobotError::Timeout {
                what: name.clone(),
                seconds: t.response,
            })?
            .map_err(|e| RobotError::Backend(format!("{name}: {e}")))?;
            if response.accepted {
                Ok(())
            } else {
                Err(RobotError::rejected("compliance", response.message))
            }
        }
        .boxed()
    }
}

impl Gripper for Ros2Backend {
    fn open(&self) -> RobotFuture<'_, ()> {
        async move {
            let g = &self.config.gripper;
            self.holding.store(false, Ordering::SeqCst);
            let msg = self.trajectory_msg(
                vec![self.config.joints.hand.clone()],
                vec![point(vec![g.open_position], g.open_seconds)],
                0.0,
            );
            self.run_trajectory(
                &self.gripper,
                &self.config.actions.gripper,
                msg,
                g.open_seconds,
            )
            .await
        }
        .boxed()
    }

    fn grasp(&self, force: f64) -> RobotFuture<'_, bool> {
        async move {
            if !(force.is_finite() && force > 0.0) {
                return Err(RobotError::rejected("grasp", "force must be positive"));
            }
            self.holding.store(false, Ordering::SeqCst);
            let t = &self.config.timeouts;
            let what = self.config.actions.grasp.as_str();
            let goal = GripperApplyEffortGoal {
                effort: force * self.config.gripper.effort_per_newton,
                do_control_stop: false,
            };
            let Finished { status, result } = call_action(
                &self.node,
                &self.grasp,
                what,
                goal,
                t.discovery,
                t.response,
                self.deadline(t.gripper),
            )
            .await?;
            match status {
                GoalStatusEnum::Succeeded => {
                    self.holding.store(result.stalled, Ordering::SeqCst);
                    Ok(result.stalled)
                }
                other => Err(RobotError::rejected(what, format!("ended {other:?}"))),
            }
        }
        .boxed()
    }

    /// Holding is the grasp's stalled result, kept until the fingers close on nothing: a
    /// handle can slip out between motions, or at the end of one, without any controller
    /// reporting it, and only the hand's own joint then tells.
    fn state(&self) -> RobotFuture<'_, GripperState> {
        let result = self.hand_position().map(|q| {
            if self.config.gripper.empty_at(q) {
                self.holding.store(false, Ordering::SeqCst);
            }
            GripperState {
                width: self.config.gripper.width_at(q),
                holding: self.holding.load(Ordering::SeqCst),
            }
        });
        async move { result }.boxed()
    }
}

impl ForceTorqueSensor for Ros2Backend {
    fn wrench(&self) -> RobotFuture<'_, Wrench> {
        let result = (|| {
            let m = self.wrench.fresh(self.config.max_age.wrist_wrench)?;
            let force: Vector3<f64> = m.wrench.force.into();
            let torque: Vector3<f64> = m.wrench.torque.into();
            let frame = m.header.frame_id.trim_start_matches('/');
            if frame.is_empty() || frame == frames::WRIST_FT_SENSOR {
                return Ok(Wrench { force, torque });
            }
            // Re-express in the sensor frame: f' = R f, τ' = R τ + p × f'.
            let t = self
                .tf
                .lookup(frame, frames::WRIST_FT_SENSOR, self.config.max_age.tf)?;
            let f = t.rotation * force;
            Ok(Wrench {
                force: f,
                torque: t.rotation * torque + t.translation.vector.cross(&f),
            })
        })();
        async move { result }.boxed()
    }
}

impl Camera for Ros2Backend {
    fn intrinsics(&self) -> CameraIntrinsics {
        self.camera_info
            .any()
            .unwrap_or_else(CameraIntrinsics::hsr_head)
    }

    fn capture(&self) -> RobotFuture<'_, CameraFrame> {
        async move {
            let requested = self.clock.now();
            let entry = self
                .cloud
                .wait_for(self.config.timeouts.capture, |e| e.stamp >= requested)
                .await
                .map_err(|e| match self.cloud.any() {
                    Some(CloudEntry {
                        frame: Err(why), ..
                    }) => why,
                    _ => e,
                })?;
            entry.frame.map(|f| (*f).clone())
        }
        .boxed()
    }

    fn point_head(&self, pan: f64, tilt: f64) -> RobotFuture<'_, ()> {
        async move {
            if !(pan.is_finite() && tilt.is_finite()) {
                return Err(RobotError::rejected("head", "not finite"));
            }
            let names = self.config.joints.head.clone();
            let js = self.joint_states.fresh(self.config.max_age.joint_states)?;
            let current: Vec<f64> = names
                .iter()
                .map(|n| {
                    js.name
                        .iter()
                        .position(|m| m == n)
                        .and_then(|i| js.position.get(i).copied())
                        .unwrap_or(0.0)
                })
                .collect();
            let travel = current
                .iter()
                .zip([pan, tilt])
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            let seconds = (travel / self.config.motion.head_speed).max(0.2);
            let msg = self.trajectory_msg(names, vec![point(vec![pan, tilt], seconds)], 0.0);
            let (client, name) = self.client(Controller::Head);
            self.run_trajectory(client, name, msg, seconds).await
        }
        .boxed()
    }
}

impl FrameLookup for Ros2Backend {
    fn pose_of(&self, frame: &str, reference: &str) -> Result<Isometry3<f64>, RobotError> {
        self.tf.lookup(frame, reference, self.config.max_age.tf)
    }
}

/// A planar isometry (for conversions in tests and the simulator node).
pub fn planar_isometry(x: f64, y: f64, yaw: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(x, y, 0.0),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trajectory_results_map_onto_robot_errors() {
        let r = |code, s: &str| FollowJointTrajectoryResult {
            error_code: code,
            error_string: s.into(),
        };
        assert!(trajectory_outcome("arm", GoalStatusEnum::Succeeded, &r(0, "")).is_ok());
        assert_eq!(
            trajectory_outcome(
                "arm",
                GoalStatusEnum::Aborted,
                &r(-4, "grasp lost: slipped")
            ),
            Err(RobotError::GraspLost("slipped".into()))
        );
        assert!(matches!(
            trajectory_outcome("arm", GoalStatusEnum::Aborted, &r(-2, "no joint x")),
            Err(RobotError::Rejected { reason, .. }) if reason == "no joint x"
        ));
        assert!(matches!(
            trajectory_outcome("arm", GoalStatusEnum::Canceled, &r(0, "")),
            Err(RobotError::Rejected { .. })
        ));
    }

    #[test]
    fn camera_info_and_image_conversions() {
        let mut info = CameraInfo {
            width: 4,
            height: 2,
            k: [500.0, 0.0, 2.0, 0.0, 501.0, 1.0, 0.0, 0.0, 1.0],
            ..Default::default()
        };
        let k = intrinsics_from_camera_info(&info).unwrap();
        assert_eq!((k.fx, k.fy, k.cx, k.cy), (500.0, 501.0, 2.0, 1.0));
        info.k[0] = 0.0;
        assert!(intrinsics_from_camera_info(&info).is_none());
        let image = Image {
            width: 2,
            height: 1,
            encoding: "bgr8".into(),
            step: 6,
            data: vec![1, 2, 3, 4, 5, 6],
            ..Default::default()
        };
        assert_eq!(
            colours_from_image(&image, 2, 1).unwrap(),
            vec![[3, 2, 1], [6, 5, 4]]
        );
        assert!(colours_from_image(&image, 3, 1).is_none());
    }
}
