//! A small XML writer for the export: elements with ordered attributes,
//! text and comments, indented by two spaces. Everything written is
//! escaped here, so callers pass plain text; line breaks and tabs in
//! attribute values become character references, which XML parsers keep
//! (they would fold literal ones to spaces).

use std::fmt::Write as _;

/// One piece of element content.
#[derive(Debug, Clone, PartialEq)]
pub enum XmlNode {
    Element(Element),
    Comment(String),
    Text(String),
}

/// An element with its attributes in the order they are written.
#[derive(Debug, Clone, PartialEq)]
pub struct Element {
    pub name: String,
    pub attributes: Vec<(String, String)>,
    pub children: Vec<XmlNode>,
}

impl Element {
    pub fn new(name: &str) -> Self {
        Element {
            name: name.to_string(),
            attributes: Vec::new(),
            children: Vec::new(),
        }
    }

    pub fn attr(mut self, name: &str, value: &str) -> Self {
        self.set(name, value);
        self
    }

    pub fn set(&mut self, name: &str, value: &str) {
        self.attributes.push((name.to_string(), value.to_string()));
    }

    pub fn push(&mut self, child: Element) {
        self.children.push(XmlNode::Element(child));
    }
}

/// Whether `name` is an XML name (element or attribute) without a
/// namespace prefix: a letter or `_` first, then letters, digits, `_`, `-`, `.`.
/// (ASCII only: every name XML allows beyond it is also refused here, never the reverse.)
pub fn is_xml_name(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
}

/// The first character XML 1.0 cannot hold at all, even escaped.
pub fn forbidden_char(text: &str) -> Option<char> {
    text.chars().find(|&c| {
        !matches!(c, '\t' | '\n' | '\r' | '\u{20}'..='\u{D7FF}' | '\u{E000}'..='\u{FFFD}' | '\u{10000}'..)
    })
}

/// A comment's text made valid XML: `--` cannot appear in a comment, nor
/// can a comment end with `-`. Returns the text and whether it changed.
pub fn comment_text(text: &str) -> (String, bool) {
    let mut out = text.replace("--", "- -");
    while out.contains("--") {
        out = out.replace("--", "- -");
    }
    if out.ends_with('-') {
        out.push(' ');
    }
    let changed = out != text;
    (out, changed)
}

/// `text` escaped for XML: as an attribute value when `attribute`, else as element
/// text; characters XML cannot hold become U+FFFD.
pub fn escaped(text: &str, attribute: bool) -> String {
    let mut out = String::with_capacity(text.len());
    escape(text, attribute, &mut out);
    out
}

fn escape(text: &str, attribute: bool, out: &mut String) {
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' if attribute => out.push_str("&quot;"),
            '\n' if attribute => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            '\t' if attribute => out.push_str("&#9;"),
            c if forbidden_char(c.encode_utf8(&mut [0; 4])).is_some() => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
}

/// The document: an XML declaration, then the root element.
pub fn render(root: &Element) -> String {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    element(root, 0, &mut out);
    out
}

fn element(e: &Element, depth: usize, out: &mut String) {
    let pad = "  ".repeat(depth);
    let _ = write!(out, "{pad}<{}", e.name);
    for (k, v) in &e.attributes {
        let _ = write!(out, " {k}=\"");
        escape(v, true, out);
        out.push('"');
    }
    match e.children.as_slice() {
        [] => out.push_str("/>\n"),
        [XmlNode::Text(text)] => {
            out.push('>');
            escape(text, false, out);
            let _ = writeln!(out, "</{}>", e.name);
        }
        children => {
            out.push_str(">\n");
            for child in children {
                match child {
                    XmlNode::Element(c) => element(c, depth + 1, out),
                    XmlNode::Comment(text) => {
                        let (text, _) = comment_text(text);
                        let _ = write!(out, "{pad}  <!--");
                        // Comments are not escaped: `&` and `<` stand as they are.
                        for c in text.chars() {
                            match c {
                                '\n' | '\r' => out.push(' '),
                                c if forbidden_char(c.encode_utf8(&mut [0; 4])).is_some() => {
                                    out.push('\u{FFFD}')
                                }
                                c => out.push(c),
                            }
                        }
                        out.push_str("-->\n");
                    }
                    XmlNode::Text(text) => {
                        out.push_str(&pad);
                        out.push_str("  ");
                        escape(text, false, out);
                        out.push('\n');
                    }
                }
            }
            let _ = writeln!(out, "{pad}</{}>", e.name);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_what_xml_needs_and_parses_back() {
        let mut root = Element::new("root").attr("a", "x < y && \"z\"\nnext\tcol");
        root.push(Element::new("Leaf").attr("code", "a > 1"));
        root.children.push(XmlNode::Comment("keep -- this-".into()));
        let mut described = Element::new("input_port").attr("name", "p");
        described.children.push(XmlNode::Text("<b> & c".into()));
        root.push(described);
        let xml = render(&root);
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let r = doc.root_element();
        assert_eq!(r.attribute("a"), Some("x < y && \"z\"\nnext\tcol"));
        let elements: Vec<_> = r.children().filter(|n| n.is_element()).collect();
        assert_eq!(elements[0].attribute("code"), Some("a > 1"));
        assert_eq!(elements[1].text(), Some("<b> & c"));
        let comment = r.children().find(|n| n.is_comment()).unwrap();
        assert_eq!(comment.text(), Some("keep - - this- "));
    }

    #[test]
    fn names_and_forbidden_characters() {
        assert!(is_xml_name("ReachIK"));
        assert!(is_xml_name("_skipIf"));
        assert!(!is_xml_name("2nd"));
        assert!(!is_xml_name("a b"));
        assert!(!is_xml_name("ns:x"));
        assert_eq!(forbidden_char("ok\n"), None);
        assert_eq!(forbidden_char("bell\u{7}"), Some('\u{7}'));
    }
}
