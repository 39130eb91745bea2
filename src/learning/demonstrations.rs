//! Learning from a person's demonstration (thesis 6.8): handle detections seen
//! while someone opens a door, possibly of several handles, are voxel-filtered
//! and clustered; the largest cluster is the handle that moved.
//!
//! After a voxel grid the point density is constant, so a moving handle spans
//! more voxels than a still one: the biggest Euclidean cluster (clusters are at
//! least `d_th` apart) is the moving handle. Its detections, in time order, are
//! the trajectory to learn from; `ExperienceStore::add` makes it a prior like
//! any opening the robot did itself.

use std::collections::HashMap;

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::params::FitParams;
use super::selection::{learn, Selection};
use super::LearningError;

/// One detected handle position at a time.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Detection {
    /// Seconds (any origin), orders the trajectory.
    pub time: f64,
    pub position: Vector3<f64>,
}

/// Voxel and clustering parameters.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct DemonstrationParams {
    /// Edge of a voxel, metres.
    pub voxel_size: f64,
    /// `d_th`: voxels closer than this belong to one cluster, metres.
    pub cluster_distance: f64,
}

impl Default for DemonstrationParams {
    fn default() -> Self {
        DemonstrationParams {
            voxel_size: 0.02,
            cluster_distance: 0.05,
        }
    }
}

/// What a demonstration taught.
#[derive(Debug, Clone, PartialEq)]
pub struct Demonstration {
    /// The moving handle's detections, in time order.
    pub trajectory: Vec<Vector3<f64>>,
    /// Occupied voxels per cluster, largest first.
    pub cluster_voxels: Vec<usize>,
    /// The model learned from `trajectory`.
    pub selection: Selection,
}

type VoxelKey = (i64, i64, i64);

fn voxel_key(p: &Vector3<f64>, size: f64) -> VoxelKey {
    (
        (p.x / size).floor() as i64,
        (p.y / size).floor() as i64,
        (p.z / size).floor() as i64,
    )
}

/// Voxel grid: the occupied voxels (key, centroid) and each detection's voxel.
fn voxelize(detections: &[Detection], size: f64) -> (Vec<(VoxelKey, Vector3<f64>)>, Vec<usize>) {
    let mut index: HashMap<VoxelKey, usize> = HashMap::new();
    let mut sums: Vec<(VoxelKey, Vector3<f64>, usize)> = Vec::new();
    let mut of_detection = Vec::with_capacity(detections.len());
    for d in detections {
        let key = voxel_key(&d.position, size);
        let i = *index.entry(key).or_insert_with(|| {
            sums.push((key, Vector3::zeros(), 0));
            sums.len() - 1
        });
        sums[i].1 += d.position;
        sums[i].2 += 1;
        of_detection.push(i);
    }
    let voxels = sums
        .into_iter()
        .map(|(k, s, n)| (k, s / n as f64))
        .collect();
    (voxels, of_detection)
}

/// Euclidean clustering of voxel centroids by region growing; neighbours are
/// looked up in the voxel hash within `⌈d_th / size⌉` cells. Returns each voxel's
/// cluster label and the number of clusters.
fn euclidean_clusters(
    voxels: &[(VoxelKey, Vector3<f64>)],
    size: f64,
    d_th: f64,
) -> (Vec<usize>, usize) {
    let lookup: HashMap<VoxelKey, usize> = voxels
        .iter()
        .enumerate()
        .map(|(i, (k, _))| (*k, i))
        .collect();
    let reach = (d_th / size).ceil() as i64;
    let mut label = vec![usize::MAX; voxels.len()];
    let mut clusters = 0;
    let mut stack = Vec::new();
    for start in 0..voxels.len() {
        if label[start] != usize::MAX {
            continue;
        }
        label[start] = clusters;
        stack.push(start);
        while let Some(i) = stack.pop() {
            let ((kx, ky, kz), c) = voxels[i];
            for dx in -reach..=reach {
                for dy in -reach..=reach {
                    for dz in -reach..=reach {
                        if let Some(&j) = lookup.get(&(kx + dx, ky + dy, kz + dz)) {
                            if label[j] == usize::MAX && (voxels[j].1 - c).norm() < d_th {
                                label[j] = clusters;
                                stack.push(j);
                            }
                        }
                    }
                }
            }
        }
        clusters += 1;
    }
    (label, clusters)
}

/// Extracts the moving handle's trajectory from a demonstration and learns its model.
pub fn learn_from_demonstration(
    detections: &[Detection],
    demo: &DemonstrationParams,
    params: &FitParams,
) -> Result<Demonstration, LearningError> {
    if !(demo.voxel_size.is_finite() && demo.voxel_size > 0.0) {
        return Err(LearningError::InvalidParameter {
            name: "voxel_size",
            why: "must be finite and > 0",
        });
    }
    if !(demo.cluster_distance.is_finite() && demo.cluster_distance > 0.0) {
        return Err(LearningError::InvalidParameter {
            name: "cluster_distance",
            why: "must be finite and > 0",
        });
    }
    if let Some(index) = detections
        .iter()
        .position(|d| !(d.time.is_finite() && d.position.iter().all(|x| x.is_finite())))
    {
        return Err(LearningError::NonFinite { index });
    }
    if detections.is_empty() {
        return Err(LearningError::TooFewObservations {
            model: "demonstration",
            needed: 1,
            got: 0,
        });
    }
    let (voxels, of_detection) = voxelize(detections, demo.voxel_size);
    let (label, clusters) = euclidean_clusters(&voxels, demo.voxel_size, demo.cluster_distance);
    let mut sizes = vec![0usize; clusters];
    for &l in &label {
        sizes[l] += 1;
    }
    let largest = (0..clusters)
        .max_by_key(|&c| (sizes[c], std::cmp::Reverse(c)))
        .unwrap_or(0);
    let mut chosen: Vec<&Detection> = detections
        .iter()
        .zip(&of_detection)
        .filter(|(_, &v)| label[v] == largest)
        .map(|(d, _)| d)
        .collect();
    chosen.sort_by(|a, b| a.time.total_cmp(&b.time));
    let trajectory: Vec<Vector3<f64>> = chosen.iter().map(|d| d.position).collect();
    let selection = learn(&trajectory, params)?;
    sizes.sort_unstable_by(|a, b| b.cmp(a));
    Ok(Demonstration {
        trajectory,
        cluster_voxels: sizes,
        selection,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::learning::models::ModelKind;
    use crate::learning::synthetic::{observe, Mechanism, Observation};
    use nalgebra::Isometry3;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    #[test]
    fn the_moving_handle_is_found_among_still_ones() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let door = Mechanism::Revolute {
            radius: 0.6,
            hinge_left: false,
        }
        .model(&Isometry3::translation(1.0, 0.0, 0.9));
        let obs = Observation {
            count: 60,
            sigma: 0.004,
            outlier_ratio: 0.0,
            outlier_extent: 0.0,
        };
        let moving = observe(&door, 1.2, &obs, &mut rng);
        let mut detections = Vec::new();
        for (i, p) in moving.iter().enumerate() {
            let t = i as f64 * 0.1;
            detections.push(Detection {
                time: t,
                position: *p,
            });
            // Two still handles in view, detected every frame with noise.
            for still in [Vector3::new(1.5, 0.8, 0.9), Vector3::new(0.2, 0.9, 1.3)] {
                let jitter = Vector3::new(
                    0.002 * ((i % 3) as f64 - 1.0),
                    0.0,
                    0.001 * ((i % 2) as f64),
                );
                detections.push(Detection {
                    time: t,
                    position: still + jitter,
                });
            }
        }
        // Shuffle the arrival order: time alone must order the result.
        detections.reverse();
        let demo = learn_from_demonstration(
            &detections,
            &DemonstrationParams::default(),
            &FitParams {
                sigma: 0.004,
                ..FitParams::default()
            },
        )
        .unwrap();
        assert_eq!(demo.trajectory.len(), 60);
        assert_eq!(demo.trajectory[0], moving[0]);
        assert_eq!(demo.cluster_voxels.len(), 3);
        assert_eq!(demo.selection.best, ModelKind::Revolute);
        // The demonstration becomes a prior.
        let mut store = crate::learning::ExperienceStore::new();
        let (index, decision) = store
            .add(
                crate::learning::DoorClass::Door,
                &demo.trajectory,
                &FitParams::default(),
            )
            .unwrap();
        assert_eq!((index, decision.merged_with), (0, None));
        assert_eq!(store.experiences[0].selection.best, ModelKind::Revolute);
    }

    #[test]
    fn bad_input_is_an_error() {
        let p = FitParams::default();
        let d = DemonstrationParams::default();
        assert!(learn_from_demonstration(&[], &d, &p).is_err());
        let nan = [Detection {
            time: f64::NAN,
            position: Vector3::zeros(),
        }];
        assert_eq!(
            learn_from_demonstration(&nan, &d, &p).unwrap_err(),
            LearningError::NonFinite { index: 0 }
        );
        let bad = DemonstrationParams {
            voxel_size: 0.0,
            ..d
        };
        assert!(learn_from_demonstration(
            &[Detection {
                time: 0.0,
                position: Vector3::zeros()
            }],
            &bad,
            &p
        )
        .is_err());
    }
}
