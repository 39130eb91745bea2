//! Brings a database written by an older schema up to [`SCHEMA_VERSION`]'s data: the
//! columns exist already (the schema adds them); this fills them in for older rows.
//!
//! Version 2 keeps a door's model as a posterior and an experience's door geometry. An
//! older door's posterior is the one of its stored model on its stored (last) trajectory;
//! an older experience's geometry is the one its stored selection decides on its points.
//! Both at the default noise of [`FitParams`], which is what the older versions fitted with
//! unless configured otherwise.

use super::schema::{mark_current, stored_version, SCHEMA_VERSION};
use super::{experiences, MapError, SemanticMap};
use crate::learning::priors::decided_geometry;
use crate::learning::{DoorPosterior, FitParams};

impl SemanticMap {
    /// Fills in what [`SCHEMA_VERSION`] added for rows of an older database, in one
    /// transaction; nothing to do for a current one. Returns the version it found.
    pub(super) fn migrate(&mut self) -> Result<i64, MapError> {
        let found = stored_version(&self.conn)?;
        if found >= SCHEMA_VERSION {
            return Ok(found);
        }
        let params = FitParams::default();
        let mut doors = self.doors()?;
        for door in &mut doors {
            if door.posterior.is_none() {
                door.posterior = door.model.and_then(|m| {
                    DoorPosterior::from_fit(&m, &door.trajectory, params.sigma, &door.normal())
                });
            }
        }
        let mut store = self.experiences()?;
        for e in &mut store.experiences {
            if e.geometry.is_none() {
                e.geometry = decided_geometry(&e.selection, &e.points, &params);
            }
        }
        let tx = self.conn.transaction()?;
        for door in &doors {
            super::doors::upsert_in(&tx, door)?;
        }
        experiences::replace_experiences_in(&tx, &store)?;
        mark_current(&tx)?;
        tx.commit()?;
        Ok(found)
    }
}
