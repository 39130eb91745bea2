//! Learning the kinematic model of a door from its handle trajectory (thesis
//! ch. 6, after Sturm et al.): candidate models, MLESAC + EM fitting, BIC
//! selection, incremental use while opening, priors from experience and
//! learning from demonstrations. Pure functions over plain data.

pub mod config;
pub mod demonstrations;
mod direction;
pub mod door_posterior;
mod error;
pub mod hypotheses;
pub mod incremental;
pub mod mixture;
pub mod mlesac;
pub mod models;
pub mod orientation;
pub mod params;
pub mod priors;
pub mod refine;
pub mod selection;
pub mod synthetic;
pub mod trajectory;

pub use direction::OpenDirection;
pub use door_posterior::{DoorPosterior, Geometry};
pub use error::LearningError;
pub use incremental::IncrementalLearner;
pub use mlesac::{fit_model, fit_model_to_poses, ModelFit};
pub use models::{ArticulationModel, ModelKind};
pub use params::{FitParams, ParameterCount};
pub use priors::{DoorClass, Experience, ExperienceStore, PriorDecision};
pub use selection::{learn, learn_openings, learn_poses, learn_with_seeds, Candidate, Selection};
