//! Fitting and selection on synthetic trajectories with known ground truth
//! (small sizes; the full accuracy grid is `cargo bench --bench learning -- accuracy`).

use jamb::learning::synthetic::{observe, random_pose, Mechanism, Observation};
use jamb::learning::{
    learn, ArticulationModel, FitParams, IncrementalLearner, LearningError, ModelKind,
};
use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn angle_deg(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    a.dot(b).abs().min(1.0).acos().to_degrees()
}

#[test]
fn revolute_doors_are_recognised_with_accurate_parameters() {
    let obs = Observation {
        count: 40,
        sigma: 0.005,
        outlier_ratio: 0.1,
        outlier_extent: 0.25,
    };
    let mut errors = Vec::new();
    for seed in 0..10 {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let truth = Mechanism::Revolute {
            radius: 0.6,
            hinge_left: seed % 2 == 0,
        }
        .model(&random_pose(&mut rng));
        let pts = observe(&truth, 60f64.to_radians(), &obs, &mut rng);
        let sel = learn(
            &pts,
            &FitParams {
                seed,
                ..FitParams::default()
            },
        )
        .unwrap();
        assert_eq!(sel.best, ModelKind::Revolute, "seed {seed}");
        let (
            ArticulationModel::Revolute {
                radius,
                axis,
                center,
                ..
            },
            ArticulationModel::Revolute {
                axis: true_axis,
                center: true_center,
                ..
            },
        ) = (sel.best_candidate().fit.model, truth)
        else {
            unreachable!()
        };
        assert!((radius - 0.6).abs() < 0.05, "seed {seed}: radius {radius}");
        errors.push((radius - 0.6).abs());
        assert!(angle_deg(&axis, &true_axis) < 5.0, "seed {seed}");
        // The centre moves with the radius along the arc's mid-normal.
        let centre_error = (center - true_center).norm();
        assert!(
            centre_error < 0.06,
            "seed {seed}: centre error {centre_error}"
        );
        let gamma = sel.best_candidate().fit.gamma;
        assert!((0.75..=1.0).contains(&gamma), "seed {seed}: gamma {gamma}");
        assert!(sel.posterior(ModelKind::Revolute) > 0.99);
    }
    let mean = errors.iter().sum::<f64>() / errors.len() as f64;
    assert!(mean < 0.02, "mean radius error {mean}");
}

#[test]
fn drawers_are_recognised_with_accurate_direction() {
    let obs = Observation {
        count: 40,
        sigma: 0.005,
        outlier_ratio: 0.1,
        outlier_extent: 0.25,
    };
    for seed in 0..10 {
        let mut rng = ChaCha8Rng::seed_from_u64(100 + seed);
        let truth = Mechanism::Prismatic.model(&random_pose(&mut rng));
        let pts = observe(&truth, 0.3, &obs, &mut rng);
        let sel = learn(
            &pts,
            &FitParams {
                seed,
                ..FitParams::default()
            },
        )
        .unwrap();
        assert_eq!(sel.best, ModelKind::Prismatic, "seed {seed}");
        let (
            ArticulationModel::Prismatic { direction, .. },
            ArticulationModel::Prismatic { direction: d0, .. },
        ) = (sel.best_candidate().fit.model, truth)
        else {
            unreachable!()
        };
        assert!(angle_deg(&direction, &d0) < 3.0, "seed {seed}");
        assert!(
            direction.dot(&d0) > 0.0,
            "direction points the way the drawer opened"
        );
        let fit = &sel.best_candidate().fit;
        assert!((fit.q_max - fit.q_min - 0.3).abs() < 0.03);
    }
}

#[test]
fn incremental_posteriors_start_undecided_and_converge() {
    let obs = Observation {
        count: 60,
        sigma: 0.005,
        outlier_ratio: 0.0,
        outlier_extent: 0.0,
    };
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let truth = Mechanism::Revolute {
        radius: 0.8,
        hinge_left: true,
    }
    .model(&random_pose(&mut rng));
    let pts = observe(&truth, 90f64.to_radians(), &obs, &mut rng);
    let mut learner = IncrementalLearner::new(FitParams::default());
    let mut history = Vec::new();
    for p in &pts {
        let sel = learner.push(*p).unwrap();
        history.push((
            sel.posterior(ModelKind::Prismatic),
            sel.posterior(ModelKind::Revolute),
        ));
    }
    // A few observations of a wide arc look like a line: not decided for revolute yet.
    let (_, p_rev_early) = history[4];
    assert!(
        p_rev_early < 0.9,
        "p_rev after 5 observations: {p_rev_early}"
    );
    // The whole opening decides it.
    assert!(history[59].1 > 0.999);
    assert!(learner.push(Vector3::new(f64::NAN, 0.0, 0.0)).is_err());
    assert_eq!(learner.points().len(), 60);
}

#[test]
fn a_known_kind_of_door_is_recognised_early_from_priors() {
    use jamb::learning::{DoorClass, ExperienceStore};
    let obs = Observation {
        count: 50,
        sigma: 0.005,
        outlier_ratio: 0.0,
        outlier_extent: 0.0,
    };
    let door = Mechanism::Revolute {
        radius: 0.55,
        hinge_left: true,
    }
    .model(&nalgebra::Isometry3::identity());
    let params = FitParams::default();
    let mut store = ExperienceStore::new();
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    store
        .add(
            DoorClass::RefrigeratorDoor,
            &observe(&door, 1.5, &obs, &mut rng),
            &params,
        )
        .unwrap();
    let now = observe(&door, 1.5, &obs, &mut rng);
    let mut with_prior = IncrementalLearner::new(params);
    let mut alone = IncrementalLearner::new(params);
    let mut first_merge = None;
    for (i, p) in now.iter().take(12).enumerate() {
        let d = with_prior
            .push_with_priors(*p, &store, DoorClass::RefrigeratorDoor)
            .unwrap();
        alone.push(*p).unwrap();
        if d.merged_with.is_some() && first_merge.is_none() {
            first_merge = Some(i + 1);
        }
        if i == 11 {
            assert_eq!(d.merged_with, Some(0));
            assert_eq!(d.selection.best, ModelKind::Revolute);
            let ArticulationModel::Revolute { radius, .. } = d.selection.best_candidate().fit.model
            else {
                unreachable!()
            };
            assert!((radius - 0.55).abs() < 0.02, "radius {radius}");
        }
    }
    // Alone, twelve observations (20° of arc) do not yet decide for revolute.
    assert!(alone.latest().unwrap().posterior(ModelKind::Revolute) < 0.99);
    assert!(
        first_merge.is_some_and(|n| n <= 8),
        "merged from {first_merge:?}"
    );
}

#[test]
fn bad_input_is_a_typed_error() {
    let p = FitParams::default();
    assert!(matches!(
        learn(&[], &p),
        Err(LearningError::TooFewObservations { .. })
    ));
    let nan = [Vector3::new(0.0, f64::NAN, 0.0)];
    assert_eq!(learn(&nan, &p), Err(LearningError::NonFinite { index: 0 }));
    let bad = FitParams { sigma: -1.0, ..p };
    assert!(matches!(
        learn(&[Vector3::zeros()], &bad),
        Err(LearningError::InvalidParameter { .. })
    ));
    // Two points: only rigid and prismatic can be fitted.
    let two = [Vector3::zeros(), Vector3::new(0.1, 0.0, 0.0)];
    let sel = learn(&two, &p).unwrap();
    assert!(sel.candidate(ModelKind::Revolute).is_none());
    assert_eq!(sel.posterior(ModelKind::Revolute), 0.0);
    // Exactly collinear points: no circle, no NaN.
    let line: Vec<_> = (0..10)
        .map(|i| Vector3::new(i as f64 * 0.05, 0.0, 0.0))
        .collect();
    let sel = learn(&line, &p).unwrap();
    assert_eq!(sel.best, ModelKind::Prismatic);
    for c in &sel.candidates {
        assert!(c.bic.is_finite() && c.posterior.is_finite());
    }
}

/// Poses decide what positions cannot: a 10° arc at σ = 10 mm bows from its chord
/// by less than the noise, but the handle visibly turns.
#[test]
fn short_arcs_are_hinges_and_drawers_stay_prismatic_when_poses_are_observed() {
    use jamb::learning::learn_poses;
    use jamb::learning::synthetic::observe_poses;
    let obs = Observation {
        count: 30,
        sigma: 0.010,
        outlier_ratio: 0.1,
        outlier_extent: 0.25,
    };
    let params = FitParams {
        sigma: 0.010,
        sigma_rotation: 2f64.to_radians(),
        ..FitParams::default()
    };
    let mut right_from_positions = 0;
    for seed in 0..12u64 {
        let mut rng = ChaCha8Rng::seed_from_u64(100 + seed);
        let pose = random_pose(&mut rng);
        let radius = 0.3 + 0.06 * seed as f64;
        let door = Mechanism::Revolute {
            radius,
            hinge_left: seed % 2 == 0,
        }
        .model(&pose);
        let (pts, rots) = observe_poses(
            &door,
            10f64.to_radians(),
            &obs,
            pose.rotation,
            params.sigma_rotation,
            &mut rng,
        );
        let with_poses = learn_poses(&pts, Some(&rots), &params, &[]).unwrap();
        assert_eq!(with_poses.best, ModelKind::Revolute, "door {seed}");
        if learn(&pts, &params).unwrap().best == ModelKind::Revolute {
            right_from_positions += 1;
        }
        let drawer = Mechanism::Prismatic.model(&pose);
        let (pts, rots) = observe_poses(
            &drawer,
            0.2,
            &obs,
            pose.rotation,
            params.sigma_rotation,
            &mut rng,
        );
        let sel = learn_poses(&pts, Some(&rots), &params, &[]).unwrap();
        assert_eq!(sel.best, ModelKind::Prismatic, "drawer {seed}");
    }
    assert!(
        right_from_positions < 12,
        "positions alone should miss some short arcs"
    );
}
