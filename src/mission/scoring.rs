//! Scoring a run with truth the robot never sees. The executive knows no simulator: `jamb
//! run`, `jamb bench` and tests attach a [`Scorer`] to a run, and it adds what it knows to
//! the finished report.

use super::report::{ContactScore, DoorScore, MissionReport};
use crate::backends::sim::world::DoorKind;
use crate::backends::sim::SimBackend;

/// Adds truth to a finished report (never called before the run has ended).
pub trait Scorer: Send {
    fn score(&self, report: &mut MissionReport);
}

/// Scores every door of a simulated world by the simulator's truth, and the contacts no
/// plan asked for since the scorer was made (at the mission's start).
pub struct SimulatorScorer {
    sim: SimBackend,
    contacts_before: usize,
}

impl SimulatorScorer {
    pub fn new(sim: &SimBackend) -> Self {
        SimulatorScorer {
            sim: sim.clone(),
            contacts_before: sim.ground_truth().contacts().len(),
        }
    }
}

impl Scorer for SimulatorScorer {
    fn score(&self, report: &mut MissionReport) {
        report.simulator = Some(score_doors(&self.sim));
        report.unplanned_contacts = Some(unplanned_contacts(&self.sim, self.contacts_before));
    }
}

/// The unintended contacts logged after the first `skip`.
pub fn unplanned_contacts(sim: &SimBackend, skip: usize) -> Vec<ContactScore> {
    sim.ground_truth()
        .contacts()
        .into_iter()
        .skip(skip)
        .filter(|c| !c.intended)
        .map(|c| ContactScore {
            time: c.time,
            link: c.link,
            object: c.object,
        })
        .collect()
}

/// Every simulated door's true state.
pub fn score_doors(sim: &SimBackend) -> Vec<DoorScore> {
    let truth = sim.ground_truth();
    truth
        .door_names()
        .iter()
        .filter_map(|n| truth.door(n))
        .map(|d| DoorScore {
            name: d.name.clone(),
            opening: d.position,
            revolute: d.kind == DoorKind::Revolute,
            open: d.open,
        })
        .collect()
}
