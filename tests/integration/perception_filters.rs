//! The point cloud filters on hand-made sets with known answers, and their errors on
//! degenerate input.

use jamb::perception::clustering::{euclidean_clusters, ClusterParams};
use jamb::perception::error::PerceptionError;
use jamb::perception::outlier_removal::{
    remove_statistical_outliers, statistical_inlier_mask, OutlierRemovalParams,
};
use jamb::perception::plane::Plane;
use jamb::perception::ransac_plane::{adaptive_iterations, ransac_plane, RansacParams};
use jamb::perception::roi::{extract_roi, stride_for_budget, PixelBox};
use jamb::perception::voxel_grid::voxel_downsample;
use jamb::perception::OrganizedCloud;
use nalgebra::{Isometry3, Point3, Vector3};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn grid(n: usize, spacing: f64) -> Vec<Point3<f64>> {
    (0..n * n)
        .map(|i| Point3::new((i % n) as f64 * spacing, (i / n) as f64 * spacing, 1.0))
        .collect()
}

#[test]
fn roi_takes_the_box_and_drops_non_finite_points() {
    let (w, h) = (10, 8);
    let mut pts: Vec<Point3<f64>> = (0..w * h)
        .map(|i| Point3::new((i % w) as f64, (i / w) as f64, 1.0))
        .collect();
    pts[3 * w + 4] = Point3::new(f64::NAN, 0.0, 0.0);
    let cloud = OrganizedCloud::from_points(w, h, &pts, None, Isometry3::identity()).unwrap();
    let b = PixelBox {
        x_min: 2,
        y_min: 1,
        x_max: 5,
        y_max: 3,
    };
    let roi = extract_roi(&cloud, &b, 1).unwrap();
    assert_eq!(roi.len(), 4 * 3 - 1);
    assert!(roi
        .iter()
        .all(|p| (2.0..=5.0).contains(&p.x) && (1.0..=3.0).contains(&p.y)));
    // Clipped to the grid; a box off the grid is an error.
    let big = PixelBox {
        x_min: -5,
        y_min: -5,
        x_max: 100,
        y_max: 100,
    };
    assert_eq!(extract_roi(&cloud, &big, 1).unwrap().len(), w * h - 1);
    assert_eq!(extract_roi(&cloud, &big, 2).unwrap().len(), 5 * 4);
    let off = PixelBox {
        x_min: 20,
        y_min: 0,
        x_max: 30,
        y_max: 3,
    };
    assert!(matches!(
        extract_roi(&cloud, &off, 1),
        Err(PerceptionError::BoxOutsideCloud { .. })
    ));
    assert_eq!(stride_for_budget(300, 400, 8192), 4);
    assert_eq!(stride_for_budget(50, 20, 8192), 1);
}

#[test]
fn outlier_removal_trims_isolated_points() {
    let mut pts = grid(30, 0.01);
    let far = [
        Point3::new(0.15, 0.15, 1.5),
        Point3::new(-0.5, 0.1, 1.0),
        Point3::new(0.2, 0.9, 0.7),
    ];
    pts.extend_from_slice(&far);
    let mask = statistical_inlier_mask(&pts, &OutlierRemovalParams::default()).unwrap();
    assert!(mask[..900].iter().filter(|k| **k).count() > 800);
    assert!(mask[900..].iter().all(|k| !k), "isolated points must go");
    let kept = remove_statistical_outliers(&pts, &OutlierRemovalParams::default()).unwrap();
    assert_eq!(kept.len(), mask.iter().filter(|k| **k).count());
    // Threshold μ + α·σ: on a perfect grid with α large nothing goes.
    let all =
        remove_statistical_outliers(&grid(10, 0.01), &OutlierRemovalParams { k: 8, alpha: 10.0 })
            .unwrap();
    assert_eq!(all.len(), 100);
}

#[test]
fn outlier_removal_rejects_degenerate_input() {
    let p = OutlierRemovalParams::default();
    assert!(matches!(
        remove_statistical_outliers(&[], &p),
        Err(PerceptionError::TooFewPoints { .. })
    ));
    assert!(remove_statistical_outliers(&[Point3::origin()], &p).is_err());
    assert!(
        remove_statistical_outliers(&[Point3::origin(), Point3::new(f64::NAN, 0.0, 0.0)], &p)
            .is_err()
    );
    assert!(
        remove_statistical_outliers(&grid(3, 0.1), &OutlierRemovalParams { k: 0, alpha: 1.0 })
            .is_err()
    );
    // Coincident points: all distances 0, σ = 0, everything kept, no NaN.
    let same = vec![Point3::new(1.0, 1.0, 1.0); 20];
    assert_eq!(remove_statistical_outliers(&same, &p).unwrap().len(), 20);
}

#[test]
fn voxel_grid_returns_voxel_centroids() {
    let pts = vec![
        Point3::new(0.001, 0.001, 0.001),
        Point3::new(0.009, 0.005, 0.003),
        Point3::new(0.021, 0.0, 0.0),
        Point3::new(0.029, 0.002, 0.0),
        Point3::new(0.0, 0.0, 0.05),
    ];
    let out = voxel_downsample(&pts, 0.015).unwrap();
    assert_eq!(out.len(), 3);
    assert!((out[0] - Point3::new(0.005, 0.003, 0.002)).norm() < 1e-12);
    assert!((out[1] - Point3::new(0.025, 0.001, 0.0)).norm() < 1e-12);
    assert!((out[2] - Point3::new(0.0, 0.0, 0.05)).norm() < 1e-12);
    assert_eq!(
        voxel_downsample(&grid(30, 0.005), 0.015).unwrap().len(),
        10 * 10
    );
    assert!(voxel_downsample(&[], 0.015).is_err());
    assert!(voxel_downsample(&pts, 0.0).is_err());
    assert!(voxel_downsample(&pts, f64::NAN).is_err());
    assert!(voxel_downsample(&[Point3::new(f64::INFINITY, 0.0, 0.0)], 0.01).is_err());
}

#[test]
fn ransac_finds_the_plane_among_outliers() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let normal = Vector3::new(0.3, -0.2, 1.0).normalize();
    let u = normal.cross(&Vector3::x()).normalize();
    let v = normal.cross(&u);
    let origin = Point3::new(0.2, 0.1, 1.5);
    let mut pts: Vec<Point3<f64>> = (0..2000)
        .map(|_| {
            origin
                + u * rng.random_range(-0.5..0.5)
                + v * rng.random_range(-0.5..0.5)
                + normal * rng.random_range(-0.003..0.003)
        })
        .collect();
    let n_plane = pts.len();
    pts.extend((0..800).map(|_| {
        Point3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(0.5..2.5),
        )
    }));
    let fit = ransac_plane(&pts, &RansacParams::default()).unwrap();
    let angle = fit
        .plane
        .normal
        .dot(&normal)
        .abs()
        .min(1.0)
        .acos()
        .to_degrees();
    assert!(angle < 0.5, "normal off by {angle}°");
    assert!(fit.plane.signed_distance(&origin).abs() < 0.002);
    let true_in = fit.inliers.iter().filter(|&&i| i < n_plane).count();
    assert!(true_in >= n_plane - 5);
    assert!(fit.inliers.len() < n_plane + 80);
    // The adaptive count stopped it long before the cap: w ≈ 0.72 needs ≈ 10 iterations.
    assert!(fit.iterations < 60, "ran {} iterations", fit.iterations);
    assert_eq!(fit.outliers(pts.len()).len(), pts.len() - fit.inliers.len());
    // Same seed, same answer.
    assert_eq!(fit, ransac_plane(&pts, &RansacParams::default()).unwrap());
}

#[test]
fn adaptive_iterations_follow_eq_4_2() {
    // k = log(1 − p) / log(1 − w³): p = 0.99, w = 0.5 → 34.9 → 35.
    assert_eq!(adaptive_iterations(0.99, 0.5, 3), 35);
    assert_eq!(adaptive_iterations(0.99, 1.0, 3), 0);
    assert_eq!(adaptive_iterations(0.99, 0.0, 3), usize::MAX);
    assert_eq!(adaptive_iterations(0.95, 0.8, 3), 5);
}

#[test]
fn ransac_and_least_squares_refuse_degenerate_input() {
    let line: Vec<Point3<f64>> = (0..50)
        .map(|i| Point3::new(i as f64 * 0.01, 2.0 * i as f64 * 0.01, 1.0))
        .collect();
    assert!(matches!(
        ransac_plane(&line, &RansacParams::default()),
        Err(PerceptionError::Degenerate(_))
    ));
    assert!(matches!(
        Plane::fit_least_squares(&line),
        Err(PerceptionError::Degenerate(_))
    ));
    let same = vec![Point3::new(1.0, 2.0, 3.0); 10];
    assert!(matches!(
        ransac_plane(&same, &RansacParams::default()),
        Err(PerceptionError::Degenerate(_))
    ));
    assert!(matches!(
        ransac_plane(&line[..2], &RansacParams::default()),
        Err(PerceptionError::TooFewPoints { .. })
    ));
    let bad = RansacParams {
        probability: 1.0,
        ..RansacParams::default()
    };
    assert!(ransac_plane(&grid(5, 0.1), &bad).is_err());
    assert!(Plane::through(&line[0], &line[1], &line[2]).is_none());
}

#[test]
fn euclidean_clusters_split_at_the_tolerance() {
    let mut pts = grid(10, 0.01);
    pts.extend(
        grid(5, 0.01)
            .into_iter()
            .map(|p| p + Vector3::new(0.5, 0.0, 0.0)),
    );
    pts.push(Point3::new(-1.0, -1.0, 1.0));
    let params = ClusterParams {
        tolerance: 0.015,
        min_size: 2,
        max_size: usize::MAX,
    };
    let clusters = euclidean_clusters(&pts, &params).unwrap();
    assert_eq!(clusters.len(), 2);
    assert_eq!(clusters[0], (0..100).collect::<Vec<_>>());
    assert_eq!(clusters[1], (100..125).collect::<Vec<_>>());
    let loose = ClusterParams {
        tolerance: 0.6,
        ..params
    };
    assert_eq!(euclidean_clusters(&pts[..125], &loose).unwrap().len(), 1);
    assert!(euclidean_clusters(&[], &params).is_err());
    assert!(euclidean_clusters(
        &pts,
        &ClusterParams {
            tolerance: -1.0,
            ..params
        }
    )
    .is_err());
}

#[test]
fn grid_knn_agrees_with_the_kd_tree() {
    use jamb::perception::kdtree::PointTree;
    use jamb::perception::knn_grid::KnnGrid;
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    // A noisy plane, a dense blob and scattered far points: rings must grow for the last.
    let mut pts: Vec<Point3<f64>> = (0..1500)
        .map(|_| {
            Point3::new(
                rng.random_range(-0.4..0.4),
                rng.random_range(-0.6..0.6),
                1.5 + rng.random_range(-0.004..0.004),
            )
        })
        .collect();
    pts.extend((0..300).map(|_| {
        Point3::new(
            rng.random_range(0.0..0.03),
            rng.random_range(0.0..0.03),
            rng.random_range(1.45..1.48),
        )
    }));
    pts.extend((0..40).map(|_| {
        Point3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(1.0..2.0),
        )
    }));
    for k in [8, 20, 50] {
        let grid = KnnGrid::for_knn(&pts, k, "test")
            .unwrap()
            .expect("dense enough for a grid");
        let tree = PointTree::new(&pts, "test").unwrap();
        let mut scratch = Vec::new();
        for (i, p) in pts.iter().enumerate() {
            let a = grid.mean_knn_distance(p, i, k, &mut scratch);
            let b = tree.mean_knn_distance(p, i, k);
            assert!((a - b).abs() < 1e-12, "k={k} point {i}: grid {a} tree {b}");
        }
    }
}
