//! What a YAML file says that its parsed nodes no longer show: comments,
//! and anchors with their aliases (expanded into copies by the parser).
//! Writers that convert a file (the XML export) use this to carry or
//! report them.

use saphyr_parser::{Event, Parser, ScalarStyle};

use super::node::Mark;

/// One `# comment`: where its `#` is and the text after it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Comment {
    pub mark: Mark,
    pub text: String,
    /// Nothing but whitespace before the `#` on its line.
    pub own_line: bool,
}

/// Comments and aliases of one YAML text.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct SourceNotes {
    pub comments: Vec<Comment>,
    /// Where an alias (`*name`) repeats an anchored node.
    pub aliases: Vec<Mark>,
}

/// Scans a YAML text. A `#` starts a comment at the start of a line or
/// after whitespace, outside every scalar (quoted, plain or block); scalar
/// extents come from the parser, so `'a # b'` and block text stay text.
/// A text that does not parse gives what was found before the error.
pub fn source_notes(text: &str) -> SourceNotes {
    let mut notes = SourceNotes::default();
    let chars: Vec<char> = text.chars().collect();
    // Character ranges [start, end) of every scalar.
    let mut scalars: Vec<(usize, usize)> = Vec::new();
    for item in Parser::new_from_str(text) {
        let Ok((event, span)) = item else { break };
        match event {
            Event::Scalar(_, style, ..) => {
                let start = span.start.index();
                // The parser's span of a quoted scalar runs on to the end of
                // its line, over a comment after it: find the closing quote.
                let end = match style {
                    ScalarStyle::SingleQuoted => quoted_end(&chars, start, '\''),
                    ScalarStyle::DoubleQuoted => quoted_end(&chars, start, '"'),
                    _ => span.end.index(),
                };
                scalars.push((start, end));
            }
            Event::Alias(_) => notes.aliases.push(Mark {
                line: span.start.line(),
                col: span.start.col() + 1,
            }),
            _ => {}
        }
    }
    scalars.sort_unstable();
    let inside = |i: usize| {
        let k = scalars.partition_point(|(start, _)| *start <= i);
        k > 0 && i < scalars[k - 1].1
    };
    let (mut line, mut col) = (1usize, 1usize);
    let mut line_blank = true;
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        if c == '\n' {
            line += 1;
            col = 1;
            line_blank = true;
            i += 1;
            continue;
        }
        let after_space = i == 0 || chars[i - 1].is_whitespace();
        if c == '#' && after_space && !inside(i) {
            let end = chars[i..]
                .iter()
                .position(|&c| c == '\n')
                .map_or(chars.len(), |n| i + n);
            let body: String = chars[i + 1..end].iter().collect();
            notes.comments.push(Comment {
                mark: Mark { line, col },
                text: body.trim_end_matches('\r').to_string(),
                own_line: line_blank,
            });
            col += end - i;
            i = end;
            continue;
        }
        if !c.is_whitespace() {
            line_blank = false;
        }
        col += 1;
        i += 1;
    }
    notes
}

/// The index after the quote closing the scalar that opens at `start`:
/// `''` is a quote inside single quotes, `\\"` one inside double quotes.
fn quoted_end(chars: &[char], start: usize, quote: char) -> usize {
    let mut i = start + 1;
    while i < chars.len() {
        match chars[i] {
            '\\' if quote == '"' => i += 2,
            c if c == quote => {
                if quote == '\'' && chars.get(i + 1) == Some(&'\'') {
                    i += 2;
                } else {
                    return i + 1;
                }
            }
            _ => i += 1,
        }
    }
    chars.len()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_comments_outside_scalars() {
        let text = "# head\na: 'x # not' # tail\nb: |\n  block # text\nc: d#e\n  # own\nd: \"q\n  # in quotes\"\n";
        let notes = source_notes(text);
        let found: Vec<(usize, &str, bool)> = notes
            .comments
            .iter()
            .map(|c| (c.mark.line, c.text.as_str(), c.own_line))
            .collect();
        assert_eq!(
            found,
            vec![(1, " head", true), (2, " tail", false), (6, " own", true)]
        );
        assert_eq!(notes.comments[1].mark.col, 14);
    }

    #[test]
    fn finds_aliases() {
        let notes = source_notes("a: &x {k: 1}\nb: *x\n");
        assert_eq!(notes.aliases, vec![Mark { line: 2, col: 4 }]);
    }
}
