//! Import and export of the whole map as a YAML document, for people.

use std::path::Path;

use super::doors::upsert_in;
use super::experiences::replace_experiences_in;
use super::record::MapDocument;
use super::{MapError, SemanticMap};

impl SemanticMap {
    /// Every door and experience.
    pub fn export_document(&self) -> Result<MapDocument, MapError> {
        Ok(MapDocument {
            doors: self.doors()?,
            experiences: self.experiences()?.experiences,
        })
    }

    /// The map as YAML.
    pub fn export_yaml(&self) -> Result<String, MapError> {
        serde_saphyr::to_string(&self.export_document()?).map_err(|e| MapError::Yaml(e.to_string()))
    }

    /// Writes the map to a YAML file.
    pub fn export_yaml_file(&self, path: &Path) -> Result<(), MapError> {
        std::fs::write(path, self.export_yaml()?).map_err(|source| MapError::Io {
            path: path.display().to_string(),
            source,
        })
    }

    /// Imports a document in one transaction: its doors are inserted or replace
    /// doors of the same id; its experiences, when it has any, replace the store.
    pub fn import_document(&mut self, doc: &MapDocument) -> Result<(), MapError> {
        let tx = self.conn.transaction()?;
        for door in &doc.doors {
            upsert_in(&tx, door)?;
        }
        if !doc.experiences.is_empty() {
            replace_experiences_in(
                &tx,
                &crate::learning::ExperienceStore {
                    experiences: doc.experiences.clone(),
                },
            )?;
        }
        tx.commit()?;
        Ok(())
    }

    /// Imports YAML text (see [`SemanticMap::import_document`]).
    pub fn import_yaml(&mut self, text: &str) -> Result<(), MapError> {
        let doc: MapDocument =
            serde_saphyr::from_str(text).map_err(|e| MapError::Yaml(e.to_string()))?;
        self.import_document(&doc)
    }

    /// Imports a YAML file.
    pub fn import_yaml_file(&mut self, path: &Path) -> Result<(), MapError> {
        let text = std::fs::read_to_string(path).map_err(|source| MapError::Io {
            path: path.display().to_string(),
            source,
        })?;
        self.import_yaml(&text)
    }
}
