//! The head camera's cloud: a door 1.2 m ahead, fitted by least squares, lies within 2 mm of
//! the true panel plane; depth noise, outliers and dropouts have the configured sizes.

use crate::sim_support::sim;
use futures::executor::block_on;
use jamb::backends::sim::Label;
use jamb::robot::interface::cloud::finite_point;
use nalgebra::{Matrix3, Point3, SymmetricEigen, Vector3};

const WORLD: &str = include_str!("../../config/worlds/single_door.yaml");

/// Least-squares plane through points: the centroid and the covariance's smallest
/// eigenvector, `min Σ (n·(p − c))²`.
fn fit_plane(points: &[Point3<f64>]) -> (Point3<f64>, Vector3<f64>) {
    let n = points.len() as f64;
    let c = points.iter().fold(Vector3::zeros(), |a, p| a + p.coords) / n;
    let cov = points.iter().fold(Matrix3::zeros(), |a, p| {
        let d = p.coords - c;
        a + d * d.transpose()
    });
    let eig = SymmetricEigen::new(cov);
    let i = eig.eigenvalues.imin();
    (Point3::from(c), eig.eigenvectors.column(i).into_owned())
}

#[test]
fn the_door_plane_fitted_from_the_cloud_matches_the_truth() {
    let sim = sim(WORLD);
    let truth = sim.ground_truth();
    let robot = sim.robot();
    let frame = block_on(robot.camera.capture()).unwrap();
    let labels = truth.render_labelled(false, 0).labels;
    let cloud = &frame.cloud;
    assert_eq!((cloud.width(), cloud.height()), (640, 480));
    assert_eq!(cloud.points().len(), 640 * 480);

    let door = truth.door("door").unwrap();
    let true_plane = door.front_plane;
    let camera = cloud.sensor_pose;
    let distance = true_plane.signed_distance(&Point3::from(camera.translation.vector));
    assert!(
        (distance - 1.2).abs() < 0.05,
        "camera {distance:.3} m from the door"
    );

    // Points on the panel (by the ground-truth mask), in odom.
    let panel: Vec<Point3<f64>> = cloud
        .points()
        .iter()
        .zip(&labels)
        .filter(|(_, l)| **l == Label::Panel(0))
        .filter_map(|(p, _)| finite_point(p).map(|p| camera * p))
        .collect();
    let panel_pixels = labels.iter().filter(|l| **l == Label::Panel(0)).count();
    assert!(panel.len() > 50_000, "{} panel points", panel.len());
    let dropped = 1.0 - panel.len() as f64 / panel_pixels as f64;
    assert!(dropped < 0.01, "few dropouts facing the door: {dropped:.4}");

    // Least squares, then once more without the points more than 1 cm off the first fit.
    let (c0, n0) = fit_plane(&panel);
    let inliers: Vec<Point3<f64>> = panel
        .iter()
        .filter(|p| (**p - c0).dot(&n0).abs() < 0.01)
        .copied()
        .collect();
    let (c, n) = fit_plane(&inliers);
    let n = if n.dot(&true_plane.normal) < 0.0 {
        -n
    } else {
        n
    };
    let angle = n.angle(&true_plane.normal).to_degrees();
    let worst = inliers
        .iter()
        .map(|p| (true_plane.project(p) - c).dot(&n).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 0.002,
        "fitted plane within 2 mm over the panel: {:.2} mm, {angle:.3}°",
        worst * 1e3
    );

    // Noise about σ₁·z² and about 1 % outliers.
    let residuals: Vec<f64> = panel
        .iter()
        .map(|p| true_plane.signed_distance(p))
        .collect();
    let sigma = 0.0015 * distance * distance;
    let core: Vec<f64> = residuals
        .iter()
        .copied()
        .filter(|r| r.abs() < 5.0 * sigma)
        .collect();
    let std = (core.iter().map(|r| r * r).sum::<f64>() / core.len() as f64).sqrt();
    assert!(
        std > 0.7 * sigma && std < 1.3 * sigma,
        "noise σ {:.2} mm, expected {:.2} mm",
        std * 1e3,
        sigma * 1e3
    );
    let outliers = 1.0 - core.len() as f64 / residuals.len() as f64;
    eprintln!(
        "door at {distance:.3} m: {} points, plane off by ≤ {:.3} mm, normal {angle:.4}°, σ {:.2} mm, outliers {:.2} %, dropped {:.2} %",
        panel.len(), worst * 1e3, std * 1e3, outliers * 100.0, dropped * 100.0
    );
    assert!(
        outliers > 0.005 && outliers < 0.015,
        "outlier fraction {outliers:.4}"
    );
}

#[test]
fn colours_are_shaded_per_surface() {
    let sim = sim(WORLD);
    let truth = sim.ground_truth();
    let frame = block_on(sim.robot().camera.capture()).unwrap();
    let labels = truth.render_labelled(false, 0).labels;
    let mean = |label: Label| {
        let (sum, n) = frame
            .cloud
            .colours()
            .unwrap()
            .iter()
            .zip(&labels)
            .filter(|(_, l)| **l == label)
            .fold(([0.0f64; 3], 0usize), |(s, n), (c, _)| {
                (
                    [s[0] + c[0] as f64, s[1] + c[1] as f64, s[2] + c[2] as f64],
                    n + 1,
                )
            });
        assert!(n > 0, "{label:?} is visible");
        sum.map(|v| v / n as f64)
    };
    let panel = mean(Label::Panel(0));
    let wall = mean(Label::Wall);
    // The brown panel is redder than blue; the grey wall is not.
    assert!(panel[0] > panel[2] + 40.0, "{panel:?}");
    assert!((wall[0] - wall[2]).abs() < 30.0, "{wall:?}");
}

#[test]
fn frames_differ_by_noise_but_not_by_geometry() {
    let sim = sim(WORLD);
    let robot = sim.robot();
    let a = block_on(robot.camera.capture()).unwrap();
    let b = block_on(robot.camera.capture()).unwrap();
    assert_ne!(
        a.cloud.points(),
        b.cloud.points(),
        "each frame draws fresh noise"
    );
    assert_eq!(
        a.cloud.colours(),
        b.cloud.colours(),
        "the RGB image of a still scene is the same"
    );
}

#[test]
fn the_robots_own_hand_shows_when_the_head_looks_down() {
    let sim = sim(WORLD);
    let truth = sim.ground_truth();
    let robot = sim.robot();
    let count = |labels: &[Label]| labels.iter().filter(|l| **l == Label::Robot).count();
    assert_eq!(
        count(&truth.render_labelled(false, 0).labels),
        0,
        "looking ahead, the hand is out of view"
    );
    block_on(robot.camera.point_head(0.0, -0.9)).unwrap();
    let seen = count(&truth.render_labelled(false, 0).labels);
    assert!(seen > 10_000, "the hand occludes the floor: {seen} pixels");
}
