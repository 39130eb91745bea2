//! Reading detections from files: YOLO text labels (`<class> <cx> <cy> <w> <h> [score]`,
//! normalised to `[0, 1]`, one box a line; the DoorDetect dataset's format) and JSON
//! (a list of [`Detection`]s, or an object with a `detections` list, as `jamb detect` prints).

use std::path::Path;

use super::detection::{BoundingBox, Detection};
use super::error::{PerceptionError, Result};

/// Parses YOLO label text for an image of `width × height` pixels. A missing score is 1.
/// Errors name the line: wrong field count, unparsable numbers, unknown class index.
pub fn parse_yolo_labels(
    text: &str,
    width: f64,
    height: f64,
    classes: &[String],
    name: &str,
) -> Result<Vec<Detection>> {
    let mut out = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let err = |reason: String| PerceptionError::Parse {
            path: name.to_string(),
            line: n + 1,
            reason,
        };
        let fields: Vec<&str> = line.split_whitespace().collect();
        if fields.len() != 5 && fields.len() != 6 {
            return Err(err(format!(
                "expected `class cx cy w h [score]`, got {} fields",
                fields.len()
            )));
        }
        let class_id: usize = fields[0]
            .parse()
            .map_err(|_| err(format!("class `{}` is not an index", fields[0])))?;
        let class = classes.get(class_id).ok_or_else(|| {
            err(format!(
                "class {class_id} out of range ({} classes)",
                classes.len()
            ))
        })?;
        let mut v = [0f64; 5];
        for (slot, f) in v.iter_mut().zip(&fields[1..]) {
            *slot = f
                .parse()
                .ok()
                .filter(|x: &f64| x.is_finite())
                .ok_or_else(|| err(format!("`{f}` is not a finite number")))?;
        }
        let score = if fields.len() == 6 { v[4] } else { 1.0 };
        out.push(Detection {
            class_id,
            class: class.clone(),
            score,
            bbox: BoundingBox::from_center(
                v[0] * width,
                v[1] * height,
                v[2] * width,
                v[3] * height,
            ),
        });
    }
    Ok(out)
}

/// Parses detections from JSON.
pub fn parse_json_detections(text: &str, name: &str) -> Result<Vec<Detection>> {
    #[derive(serde::Deserialize)]
    #[serde(untagged)]
    enum Doc {
        List(Vec<Detection>),
        Wrapped { detections: Vec<Detection> },
    }
    let doc: Doc = serde_json::from_str(text).map_err(|e| PerceptionError::Parse {
        path: name.to_string(),
        line: e.line(),
        reason: e.to_string(),
    })?;
    Ok(match doc {
        Doc::List(d) | Doc::Wrapped { detections: d } => d,
    })
}

/// Reads a boxes file, choosing the format by extension (`.json`, otherwise YOLO text).
pub fn read_boxes_file(
    path: &Path,
    width: f64,
    height: f64,
    classes: &[String],
) -> Result<Vec<Detection>> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| PerceptionError::Io {
        path: name.clone(),
        source,
    })?;
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"))
    {
        parse_json_detections(&text, &name)
    } else {
        parse_yolo_labels(&text, width, height, classes, &name)
    }
}
