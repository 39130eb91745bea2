//! Shared helpers of the simulator tests: worlds, whole-body IK moves, grasp poses.
#![allow(dead_code)]

use jamb::backends::sim::robot_model::SimRobotModel;
use jamb::backends::sim::{DoorTruth, SimBackend, WorldSpec};
use jamb::robot::hsr;
use jamb::robot::ik::{IkSolver, PoseTarget};
use jamb::robot::interface::{JointTrajectory, Robot, RobotError, TrajectoryPoint};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

/// A world that is the test's own YAML.
pub fn sim(yaml: &str) -> SimBackend {
    SimBackend::new(WorldSpec::from_yaml(yaml, "test world").expect("valid test world"))
        .expect("simulator builds")
}

/// A room with one unlatched (or latched, when `latch` is set) lever door 1.25 m ahead.
/// Random slips are off (`slip_rate_per_metre: 0.0`) so tests see only the force model.
pub fn lever_door_world(latch: Option<&str>, seed: u64) -> String {
    let latch = latch
        .map(|l| format!("    latch: {l}\n"))
        .unwrap_or_default();
    format!(
        "name: lever\nseed: {seed}\nroom: {{ min: [-1.5, -2.0], max: [2.5, 2.0], height: 2.5 }}\n\
         gripper: {{ slip_rate_per_metre: 0.0 }}\n\
         robot:\n  joints: {{ wrist_flex_joint: -1.57 }}\n\
         doors:\n  - name: door\n    kind: revolute\n    pose: {{ xyz: [1.25, 0.0, 1.0], yaw_deg: 180 }}\n\
         \x20   panel: {{ width: 0.9, height: 2.0, thickness: 0.04 }}\n    hinge: right\n    opens: pull\n\
         \x20   limit_deg: 100\n\
         \x20   handle: {{ type: lever, orientation: horizontal, position: [-0.37, -0.05], length: 0.12 }}\n\
         {latch}    friction: 0.8\n    spring: 0.5\n"
    )
}

/// Whole-body IK from `odom` to the palm, the base moving only when the arm cannot reach.
pub struct HandMover {
    pub solver: IkSolver,
}

impl HandMover {
    pub fn new() -> Self {
        let model = SimRobotModel::hsr().unwrap().model;
        HandMover {
            solver: hsr::whole_body_ik(&model).unwrap(),
        }
    }

    /// The chain configuration reaching `target`, seeded with the robot's current joints.
    pub async fn solve(&mut self, robot: &Robot, target: &Isometry3<f64>) -> Vec<f64> {
        let state = robot.arm.joint_state().await.unwrap();
        let names = self.solver.chain().names.clone();
        let seed: Vec<f64> = names.iter().map(|n| state.position(n).unwrap()).collect();
        self.solver
            .solve(&PoseTarget { target: *target }, Some(&seed))
            .expect("IK reaches the target")
            .q
    }

    /// A trajectory through the given chain configurations, `dt` seconds apart.
    pub fn trajectory(&self, configurations: &[Vec<f64>], dt: f64) -> JointTrajectory {
        JointTrajectory {
            joint_names: self.solver.chain().names.clone(),
            points: configurations
                .iter()
                .enumerate()
                .map(|(i, q)| TrajectoryPoint {
                    positions: q.clone(),
                    time_from_start: dt * (i + 1) as f64,
                })
                .collect(),
        }
    }

    /// Moves the palm to `target` in `seconds`.
    pub async fn move_hand(
        &mut self,
        robot: &Robot,
        target: &Isometry3<f64>,
        seconds: f64,
    ) -> Result<(), RobotError> {
        let q = self.solve(robot, target).await;
        robot
            .arm
            .follow_trajectory(self.trajectory(&[q], seconds))
            .await
    }
}

/// The palm pose that grasps a door's grip centre: palm z against the outward normal, the
/// centre `grasp_depth` ahead of the palm, palm x up.
pub fn grasp_pose(door: &DoorTruth, grasp_depth: f64) -> Isometry3<f64> {
    let z = -door.front_plane.normal.into_inner();
    let x = Vector3::z();
    let y = z.cross(&x);
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(
        Matrix3::from_columns(&[x, y, z]),
    ));
    let position = door.grip_centre.coords - z * grasp_depth;
    Isometry3::from_parts(Translation3::from(position), rotation)
}

/// The same pose moved back along the palm's z axis by `distance`.
pub fn backed_off(pose: &Isometry3<f64>, distance: f64) -> Isometry3<f64> {
    pose * Translation3::new(0.0, 0.0, -distance)
}

/// The greedy opening planner on the HSR's whole-body chain from `odom` to the palm, the
/// base joints secondary, as the skills build it.
pub fn hsr_stepping_planner() -> jamb::manipulation::SteppingPlanner {
    use jamb::robot::interface::frames;
    let model = SimRobotModel::hsr().unwrap().model;
    let chain = jamb::robot::KinematicChain::new(&model, frames::ODOM, frames::HAND_PALM).unwrap();
    stepping_planner_on(chain)
}

/// The greedy opening planner on `chain`, its HSR base joints secondary.
pub fn stepping_planner_on(
    chain: jamb::robot::KinematicChain,
) -> jamb::manipulation::SteppingPlanner {
    use jamb::manipulation::{ProjectionOptions, Projector, SteppingParams, SteppingPlanner};
    let base = hsr::BASE_JOINTS
        .iter()
        .map(|n| chain.variable_index(n).unwrap())
        .collect();
    let projector = Projector::new(chain, ProjectionOptions::default()).unwrap();
    SteppingPlanner::new(
        projector,
        SteppingParams {
            base_joints: base,
            ..SteppingParams::default()
        },
    )
    .unwrap()
}

/// Moves the hand in front of `door`'s handle, onto it, and closes the gripper with 30 N;
/// the grasp pose.
pub async fn grasp_door_handle(
    sim: &SimBackend,
    robot: &Robot,
    mover: &mut HandMover,
    door: &str,
) -> Isometry3<f64> {
    let d = sim.ground_truth().door(door).unwrap();
    let target = grasp_pose(&d, 0.05);
    mover
        .move_hand(robot, &backed_off(&target, 0.12), 3.0)
        .await
        .unwrap();
    mover.move_hand(robot, &target, 2.0).await.unwrap();
    assert!(robot.gripper.grasp(30.0).await.unwrap());
    target
}

/// An executive with the shipped detector on a fresh simulator of `world` (a world file's
/// text), its semantic map in an empty scratch directory named after `name`; the simulator
/// beside it, for its truth only.
pub fn world_executive(world: &str, name: &str) -> (jamb::mission::Executive, SimBackend) {
    let data = std::env::temp_dir().join(format!("jamb-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&data);
    std::fs::create_dir_all(&data).unwrap();
    executive_in(world, &data)
}

/// An executive with the shipped detector on a fresh simulator of `world`, its semantic map
/// in `data` as earlier runs left it (a robot coming back to a door it knows).
pub fn executive_in(world: &str, data: &std::path::Path) -> (jamb::mission::Executive, SimBackend) {
    let data = data.to_path_buf();
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut config = jamb::mission::MissionConfig::defaults_in(root);
    config.data_dir = Some(data);
    let detector = std::sync::Arc::new(jamb::mission::executive::load_detector(&config).unwrap());
    let sim = sim(world);
    let exec = jamb::mission::Executive::with_robot(config, sim.robot(), detector).unwrap();
    (exec, sim)
}

/// A tree that keeps the arm and head moving until cancelled (a mission that is running
/// whenever a front-end test looks).
pub const KEEP_MOVING: &str = "
main: KeepMoving
trees:
  KeepMoving:
    ports:
      cycles: { type: int, default: 100000 }
    root:
      Repeat:
        num_cycles: \"{cycles}\"
        child:
          ForceSuccess:
            Sequence:
              - LookAt: { pan_rad: 0.6 }
              - Retreat: { distance_m: 0.1 }
              - LookAt: { pan_rad: -0.6 }
";

/// The executive front-end tests serve: a fresh default home with the geometric detector,
/// the project's trees and a directory under `dir` holding `keep_moving`, the semantic map in
/// `dir/data`; and the simulator behind it (for truth only).
pub fn front_end_executive(
    dir: &std::path::Path,
) -> (std::sync::Arc<jamb::mission::Executive>, SimBackend) {
    use jamb::mission::{DetectorChoice, Executive, MissionConfig};
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let extra = dir.join("trees");
    std::fs::create_dir_all(&extra).unwrap();
    std::fs::write(extra.join("keep_moving.yaml"), KEEP_MOVING).unwrap();
    let mut config = MissionConfig::defaults_in(root);
    config.detector = DetectorChoice::Geometric;
    config.data_dir = Some(dir.join("data"));
    config.trees.push(extra);
    let detector = std::sync::Arc::new(jamb::skills::DoorDetector::Geometric(
        jamb::perception::geometric_detector::GeometricDetectorParams::default(),
    ));
    let sim = SimBackend::default_home().unwrap();
    let exec = Executive::with_robot(config, sim.robot(), detector).unwrap();
    (std::sync::Arc::new(exec), sim)
}
