//! A small tolerant XML reader: elements, attributes, text, CDATA and entity references; it
//! skips declarations, processing instructions and comments.

use crate::error::{Error, Location, Result};

/// One XML element.
#[derive(Debug, Clone, Default)]
pub(super) struct Node {
    /// Element name.
    pub(super) name: String,
    /// Attributes (entities decoded), in file order.
    pub(super) attrs: Vec<(String, String)>,
    /// Child elements.
    pub(super) children: Vec<Node>,
    /// Text content (entities decoded, CDATA included).
    pub(super) text: String,
    /// 1-based line of the start tag.
    pub(super) line: usize,
}

impl Node {
    /// The value of attribute `key`.
    pub(super) fn attr(&self, key: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }
}

const MAX_DEPTH: usize = 32;

struct XmlParser<'a> {
    s: &'a str,
    at: usize,
    source_name: &'a str,
    line_at: usize,
    line: usize,
}

impl<'a> XmlParser<'a> {
    fn line(&mut self) -> usize {
        let upto = self.at.min(self.s.len());
        if upto < self.line_at {
            self.line_at = 0;
            self.line = 1;
        }
        self.line += self.s.as_bytes()[self.line_at..upto].iter().filter(|&&b| b == b'\n').count();
        self.line_at = upto;
        self.line
    }

    fn err(&mut self, expected: &str, found: impl Into<String>) -> Error {
        let line = self.line();
        Error::malformed(self.source_name, Location::Line(line), expected, found)
    }

    fn rest(&self) -> &'a str {
        self.s.get(self.at..).unwrap_or("")
    }

    fn found(&self) -> String {
        let r = self.rest();
        if r.is_empty() {
            "end of input".into()
        } else {
            format!("'{}'", r.chars().take(30).collect::<String>())
        }
    }

    fn skip_ws(&mut self) {
        let r = self.rest();
        self.at += r.len() - r.trim_start().len();
    }

    /// Skips to just after `end`, or errors naming `what`.
    fn skip_past(&mut self, end: &str, what: &str) -> Result<()> {
        match self.rest().find(end) {
            Some(i) => {
                self.at += i + end.len();
                Ok(())
            }
            None => Err(self.err(&format!("'{end}' closing {what}"), "end of input")),
        }
    }

    /// Skips white space, declarations, processing instructions and comments.
    fn skip_misc(&mut self) -> Result<()> {
        loop {
            self.skip_ws();
            let r = self.rest();
            if r.starts_with("<?") {
                self.skip_past("?>", "a processing instruction")?;
            } else if r.starts_with("<!--") {
                self.skip_past("-->", "a comment")?;
            } else if r.starts_with("<!") && !r.starts_with("<![CDATA[") {
                self.skip_past(">", "a declaration")?;
            } else {
                return Ok(());
            }
        }
    }

    fn name(&mut self) -> Result<String> {
        let r = self.rest();
        let len = r.find(|c: char| c.is_whitespace() || c == '>' || c == '/' || c == '=').unwrap_or(r.len());
        if len == 0 {
            return Err(self.err("a name", self.found()));
        }
        self.at += len;
        Ok(r[..len].to_string())
    }

    fn element(&mut self, depth: usize) -> Result<Node> {
        if depth > MAX_DEPTH {
            return Err(self.err(&format!("at most {MAX_DEPTH} nested elements"), "deeper nesting"));
        }
        if !self.rest().starts_with('<') {
            return Err(self.err("an element '<…>'", self.found()));
        }
        self.at += 1;
        let line = self.line();
        let mut node = Node { name: self.name()?, line, ..Node::default() };
        loop {
            self.skip_ws();
            let r = self.rest();
            if r.starts_with("/>") {
                self.at += 2;
                return Ok(node);
            }
            if r.starts_with('>') {
                self.at += 1;
                break;
            }
            let key = self.name()?;
            self.skip_ws();
            if !self.rest().starts_with('=') {
                return Err(self.err(&format!("'=' after attribute {key} of <{}>", node.name), self.found()));
            }
            self.at += 1;
            self.skip_ws();
            let value = self.quoted(&key)?;
            node.attrs.push((key, value));
        }
        self.content(&mut node, depth)?;
        Ok(node)
    }

    fn quoted(&mut self, key: &str) -> Result<String> {
        let r = self.rest();
        let Some(q) = r.chars().next().filter(|&c| c == '"' || c == '\'') else {
            return Err(self.err(&format!("a quoted value for attribute {key}"), self.found()));
        };
        let Some(end) = r[1..].find(q) else {
            return Err(self.err(&format!("the closing quote of attribute {key}"), "end of input"));
        };
        let raw = &r[1..1 + end];
        self.at += end + 2;
        self.decode(raw)
    }

    fn content(&mut self, node: &mut Node, depth: usize) -> Result<()> {
        loop {
            let r = self.rest();
            let Some(lt) = r.find('<') else {
                self.at = self.s.len();
                return Err(self.err(&format!("</{}>", node.name), "end of input"));
            };
            let text = self.decode(&r[..lt])?;
            node.text.push_str(&text);
            self.at += lt;
            let r = self.rest();
            if let Some(after) = r.strip_prefix("</") {
                let Some(len) = after.find('>') else {
                    self.at = self.s.len();
                    return Err(self.err(&format!("'>' closing </{}", node.name), "end of input"));
                };
                let closing = after[..len].trim();
                if closing != node.name {
                    return Err(self.err(&format!("</{}>", node.name), format!("</{closing}>")));
                }
                self.at += 2 + len + 1;
                return Ok(());
            } else if r.starts_with("<!--") {
                self.skip_past("-->", "a comment")?;
            } else if let Some(cdata) = r.strip_prefix("<![CDATA[") {
                let Some(end) = cdata.find("]]>") else {
                    return Err(self.err("']]>' closing CDATA", "end of input"));
                };
                node.text.push_str(&cdata[..end]);
                self.at += 9 + end + 3;
            } else if r.starts_with("<?") {
                self.skip_past("?>", "a processing instruction")?;
            } else {
                let child = self.element(depth + 1)?;
                node.children.push(child);
            }
        }
    }

    /// Decodes entity and character references.
    fn decode(&mut self, raw: &str) -> Result<String> {
        if !raw.contains('&') {
            return Ok(raw.to_string());
        }
        let mut out = String::with_capacity(raw.len());
        let mut rest = raw;
        while let Some(amp) = rest.find('&') {
            out.push_str(&rest[..amp]);
            let after = &rest[amp + 1..];
            let Some(semi) = after.find(';').filter(|&s| s <= 10) else {
                return Err(self.err("an entity like &amp;", format!("'&{}'", after.chars().take(10).collect::<String>())));
            };
            let entity = &after[..semi];
            let c = match entity {
                "amp" => Some('&'),
                "lt" => Some('<'),
                "gt" => Some('>'),
                "quot" => Some('"'),
                "apos" => Some('\''),
                e if e.starts_with("#x") => u32::from_str_radix(&e[2..], 16).ok().and_then(char::from_u32),
                e if e.starts_with('#') => e[1..].parse().ok().and_then(char::from_u32),
                _ => None,
            };
            let Some(c) = c else {
                return Err(self.err("a known entity (&amp; &lt; &gt; &quot; &apos; &#…;)", format!("'&{entity};'")));
            };
            out.push(c);
            rest = &after[semi + 1..];
        }
        out.push_str(rest);
        Ok(out)
    }
}

pub(super) fn parse_xml(bytes: &[u8], source_name: &str) -> Result<Node> {
    let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
    let s = std::str::from_utf8(bytes)
        .map_err(|e| Error::malformed(source_name, Location::Byte(e.valid_up_to() as u64), "UTF-8 XML text", "non-UTF-8 bytes"))?;
    let mut p = XmlParser { s, at: 0, source_name, line_at: 0, line: 1 };
    p.skip_misc()?;
    if p.rest().is_empty() {
        return Err(p.err("a <Model> element", "an empty document"));
    }
    let root = p.element(0)?;
    p.skip_misc()?;
    if !p.rest().is_empty() {
        return Err(p.err("the end of the document after </Model>", p.found()));
    }
    Ok(root)
}
