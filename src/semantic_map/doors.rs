//! Door rows: insert or update, look up, and the two queries the robot needs —
//! the stored door nearest a coarse coordinate, and all doors of a class.

use nalgebra::Vector3;
use rusqlite::{params, OptionalExtension, Row, Transaction};

use super::record::{DoorRecord, HandlePose};
use super::{MapError, SemanticMap};
use crate::learning::{ArticulationModel, DoorClass, DoorPosterior, OpenDirection};

const COLUMNS: &str =
    "id, class, x, y, z, orientation, parameters, trajectory, opening, last_opened_unix, failures, self_closing, opens, posterior";

/// How many [`COLUMNS`] there are: a query's first extra column has this index.
fn column_count() -> usize {
    COLUMNS.split(',').count()
}

/// A row as stored, before its JSON columns are decoded.
struct RawDoor {
    id: String,
    class: String,
    position: [f64; 3],
    orientation: String,
    parameters: Option<String>,
    trajectory: String,
    opening: Option<f64>,
    last_opened_unix: Option<i64>,
    failures: i64,
    self_closing: Option<bool>,
    opens: Option<String>,
    posterior: Option<String>,
}

fn raw_from_row(row: &Row<'_>) -> rusqlite::Result<RawDoor> {
    Ok(RawDoor {
        id: row.get(0)?,
        class: row.get(1)?,
        position: [row.get(2)?, row.get(3)?, row.get(4)?],
        orientation: row.get(5)?,
        parameters: row.get(6)?,
        trajectory: row.get(7)?,
        opening: row.get(8)?,
        last_opened_unix: row.get(9)?,
        failures: row.get(10)?,
        self_closing: row.get(11)?,
        opens: row.get(12)?,
        posterior: row.get(13)?,
    })
}

fn decode(raw: RawDoor) -> Result<DoorRecord, MapError> {
    let class = DoorClass::from_name(&raw.class)
        .ok_or_else(|| MapError::UnknownClass(raw.class.clone()))?;
    let orientation: [f64; 4] = serde_json::from_str(&raw.orientation)?;
    let model: Option<ArticulationModel> = match raw.parameters {
        Some(text) => Some(serde_json::from_str(&text)?),
        None => None,
    };
    let trajectory: Vec<Vector3<f64>> = serde_json::from_str(&raw.trajectory)?;
    let posterior: Option<DoorPosterior> = match raw.posterior {
        Some(text) => Some(serde_json::from_str(&text)?),
        None => None,
    };
    let opens = match raw.opens {
        Some(name) => {
            Some(
                OpenDirection::from_name(&name).ok_or_else(|| MapError::InvalidRecord {
                    id: raw.id.clone(),
                    why: format!("opens is '{name}', not pull or push"),
                })?,
            )
        }
        None => None,
    };
    Ok(DoorRecord {
        id: raw.id,
        class,
        handle_pose: HandlePose {
            position: Vector3::from(raw.position),
            orientation,
        },
        model,
        trajectory,
        opening: raw.opening,
        last_opened_unix: raw.last_opened_unix,
        failures: u32::try_from(raw.failures).unwrap_or(u32::MAX),
        self_closing: raw.self_closing,
        opens,
        posterior,
    })
}

/// Checks a record before it is written: a name, a valid pose, finite numbers.
fn validate(door: &DoorRecord) -> Result<(), MapError> {
    let bad = |why: &str| {
        Err(MapError::InvalidRecord {
            id: door.id.clone(),
            why: why.into(),
        })
    };
    if door.id.trim().is_empty() {
        return bad("empty id");
    }
    if !door.handle_pose.is_valid() {
        return bad("handle pose is not finite or its quaternion is zero");
    }
    if door.model.is_some_and(|m| !m.is_finite()) {
        return bad("model parameters are not finite");
    }
    if door
        .trajectory
        .iter()
        .any(|p| !p.iter().all(|v| v.is_finite()))
    {
        return bad("trajectory is not finite");
    }
    if door.opening.is_some_and(|o| !o.is_finite()) {
        return bad("opening is not finite");
    }
    if door.posterior.as_ref().is_some_and(|p| {
        let n = p.mean.len();
        p.covariance.len() != n * n || !p.mean.iter().chain(&p.covariance).all(|v| v.is_finite())
    }) {
        return bad("model posterior is not finite or its covariance is not square");
    }
    Ok(())
}

/// Inserts or replaces one door inside an open transaction.
pub(super) fn upsert_in(tx: &Transaction<'_>, door: &DoorRecord) -> Result<(), MapError> {
    validate(door)?;
    let p = door.handle_pose.position;
    tx.execute(
        &format!(
            "INSERT OR REPLACE INTO doors ({COLUMNS}, model) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15)"
        ),
        params![
            door.id,
            door.class.name(),
            p.x,
            p.y,
            p.z,
            serde_json::to_string(&door.handle_pose.orientation)?,
            door.model.map(|m| serde_json::to_string(&m)).transpose()?,
            serde_json::to_string(&door.trajectory)?,
            door.opening,
            door.last_opened_unix,
            i64::from(door.failures),
            door.self_closing,
            door.opens.map(|o| o.name()),
            door.posterior.as_ref().map(serde_json::to_string).transpose()?,
            door.model.map(|m| m.kind().name()),
        ],
    )?;
    Ok(())
}

impl SemanticMap {
    /// Inserts a door or replaces the stored one of the same id (one transaction).
    pub fn upsert_door(&mut self, door: &DoorRecord) -> Result<(), MapError> {
        let tx = self.conn.transaction()?;
        upsert_in(&tx, door)?;
        tx.commit()?;
        Ok(())
    }

    /// The door of an id.
    pub fn door(&self, id: &str) -> Result<Option<DoorRecord>, MapError> {
        let raw = self
            .conn
            .query_row(
                &format!("SELECT {COLUMNS} FROM doors WHERE id = ?1"),
                [id],
                raw_from_row,
            )
            .optional()?;
        raw.map(decode).transpose()
    }

    /// Every door, by id.
    pub fn doors(&self) -> Result<Vec<DoorRecord>, MapError> {
        let mut stmt = self
            .conn
            .prepare(&format!("SELECT {COLUMNS} FROM doors ORDER BY id"))?;
        let raws = stmt
            .query_map([], raw_from_row)?
            .collect::<Result<Vec<_>, _>>()?;
        raws.into_iter().map(decode).collect()
    }

    /// Every door of a class, by id.
    pub fn doors_of_class(&self, class: DoorClass) -> Result<Vec<DoorRecord>, MapError> {
        let mut stmt = self.conn.prepare(&format!(
            "SELECT {COLUMNS} FROM doors WHERE class = ?1 ORDER BY id"
        ))?;
        let raws = stmt
            .query_map([class.name()], raw_from_row)?
            .collect::<Result<Vec<_>, _>>()?;
        raws.into_iter().map(decode).collect()
    }

    /// The stored door whose handle is nearest to a coarse coordinate (thesis 6.9,
    /// step 1), optionally only of one class, with its distance in metres.
    pub fn nearest_door(
        &self,
        point: &Vector3<f64>,
        class: Option<DoorClass>,
    ) -> Result<Option<(DoorRecord, f64)>, MapError> {
        if !point.iter().all(|v| v.is_finite()) {
            return Err(MapError::InvalidRecord {
                id: "<query>".into(),
                why: "query point is not finite".into(),
            });
        }
        let sql = format!(
            "SELECT {COLUMNS}, (x - ?1) * (x - ?1) + (y - ?2) * (y - ?2) + (z - ?3) * (z - ?3) AS d2 \
             FROM doors WHERE ?4 IS NULL OR class = ?4 ORDER BY d2, id LIMIT 1"
        );
        let raw = self
            .conn
            .query_row(
                &sql,
                params![point.x, point.y, point.z, class.map(|c| c.name())],
                |row| Ok((raw_from_row(row)?, row.get::<_, f64>(column_count())?)),
            )
            .optional()?;
        raw.map(|(r, d2)| decode(r).map(|d| (d, d2.sqrt())))
            .transpose()
    }

    /// Records a successful opening: model, trajectory, opening reached, time
    /// (one transaction).
    pub fn record_opening(
        &mut self,
        id: &str,
        model: Option<ArticulationModel>,
        trajectory: &[Vector3<f64>],
        opening: Option<f64>,
        when_unix: i64,
    ) -> Result<(), MapError> {
        let mut door = self
            .door(id)?
            .ok_or_else(|| MapError::NoSuchDoor(id.into()))?;
        door.model = model;
        door.trajectory = trajectory.to_vec();
        door.opening = opening;
        door.last_opened_unix = Some(when_unix);
        self.upsert_door(&door)
    }

    /// Counts one more failed attempt (one statement, atomic).
    pub fn record_failure(&mut self, id: &str) -> Result<u32, MapError> {
        let changed = self.conn.execute(
            "UPDATE doors SET failures = failures + 1 WHERE id = ?1",
            [id],
        )?;
        if changed == 0 {
            return Err(MapError::NoSuchDoor(id.into()));
        }
        Ok(self.door(id)?.map_or(0, |d| d.failures))
    }

    /// Deletes a door; `false` if there was none.
    pub fn remove_door(&mut self, id: &str) -> Result<bool, MapError> {
        Ok(self.conn.execute("DELETE FROM doors WHERE id = ?1", [id])? > 0)
    }

    /// Writes several doors and a meta value in one transaction: all or nothing.
    pub fn upsert_doors_atomically(
        &mut self,
        doors: &[DoorRecord],
        meta: Option<(&str, &str)>,
    ) -> Result<(), MapError> {
        let tx = self.conn.transaction()?;
        for door in doors {
            upsert_in(&tx, door)?;
        }
        if let Some((key, value)) = meta {
            tx.execute(
                "INSERT OR REPLACE INTO meta(key, value) VALUES (?1, ?2)",
                params![key, value],
            )?;
        }
        tx.commit()?;
        Ok(())
    }
}
