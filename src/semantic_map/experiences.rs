//! The experience store of priors (thesis 6.7) kept in the map database.

use nalgebra::Vector3;
use rusqlite::{params, Transaction};

use super::{MapError, SemanticMap};
use crate::learning::{
    DoorClass, Experience, ExperienceStore, FitParams, PriorDecision, Selection,
};

pub(super) fn replace_experiences_in(
    tx: &Transaction<'_>,
    store: &ExperienceStore,
) -> Result<(), MapError> {
    tx.execute("DELETE FROM experiences", [])?;
    for e in &store.experiences {
        if e.points.iter().any(|p| !p.iter().all(|v| v.is_finite())) {
            return Err(MapError::InvalidRecord {
                id: format!("experience of {}", e.class.name()),
                why: "points are not finite".into(),
            });
        }
        tx.execute(
            "INSERT INTO experiences (class, openings, points, selection, opening_starts, geometry) \
             VALUES (?1, ?2, ?3, ?4, ?5, ?6)",
            params![
                e.class.name(),
                e.openings as i64,
                serde_json::to_string(&e.points)?,
                serde_json::to_string(&e.selection)?,
                serde_json::to_string(&e.opening_starts)?,
                e.geometry.as_ref().map(serde_json::to_string).transpose()?,
            ],
        )?;
    }
    Ok(())
}

impl SemanticMap {
    /// The whole experience store, in insertion order.
    pub fn experiences(&self) -> Result<ExperienceStore, MapError> {
        let mut stmt = self.conn.prepare(
            "SELECT class, openings, points, selection, opening_starts, geometry \
                 FROM experiences ORDER BY id",
        )?;
        let rows = stmt
            .query_map([], |r| {
                Ok((
                    r.get::<_, String>(0)?,
                    r.get::<_, i64>(1)?,
                    r.get::<_, String>(2)?,
                    r.get::<_, String>(3)?,
                    r.get::<_, Option<String>>(4)?,
                    r.get::<_, Option<String>>(5)?,
                ))
            })?
            .collect::<Result<Vec<_>, _>>()?;
        let mut experiences = Vec::with_capacity(rows.len());
        for (class, openings, points, selection, starts, geometry) in rows {
            let class = DoorClass::from_name(&class).ok_or(MapError::UnknownClass(class))?;
            let points: Vec<Vector3<f64>> = serde_json::from_str(&points)?;
            let selection: Selection = serde_json::from_str(&selection)?;
            let opening_starts: Vec<usize> = match starts {
                Some(text) => serde_json::from_str(&text)?,
                None => Vec::new(),
            };
            let geometry = match geometry {
                Some(text) => Some(serde_json::from_str(&text)?),
                None => None,
            };
            experiences.push(Experience {
                class,
                points,
                openings: usize::try_from(openings).unwrap_or(0),
                opening_starts,
                selection,
                geometry,
            });
        }
        Ok(ExperienceStore { experiences })
    }

    /// Replaces the experience store (one transaction).
    pub fn save_experiences(&mut self, store: &ExperienceStore) -> Result<(), MapError> {
        let tx = self.conn.transaction()?;
        replace_experiences_in(&tx, store)?;
        tx.commit()?;
        Ok(())
    }

    /// Algorithm 6.2 on the stored experiences for a finished opening (points in
    /// the handle frame), saved in one transaction.
    pub fn learn_experience(
        &mut self,
        class: DoorClass,
        points: &[Vector3<f64>],
        params: &FitParams,
    ) -> Result<PriorDecision, anyhow::Error> {
        let mut store = self.experiences()?;
        let (_, decision) = store.add(class, points, params)?;
        self.save_experiences(&store)?;
        Ok(decision)
    }
}
