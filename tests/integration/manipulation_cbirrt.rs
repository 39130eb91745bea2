//! CBiRRT on the HSR with its base held: the hand reaches under a shelf board, where the
//! straight joint-space motion from the folded arm sweeps through the board; the path found
//! is collision-free when re-checked densely. Unreachable goals and bad input are typed
//! errors, a seed reproduces a plan, a path constraint holds at every waypoint, and the
//! stepping planner rejects a step into an obstacle.

use jamb::manipulation::{
    drawer_regions, waypoint_regions, Cbirrt, CbirrtError, CbirrtParams, ChainCollisionChecker,
    CollisionCheckParams, CollisionWorld, ManipulationError, ProjectionOptions, Projector,
    SteppingError, SteppingPlanner, Tsr,
};
use jamb::robot::ik::PoseTarget;
use jamb::robot::interface::frames;
use jamb::robot::{hsr, KinematicChain, RobotModel};
use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3, Vector6};
use std::f64::consts::PI;

const HSR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/urdf/hsrb.urdf");

/// The palm's approach axis (z) pointing +x, ahead of the robot.
fn palm_forward() -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(
        &[Vector3::z(), -Vector3::y(), Vector3::x()],
    )))
}

/// Hand positions within ±1 cm of `target`, the palm facing ahead, free to roll about it.
fn hand_region(target: Vector3<f64>) -> Tsr {
    Tsr::new(
        Isometry3::from_parts(Translation3::from(target), palm_forward()),
        Isometry3::identity(),
        [
            [-0.01, 0.01],
            [-0.01, 0.01],
            [-0.01, 0.01],
            [0.0, 0.0],
            [0.0, 0.0],
            [-PI, PI],
        ],
    )
    .unwrap()
}

struct Scene {
    model: RobotModel,
    chain: KinematicChain,
    q_rest: Vec<f64>,
    q_start: Vec<f64>,
}

impl Scene {
    /// The HSR with the arm folded, planning over its whole-body chain.
    fn new() -> Self {
        let model = RobotModel::from_urdf_file(HSR).unwrap();
        let chain = KinematicChain::new(&model, frames::ODOM, frames::HAND_PALM).unwrap();
        let q_rest = hsr::folded_configuration(&model).unwrap();
        let mut q_start = vec![0.0; chain.dof()];
        chain.extract(&q_rest, &mut q_start).unwrap();
        Self {
            model,
            chain,
            q_rest,
            q_start,
        }
    }

    fn checker(&self, world: CollisionWorld) -> ChainCollisionChecker {
        ChainCollisionChecker::new(
            &self.model,
            hsr::collision_model(&self.model).unwrap(),
            self.chain.clone(),
            &self.q_rest,
            world,
            CollisionCheckParams::default(),
        )
        .unwrap()
    }

    /// A planner over the chain with the base pinned at the start.
    fn planner(&self, seed: u64, max_iterations: usize) -> Cbirrt {
        let mut bounds: Vec<[f64; 2]> = (0..self.chain.dof())
            .map(|j| [self.chain.lower[j], self.chain.upper[j]])
            .collect();
        for name in hsr::BASE_JOINTS {
            let j = self.chain.variable_index(name).unwrap();
            bounds[j] = [self.q_start[j], self.q_start[j]];
        }
        let projector = Projector::new(self.chain.clone(), ProjectionOptions::default()).unwrap();
        Cbirrt::new(
            projector,
            CbirrtParams {
                seed,
                max_iterations,
                sampling_bounds: bounds,
                ..CbirrtParams::default()
            },
        )
        .unwrap()
    }
}

/// A 60 × 100 × 3 cm shelf board from 0.45 m ahead of the robot, 0.65 m high.
fn shelf() -> CollisionWorld {
    let mut world = CollisionWorld::new();
    world
        .add_box(
            "shelf_board",
            Isometry3::translation(0.75, 0.0, 0.65),
            Vector3::new(0.6, 1.0, 0.03),
        )
        .unwrap();
    world
}

/// Under the board, in front of the shoulder.
fn under_the_shelf() -> Tsr {
    hand_region(Vector3::new(0.6, 0.08, 0.45))
}

fn largest_step(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

#[test]
fn cbirrt_reaches_under_a_shelf_on_a_collision_free_path() {
    let scene = Scene::new();
    let mut checker = scene.checker(shelf());
    let goal = under_the_shelf();
    let mut planner = scene.planner(0, 2000);
    let plan = planner
        .plan(&scene.q_start, &goal, None, &mut checker.validity())
        .unwrap();
    let stats = &plan.stats;
    eprintln!("{stats:?}");
    let path = &plan.path;
    assert_eq!(path[0], scene.q_start);
    let end = scene.chain.forward(path.last().unwrap()).unwrap();
    assert!(goal.distance(&end) < 1e-5, "{}", goal.distance(&end));
    let bound = planner.params().extend.max_joint_step;
    for w in path.windows(2) {
        assert!(largest_step(&w[0], &w[1]) <= bound + 1e-9);
        assert!(scene.chain.within_limits(&w[1], 1e-9));
    }
    // Re-checked independently, four times finer than the planner's resolution.
    let mut fine = ChainCollisionChecker::new(
        &scene.model,
        hsr::collision_model(&scene.model).unwrap(),
        scene.chain.clone(),
        &scene.q_rest,
        shelf(),
        CollisionCheckParams {
            resolution: 0.0125,
            ..CollisionCheckParams::default()
        },
    )
    .unwrap();
    for w in path.windows(2) {
        assert!(fine.segment_is_free(&w[0], &w[1]));
    }
    // The problem needs planning: the straight motion to the same goal hits the board.
    assert!(!fine.segment_is_free(&scene.q_start, path.last().unwrap()));
    let q_end = path.last().unwrap();
    for name in hsr::BASE_JOINTS {
        let j = scene.chain.variable_index(name).unwrap();
        assert_eq!(q_end[j], scene.q_start[j], "the base stays");
    }
    assert!(stats.smoothed_length <= stats.raw_length);
    assert!(stats.goal_configurations >= 1 && stats.iterations <= 2000);
    assert!(stats.start_tree_nodes + stats.goal_tree_nodes >= stats.raw_waypoints);
}

#[test]
fn cbirrt_is_deterministic_given_a_seed() {
    let scene = Scene::new();
    let goal = under_the_shelf();
    let run = |seed| {
        let mut checker = scene.checker(shelf());
        let plan =
            scene
                .planner(seed, 2000)
                .plan(&scene.q_start, &goal, None, &mut checker.validity());
        plan.unwrap()
    };
    let (a, b) = (run(3), run(3));
    assert_eq!(a.path, b.path);
    assert_eq!(a.stats.iterations, b.stats.iterations);
    assert_eq!(a.stats.validity_checks, b.stats.validity_checks);
    assert_eq!(a.stats.start_tree_nodes, b.stats.start_tree_nodes);
    let c = run(4);
    assert_ne!(a.path, c.path, "another seed explores differently");
}

#[test]
fn cbirrt_fails_cleanly_for_unreachable_goals() {
    let scene = Scene::new();
    let mut checker = scene.checker(shelf());
    // Far above the robot's reach.
    let high = hand_region(Vector3::new(0.5, 0.0, 2.5));
    let err = scene
        .planner(0, 50)
        .plan(&scene.q_start, &high, None, &mut checker.validity())
        .unwrap_err();
    match err {
        CbirrtError::GoalUnreachable { stats } => {
            assert_eq!(stats.iterations, 50);
            assert_eq!(stats.goal_attempts, 50);
            assert_eq!(stats.goal_configurations, 0);
        }
        other => panic!("{other}"),
    }
    // Inside the shelf board: reachable poses, all in collision.
    let inside = hand_region(Vector3::new(0.55, 0.08, 0.65));
    let err = scene
        .planner(0, 50)
        .plan(&scene.q_start, &inside, None, &mut checker.validity())
        .unwrap_err();
    assert!(matches!(err, CbirrtError::GoalUnreachable { .. }), "{err}");
    // No time at all.
    let projector = Projector::new(scene.chain.clone(), ProjectionOptions::default()).unwrap();
    let mut params = scene.planner(0, 2000).params().clone();
    params.max_time = Some(std::time::Duration::ZERO);
    let err = Cbirrt::new(projector, params)
        .unwrap()
        .plan(
            &scene.q_start,
            &under_the_shelf(),
            None,
            &mut checker.validity(),
        )
        .unwrap_err();
    match err {
        CbirrtError::GoalUnreachable { stats } => assert_eq!(stats.iterations, 0),
        other => panic!("{other}"),
    }
    // A budget too small to connect the trees.
    let err = scene
        .planner(0, 20)
        .plan(
            &scene.q_start,
            &under_the_shelf(),
            None,
            &mut checker.validity(),
        )
        .unwrap_err();
    match err {
        CbirrtError::NoPath { stats } => {
            assert_eq!(stats.iterations, 20);
            assert!(stats.goal_configurations > 0);
        }
        other => panic!("{other}"),
    }
}

#[test]
fn cbirrt_rejects_bad_input_with_typed_errors() {
    let scene = Scene::new();
    let mut checker = scene.checker(shelf());
    let goal = under_the_shelf();
    let mut planner = scene.planner(0, 10);
    let mut nan = scene.q_start.clone();
    nan[4] = f64::NAN;
    assert!(matches!(
        planner.plan(&nan, &goal, None, &mut checker.validity()),
        Err(CbirrtError::Input(ManipulationError::Model(_)))
    ));
    let mut beyond = scene.q_start.clone();
    beyond[3] = 2.0; // arm lift above its 0.69 m limit
    assert!(matches!(
        planner.plan(&beyond, &goal, None, &mut checker.validity()),
        Err(CbirrtError::Input(ManipulationError::BadParameter(_)))
    ));
    assert!(matches!(
        planner.plan(&scene.q_start[..5], &goal, None, &mut checker.validity()),
        Err(CbirrtError::Input(_))
    ));
    // The folded arm inside a box.
    let mut boxed = CollisionWorld::new();
    boxed
        .add_box(
            "crate",
            Isometry3::translation(0.0, 0.0, 0.5),
            Vector3::repeat(1.0),
        )
        .unwrap();
    let mut inside = scene.checker(boxed);
    assert_eq!(
        planner.plan(&scene.q_start, &goal, None, &mut inside.validity()),
        Err(CbirrtError::StartInCollision)
    );
    let projector = Projector::new(scene.chain.clone(), ProjectionOptions::default()).unwrap();
    let few_bounds = CbirrtParams {
        sampling_bounds: vec![[0.0, 1.0]; 3],
        ..CbirrtParams::default()
    };
    assert!(Cbirrt::new(projector.clone(), few_bounds).is_err());
    let mut inverted = CbirrtParams {
        sampling_bounds: vec![[0.0, 1.0]; scene.chain.dof()],
        ..CbirrtParams::default()
    };
    inverted.sampling_bounds[2] = [1.0, 0.0];
    assert!(matches!(
        Cbirrt::new(projector.clone(), inverted),
        Err(ManipulationError::BadBounds(_))
    ));
    let mut zero_step = CbirrtParams::default();
    zero_step.extend.step_size = 0.0;
    assert!(Cbirrt::new(projector, zero_step).is_err());
    assert!(CollisionWorld::new()
        .add_box("flat", Isometry3::identity(), Vector3::new(1.0, 0.0, 1.0))
        .is_err());
}

/// A board 0.9 m high from 0.45 m ahead.
fn high_board() -> CollisionWorld {
    let mut world = CollisionWorld::new();
    world
        .add_box(
            "high_board",
            Isometry3::translation(0.75, 0.0, 0.9),
            Vector3::new(0.6, 1.0, 0.03),
        )
        .unwrap();
    world
}

#[test]
fn cbirrt_keeps_the_path_constraint_around_an_obstacle() {
    let scene = Scene::new();
    let mut checker = scene.checker(high_board());
    // Palm facing ahead (rolling about the approach axis allowed) anywhere in a box, as when
    // carrying a tray: from under the board to above it, the hand must back out first.
    let upright = Tsr::new(
        Isometry3::from_parts(Translation3::new(0.5, 0.08, 0.7), palm_forward()),
        Isometry3::identity(),
        [
            [-0.5, 0.5],
            [-0.5, 0.5],
            [-0.5, 0.5],
            [0.0, 0.0],
            [0.0, 0.0],
            [-PI, PI],
        ],
    )
    .unwrap();
    let mut planner = scene.planner(0, 2000);
    let mut q_start = scene.q_start.clone();
    let mut projector = planner.projector().clone();
    let mut weights = vec![1.0; scene.chain.dof()];
    for name in hsr::BASE_JOINTS {
        weights[scene.chain.variable_index(name).unwrap()] = 0.0;
    }
    projector.set_joint_weights(&weights).unwrap();
    let under = hand_region(Vector3::new(0.6, 0.08, 0.7));
    assert!(projector.project(&under, &mut q_start).unwrap().converged);
    assert!(checker.is_free(&q_start));
    let goal = hand_region(Vector3::new(0.5, 0.08, 1.1));
    let plan = planner
        .plan(&q_start, &goal, Some(&upright), &mut checker.validity())
        .unwrap();
    eprintln!("{:?}", plan.stats);
    let tolerance = planner.projector().options().tolerance;
    for q in &plan.path {
        let pose = scene.chain.forward(q).unwrap();
        assert!(
            upright.distance(&pose) <= tolerance,
            "{}",
            upright.distance(&pose)
        );
    }
    let end = scene.chain.forward(plan.path.last().unwrap()).unwrap();
    assert!(goal.distance(&end) <= tolerance);
    let bound = planner.params().extend.max_joint_step;
    let mut fine = scene.checker(high_board());
    for w in plan.path.windows(2) {
        assert!(largest_step(&w[0], &w[1]) <= bound + 1e-9);
        assert!(fine.segment_is_free(&w[0], &w[1]));
    }
    // Rising straight up under the constraint runs into the board.
    let mut straight = Vec::new();
    let mut q = q_start.clone();
    let lift = scene.chain.variable_index("arm_lift_joint").unwrap();
    while q[lift] < q_start[lift] + 0.4 {
        q[lift] += 0.01;
        straight.push(q.clone());
    }
    assert!(straight.iter().any(|q| !fine.is_free(q)));
    // A start off the constraint is refused.
    assert!(matches!(
        planner.plan(
            &scene.q_start,
            &goal,
            Some(&upright),
            &mut checker.validity()
        ),
        Err(CbirrtError::StartOffConstraint { .. })
    ));
}

/// The palm on a handle ahead, the drawer pulled 0.3 m back in 10 waypoints.
fn drawer_problem(scene: &Scene) -> (Vec<f64>, Vec<Tsr>) {
    let mut ik = hsr::whole_body_ik(&scene.model).unwrap();
    let grasp = Isometry3::from_parts(Translation3::new(0.65, 0.05, 0.9), palm_forward());
    let q0 = ik.solve(&PoseTarget { target: grasp }, None).unwrap().q;
    let hand = scene.chain.forward(&q0).unwrap();
    let regions = drawer_regions(hand, Isometry3::identity(), 0.3).unwrap();
    let goal: [f64; 6] = regions.goal.bounds().map(|[lo, _]| lo);
    let waypoints = waypoint_regions(
        &regions.constraint,
        &Vector6::zeros(),
        &Vector6::from(goal),
        10,
    )
    .unwrap();
    (q0, waypoints)
}

fn stepping_planner(scene: &Scene) -> SteppingPlanner {
    crate::sim_support::stepping_planner_on(scene.chain.clone())
}

#[test]
fn stepping_rejects_a_step_into_an_obstacle() {
    let scene = Scene::new();
    let (q0, waypoints) = drawer_problem(&scene);
    // Free without obstacles, through both the closure and a held checker.
    let mut free = scene.checker(CollisionWorld::new());
    let path = stepping_planner(&scene)
        .plan(&q0, &waypoints, &mut free.validity())
        .unwrap();
    assert_eq!(path.len(), 10);
    let mut held = stepping_planner(&scene)
        .with_collision_checker(scene.checker(CollisionWorld::new()))
        .unwrap();
    assert_eq!(held.plan(&q0, &waypoints, &mut |_| true).unwrap(), path);

    // A wall behind the robot, which the base backs into as the pull goes on.
    let mut world = CollisionWorld::new();
    world
        .add_box(
            "wall",
            Isometry3::translation(-0.4, 0.0, 0.5),
            Vector3::new(0.3, 2.0, 1.0),
        )
        .unwrap();
    let mut blocked = scene.checker(world.clone());
    assert!(
        blocked.is_free(&q0),
        "the grasp itself is clear of the wall"
    );
    let err = stepping_planner(&scene)
        .plan(&q0, &waypoints, &mut blocked.validity())
        .unwrap_err();
    let SteppingError::Collision { index } = err else {
        panic!("{err}")
    };
    assert!(index > 0 && index < 10, "{index}");
    let hit = blocked.first_collision(&path[index]).unwrap().unwrap();
    assert_eq!(hit.second, "wall");

    let mut held = stepping_planner(&scene)
        .with_collision_checker(scene.checker(world))
        .unwrap();
    match held.plan(&q0, &waypoints, &mut |_| true) {
        Err(SteppingError::Collision { index: i }) => assert!(i <= index, "{i} vs {index}"),
        other => panic!("{other:?}"),
    }
    // A checker over another chain is refused.
    let arm = KinematicChain::new(&scene.model, frames::BASE_FOOTPRINT, frames::HAND_PALM).unwrap();
    let other = ChainCollisionChecker::new(
        &scene.model,
        hsr::collision_model(&scene.model).unwrap(),
        arm,
        &scene.q_rest,
        CollisionWorld::new(),
        CollisionCheckParams::default(),
    )
    .unwrap();
    assert!(stepping_planner(&scene)
        .with_collision_checker(other)
        .is_err());
}
