//! The real handle trajectories of `../shared/data/articulation/` (a cabinet door
//! and a drawer, ten openings each). Skips when the data is absent.

use std::path::{Path, PathBuf};

use jamb::learning::trajectory::read_trajectory;
use jamb::learning::{learn, ArticulationModel, DoorPosterior, FitParams, Geometry, ModelKind};
use nalgebra::Vector3;

fn data_dir() -> Option<PathBuf> {
    let dir = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/data/articulation"
    ));
    if dir.exists() {
        Some(dir.to_path_buf())
    } else {
        println!("skipped: {} is absent", dir.display());
        None
    }
}

fn openings(dir: &Path, name: &str) -> Vec<Vec<Vector3<f64>>> {
    (1..=10)
        .map(|i| {
            read_trajectory(&dir.join(name).join(format!("{i:03}.log")))
                .expect("trajectory")
                .positions
        })
        .collect()
}

fn mean_direction(vs: &[Vector3<f64>]) -> Vector3<f64> {
    // Directions may come with either sign; align them to the first.
    vs.iter()
        .map(|v| if v.dot(&vs[0]) < 0.0 { -v } else { *v })
        .sum::<Vector3<f64>>()
        .normalize()
}

#[test]
fn cabinet_openings_are_one_revolute_door() {
    let Some(dir) = data_dir() else { return };
    let params = FitParams::default();
    let mut axes = Vec::new();
    for (i, points) in openings(&dir, "cabinet_one").iter().enumerate() {
        let sel = learn(points, &params).unwrap();
        let c = sel.candidate(ModelKind::Revolute).expect("revolute fitted");
        let ArticulationModel::Revolute { radius, axis, .. } = c.fit.model else {
            unreachable!()
        };
        println!(
            "cabinet {:03}: {} p_rev={:.3} radius={radius:.3} m axis=[{:.3}, {:.3}, {:.3}] opened {:.0}°",
            i + 1,
            sel.best.name(),
            c.posterior,
            axis.x,
            axis.y,
            axis.z,
            (c.fit.q_last - c.fit.q_min).to_degrees()
        );
        assert_eq!(sel.best, ModelKind::Revolute, "cabinet opening {}", i + 1);
        // A kitchen cabinet door: hinge-to-handle between 0.2 and 0.6 m.
        assert!((0.2..0.6).contains(&radius), "radius {radius}");
        axes.push(axis);
    }
    // Ten openings of one door: one hinge axis.
    let mean = mean_direction(&axes);
    for a in &axes {
        let angle = a.dot(&mean).abs().min(1.0).acos().to_degrees();
        assert!(angle < 10.0, "axis {angle:.1}° from the mean axis");
    }
}

#[test]
fn drawer_openings_report() {
    let Some(dir) = data_dir() else { return };
    let params = FitParams::default();
    let mut directions = Vec::new();
    let mut prismatic = 0;
    for (i, points) in openings(&dir, "drawer_one").iter().enumerate() {
        let sel = learn(points, &params).unwrap();
        let c = sel
            .candidate(ModelKind::Prismatic)
            .expect("prismatic fitted");
        let ArticulationModel::Prismatic { direction, .. } = c.fit.model else {
            unreachable!()
        };
        println!(
            "drawer {:03}: {} p_prism={:.3} direction=[{:.3}, {:.3}, {:.3}] pulled {:.3} m",
            i + 1,
            sel.best.name(),
            c.posterior,
            direction.x,
            direction.y,
            direction.z,
            c.fit.q_max - c.fit.q_min
        );
        if sel.best == ModelKind::Prismatic {
            prismatic += 1;
        }
        directions.push(direction);
        // The prismatic fit reads the pull length of the drawer (≈ 0.45 m).
        assert!((0.3..0.6).contains(&(c.fit.q_max - c.fit.q_min)));
    }
    println!("{prismatic}/10 drawer openings classified prismatic");
    // Opening 004 is bowed by 2–3 cm and reads as revolute (docs/learning.md).
    assert!(prismatic >= 9, "the drawer openings must read as prismatic");
}

/// Repeated openings of one real mechanism refine one posterior: with the per-visit
/// repeatability floor, a later opening agrees with the posterior of the earlier ones
/// (χ² 0.999), as `RecordSemanticMap` needs to refine the door instead of starting again,
/// and the radius' uncertainty shrinks with visits.
#[test]
fn repeated_openings_agree_with_the_door_posterior() {
    let Some(dir) = data_dir() else { return };
    let params = FitParams::default();
    for (name, kind) in [
        ("cabinet_one", ModelKind::Revolute),
        ("drawer_one", ModelKind::Prismatic),
    ] {
        let mut posterior: Option<DoorPosterior> = None;
        let (mut agreed, mut compared) = (0, 0);
        for points in openings(&dir, name) {
            let sel = learn(&points, &params).unwrap();
            let model = sel.candidate(kind).expect("fitted").fit.model;
            let own = DoorPosterior::from_fit(&model, &points, params.sigma, &Vector3::x())
                .expect("determined");
            posterior = Some(match posterior {
                Some(p) => {
                    compared += 1;
                    agreed += usize::from(p.agrees_with(&own, Geometry::Axis));
                    p.fused(&own).expect("fused")
                }
                None => own,
            });
        }
        println!("{name}: {agreed} of {compared} later openings agree");
        assert!(
            agreed * 10 >= compared * 8,
            "{name}: {agreed} of {compared}"
        );
        if let Some((_, sd)) = posterior.unwrap().radius() {
            assert!(sd < 0.006, "radius sd {sd} after ten openings");
        }
    }
}
