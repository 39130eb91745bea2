//! Load-time errors with `file:line:column`.

use std::fmt;

use crate::bt::yaml::Mark;

/// One problem in a tree file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LoadError {
    pub file: String,
    pub mark: Mark,
    pub message: String,
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.mark.line == 0 {
            write!(f, "{}: {}", self.file, self.message)
        } else {
            write!(
                f,
                "{}:{}:{}: {}",
                self.file, self.mark.line, self.mark.col, self.message
            )
        }
    }
}

/// Every problem found in one load, in file order.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LoadErrors(pub Vec<LoadError>);

impl fmt::Display for LoadErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, e) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{e}")?;
        }
        Ok(())
    }
}

impl std::error::Error for LoadErrors {}

/// Collects errors while loading continues, so one run reports them all.
#[derive(Debug, Default)]
pub struct Diagnostics {
    pub errors: Vec<LoadError>,
}

impl Diagnostics {
    pub fn error(&mut self, file: &str, mark: Mark, message: impl Into<String>) {
        self.errors.push(LoadError {
            file: file.to_string(),
            mark,
            message: message.into(),
        });
    }

    pub fn into_result<T>(mut self, value: T) -> Result<T, LoadErrors> {
        if self.errors.is_empty() {
            Ok(value)
        } else {
            self.errors
                .sort_by(|a, b| (&a.file, a.mark).cmp(&(&b.file, b.mark)));
            self.errors.dedup();
            Err(LoadErrors(self.errors))
        }
    }
}

/// "did you mean" for a misspelt name: among candidates that are a few edits
/// away, share a prefix of four letters, or are similar by Jaro-Winkler (which
/// rewards a shared prefix), the most similar one.
pub fn suggest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let lower = name.to_lowercase();
    candidates
        .into_iter()
        .filter_map(|c| {
            let other = c.to_lowercase();
            let similarity = strsim::jaro_winkler(&lower, &other);
            let few_edits =
                strsim::damerau_levenshtein(&lower, &other) <= (other.chars().count() / 3).max(2);
            let prefix = lower
                .chars()
                .zip(other.chars())
                .take_while(|(a, b)| a == b)
                .count();
            let eligible = few_edits || prefix >= 4 || similarity >= 0.8;
            eligible.then_some((similarity + if few_edits { 1.0 } else { 0.0 }, c))
        })
        .max_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, c)| c)
}

/// `" (did you mean 'X'?)"` or nothing.
pub fn did_you_mean<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    suggest(name, candidates)
        .map(|s| format!(" (did you mean '{s}'?)"))
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions() {
        let kinds = ["OpenWithTSR", "Sequence", "Fallback"];
        assert_eq!(suggest("Sequense", kinds), Some("Sequence"));
        assert_eq!(suggest("OpenWithTsr", kinds), Some("OpenWithTSR"));
        assert_eq!(suggest("OpenTheDoorPlease", kinds), Some("OpenWithTSR"));
        assert_eq!(suggest("Zzzzzzzzzz", kinds), None);
    }
}
