//! The robot handle skills receive: one shared reference to each part of the interface.

use std::sync::Arc;

use super::{Arm, Base, Camera, Clock, ForceTorqueSensor, FrameLookup, Gripper};

/// Everything a skill may use of the robot. Cloning is cheap (shared references).
#[derive(Clone)]
pub struct Robot {
    pub clock: Arc<dyn Clock>,
    pub base: Arc<dyn Base>,
    pub arm: Arc<dyn Arm>,
    pub gripper: Arc<dyn Gripper>,
    pub wrist: Arc<dyn ForceTorqueSensor>,
    pub camera: Arc<dyn Camera>,
    pub frames: Arc<dyn FrameLookup>,
}

impl Robot {
    /// Bundles one backend object that implements every part of the interface.
    pub fn from_backend<B>(backend: Arc<B>) -> Self
    where
        B: Clock + Base + Arm + Gripper + ForceTorqueSensor + Camera + FrameLookup + 'static,
    {
        Robot {
            clock: backend.clone(),
            base: backend.clone(),
            arm: backend.clone(),
            gripper: backend.clone(),
            wrist: backend.clone(),
            camera: backend.clone(),
            frames: backend,
        }
    }
}

impl std::fmt::Debug for Robot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Robot").finish_non_exhaustive()
    }
}
