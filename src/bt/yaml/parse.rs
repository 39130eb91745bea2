//! Builds [`YamlNode`] trees from saphyr-parser's event stream, which carries
//! the span of every event (serde-based YAML crates drop node positions).

use std::collections::HashMap;

use saphyr_parser::{Event, Parser, ScalarStyle, Span};

use super::node::{Mark, YamlKind, YamlNode};

/// A YAML syntax error with its position.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{mark}: {message}")]
pub struct YamlSyntaxError {
    pub mark: Mark,
    pub message: String,
}

/// Nodes larger than this many events are refused, so a hostile file with
/// alias bombs cannot exhaust memory.
const MAX_NODES: usize = 1_000_000;

fn mark_of(span: &Span) -> Mark {
    Mark {
        line: span.start.line(),
        col: span.start.col() + 1,
    }
}

enum Frame {
    Seq(Vec<YamlNode>, Mark, usize),
    Map(Vec<(YamlNode, YamlNode)>, Option<YamlNode>, Mark, usize),
}

/// Parses every document of a YAML stream.
pub fn parse_documents(text: &str) -> Result<Vec<YamlNode>, YamlSyntaxError> {
    let mut docs = Vec::new();
    let mut stack: Vec<Frame> = Vec::new();
    let mut anchors: HashMap<usize, YamlNode> = HashMap::new();
    let mut count = 0usize;
    for item in Parser::new_from_str(text) {
        let (event, span) = item.map_err(|e| YamlSyntaxError {
            mark: Mark {
                line: e.marker().line(),
                col: e.marker().col() + 1,
            },
            message: e.info().to_string(),
        })?;
        let mark = mark_of(&span);
        let finished: Option<(YamlNode, usize)> = match event {
            Event::Scalar(text, style, anchor, _tag) => Some((
                YamlNode {
                    kind: YamlKind::Scalar {
                        text: text.into_owned(),
                        plain: matches!(style, ScalarStyle::Plain),
                    },
                    mark,
                },
                anchor,
            )),
            Event::SequenceStart(anchor, _) => {
                stack.push(Frame::Seq(Vec::new(), mark, anchor));
                None
            }
            Event::MappingStart(anchor, _) => {
                stack.push(Frame::Map(Vec::new(), None, mark, anchor));
                None
            }
            Event::SequenceEnd => match stack.pop() {
                Some(Frame::Seq(items, m, anchor)) => Some((
                    YamlNode {
                        kind: YamlKind::Seq(items),
                        mark: m,
                    },
                    anchor,
                )),
                _ => return Err(unbalanced(mark)),
            },
            Event::MappingEnd => match stack.pop() {
                Some(Frame::Map(entries, None, m, anchor)) => Some((
                    YamlNode {
                        kind: YamlKind::Map(entries),
                        mark: m,
                    },
                    anchor,
                )),
                _ => return Err(unbalanced(mark)),
            },
            Event::Alias(id) => match anchors.get(&id) {
                Some(node) => {
                    count += count_nodes(node);
                    let mut node = node.clone();
                    node.mark = mark;
                    Some((node, 0))
                }
                None => {
                    return Err(YamlSyntaxError {
                        mark,
                        message: "alias to an unknown anchor".into(),
                    })
                }
            },
            Event::StreamStart
            | Event::StreamEnd
            | Event::DocumentStart(_)
            | Event::DocumentEnd
            | Event::Nothing => None,
        };
        let Some((node, anchor)) = finished else {
            continue;
        };
        count += 1;
        if count > MAX_NODES {
            return Err(YamlSyntaxError {
                mark,
                message: format!("document too large (more than {MAX_NODES} nodes)"),
            });
        }
        if anchor != 0 {
            anchors.insert(anchor, node.clone());
        }
        match stack.last_mut() {
            None => docs.push(node),
            Some(Frame::Seq(items, _, _)) => items.push(node),
            Some(Frame::Map(entries, pending, _, _)) => match pending.take() {
                None => *pending = Some(node),
                Some(key) => entries.push((key, node)),
            },
        }
    }
    if !stack.is_empty() {
        return Err(unbalanced(Mark::default()));
    }
    Ok(docs)
}

fn unbalanced(mark: Mark) -> YamlSyntaxError {
    YamlSyntaxError {
        mark,
        message: "unbalanced YAML structure".into(),
    }
}

fn count_nodes(node: &YamlNode) -> usize {
    match &node.kind {
        YamlKind::Scalar { .. } => 1,
        YamlKind::Seq(items) => 1 + items.iter().map(count_nodes).sum::<usize>(),
        YamlKind::Map(entries) => {
            1 + entries
                .iter()
                .map(|(k, v)| count_nodes(k) + count_nodes(v))
                .sum::<usize>()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_are_one_based() {
        let docs = parse_documents("a:\n  b: [1, 'x']\n").unwrap();
        let a = docs[0].get("a").unwrap();
        assert_eq!(a.mark, Mark { line: 2, col: 3 });
        let b = a.get("b").unwrap().as_seq().unwrap();
        assert_eq!(b[1].mark, Mark { line: 2, col: 10 });
        assert_eq!(
            b[1].kind,
            YamlKind::Scalar {
                text: "x".into(),
                plain: false
            }
        );
    }

    #[test]
    fn syntax_errors_have_positions() {
        let err = parse_documents("a: [1, 2\nb: 3\n").unwrap_err();
        assert!(err.mark.line >= 1, "{err}");
    }

    #[test]
    fn aliases_are_expanded() {
        let docs = parse_documents("a: &x {k: 1}\nb: *x\n").unwrap();
        assert_eq!(
            docs[0].get("b").unwrap().get("k").unwrap().as_str(),
            Some("1")
        );
    }
}
