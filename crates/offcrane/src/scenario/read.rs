//! Reading a scenario file: the file limits, TOML parsing into the raw
//! structs of [`super::raw`], and the [`Index`] of key paths and lines that
//! error messages use.

use std::ops::Range;
use std::path::Path;

use serde::de::DeserializeOwned;
use toml::de::{DeTable, DeValue};

use super::ScenarioError;

/// Largest scenario file read, in bytes: 4 MiB (scenario files are a few
/// kB). A larger file is refused without being read further.
pub const MAX_FILE_BYTES: u64 = 4 * 1024 * 1024;

/// What a file that is not a regular file is, for a message.
fn file_type_name(meta: &std::fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_dir() {
        return "a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt as _;
        if t.is_fifo() {
            return "a named pipe (FIFO)";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    "not a file"
}

/// Reads a scenario file: a regular file (a symbolic link to one is
/// followed) of at most [`MAX_FILE_BYTES`], in UTF-8. A device, pipe,
/// socket or folder is refused before it is opened, so that neither
/// `/dev/zero` nor a FIFO is read from. `what` names the file in the
/// message ("case file", "crane file").
pub fn read_text(path: &Path, what: &str) -> Result<String, ScenarioError> {
    use std::io::Read as _;
    let err = |reason: String| ScenarioError {
        file: path.to_path_buf(),
        field: None,
        line: None,
        message: format!("cannot read {what} {}: {reason}", path.display()),
    };
    let meta = std::fs::metadata(path).map_err(|e| err(e.to_string()))?;
    if !meta.is_file() {
        return Err(err(format!("it is {}, not a regular file", file_type_name(&meta))));
    }
    let too_large = || {
        err(format!(
            "larger than the limit of {} MiB ({MAX_FILE_BYTES} bytes) for a scenario file",
            MAX_FILE_BYTES / (1024 * 1024)
        ))
    };
    if meta.len() > MAX_FILE_BYTES {
        return Err(too_large());
    }
    let file = std::fs::File::open(path).map_err(|e| err(e.to_string()))?;
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes).map_err(|e| err(e.to_string()))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(too_large());
    }
    String::from_utf8(bytes)
        .map_err(|e| err(format!("not UTF-8 text (invalid byte at offset {})", e.utf8_error().valid_up_to())))
}

/// One key or array element of a parsed document: its dotted path, the span
/// of its key (none for array elements) and of its value.
struct Node {
    path: String,
    key: Option<Range<usize>>,
    value: Range<usize>,
}

/// Where every key of a document is, for line numbers and key paths.
pub(super) struct Index {
    text_lines: Vec<usize>,
    nodes: Vec<Node>,
}

impl Index {
    pub(super) fn build(text: &str, root: &DeTable<'_>) -> Index {
        let mut nodes = Vec::new();
        index_table(root, "", &mut nodes);
        let text_lines = text.bytes().enumerate().filter(|&(_, b)| b == b'\n').map(|(i, _)| i).collect();
        Index { text_lines, nodes }
    }

    /// 1-based line of a byte offset.
    fn line_of(&self, offset: usize) -> usize {
        self.text_lines.partition_point(|&nl| nl < offset) + 1
    }

    /// Line of the value at `path`, or of its closest enclosing key.
    pub(super) fn line_of_path(&self, path: &str) -> Option<usize> {
        let mut p = path;
        loop {
            if let Some(n) = self.nodes.iter().find(|n| n.path == p) {
                let at = n.key.as_ref().map_or(n.value.start, |k| k.start);
                return Some(self.line_of(at));
            }
            match p.rfind(['.', '[']) {
                Some(i) => p = &p[..i],
                None => return None,
            }
        }
    }

    /// Dotted path of the key or value a toml error span points at; "" for
    /// the document root.
    pub(super) fn path_at(&self, span: &Range<usize>) -> String {
        if span.is_empty() {
            // toml reports fields missing from the root table at 0..0.
            return String::new();
        }
        // A value that is exactly the span: the deepest one (an array-of-
        // tables header is the span of both the array and its element).
        let exact = self.nodes.iter().filter(|n| n.value == *span).max_by_key(|n| n.path.len());
        if let Some(n) = exact {
            return n.path.clone();
        }
        if let Some(n) = self.nodes.iter().find(|n| n.key.as_ref().is_some_and(|k| k.contains(&span.start))) {
            return n.path.clone();
        }
        self.nodes
            .iter()
            .filter(|n| n.value.start <= span.start && span.end <= n.value.end)
            .min_by_key(|n| (n.value.end - n.value.start, usize::MAX - n.path.len()))
            .map(|n| n.path.clone())
            .unwrap_or_default()
    }
}

fn index_table(table: &DeTable<'_>, prefix: &str, nodes: &mut Vec<Node>) {
    for (k, v) in table.iter() {
        let path = if prefix.is_empty() { k.get_ref().to_string() } else { format!("{prefix}.{}", k.get_ref()) };
        nodes.push(Node { path: path.clone(), key: Some(k.span()), value: v.span() });
        index_value(v.get_ref(), &path, nodes);
    }
}

fn index_value(value: &DeValue<'_>, path: &str, nodes: &mut Vec<Node>) {
    match value {
        DeValue::Table(t) => index_table(t, path, nodes),
        DeValue::Array(a) => {
            for (i, e) in a.iter().enumerate() {
                let p = format!("{path}[{i}]");
                nodes.push(Node { path: p.clone(), key: None, value: e.span() });
                index_value(e.get_ref(), &p, nodes);
            }
        }
        _ => {}
    }
}

/// The backquoted name in a toml message such as "missing field `mass_kg`".
fn quoted_after<'m>(message: &'m str, prefix: &str) -> Option<&'m str> {
    let rest = message.strip_prefix(prefix)?.strip_prefix('`')?;
    rest.split('`').next()
}

fn one_line(s: &str) -> String {
    s.split_whitespace().collect::<Vec<_>>().join(" ")
}

pub(super) fn deserialize<T: DeserializeOwned>(text: &str, file: &Path) -> Result<(T, Index), ScenarioError> {
    let root = DeTable::parse(text).map_err(|e| {
        // A syntax error: no key applies, only a line.
        let line = e.span().map(|span| {
            let before = &text.as_bytes()[..span.start.min(text.len())];
            before.iter().filter(|&&b| b == b'\n').count() + 1
        });
        ScenarioError { file: file.to_path_buf(), field: None, line, message: one_line(e.message()) }
    })?;
    let index = Index::build(text, root.get_ref());
    match toml::from_str::<T>(text) {
        Ok(raw) => Ok((raw, index)),
        Err(e) => {
            let message = one_line(e.message());
            let Some(span) = e.span() else {
                return Err(ScenarioError { file: file.to_path_buf(), field: None, line: None, message });
            };
            let mut field = index.path_at(&span);
            if let Some(missing) = quoted_after(&message, "missing field ") {
                if !field.is_empty() {
                    field.push('.');
                }
                field.push_str(missing);
            }
            let line = if span.start == 0 && span.end == 0 { None } else { Some(index.line_of(span.start)) };
            Err(ScenarioError { file: file.to_path_buf(), field: (!field.is_empty()).then_some(field), line, message })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn index(text: &str) -> Index {
        Index::build(text, DeTable::parse(text).unwrap().get_ref())
    }

    #[test]
    fn key_paths_and_lines_from_spans() {
        let text = "a = 1\n[t]\nb = [1, 2]\nheave = [{x = 1}, {y = 2}]\n[[u.v]]\nw = 3\n[[u.v]]\nw = 4\n";
        let ix = index(text);
        assert_eq!(ix.line_of_path("a"), Some(1));
        assert_eq!(ix.line_of_path("t.b"), Some(3));
        assert_eq!(ix.line_of_path("t.heave[1].y"), Some(4));
        assert_eq!(ix.line_of_path("u.v[1].w"), Some(8));
        assert_eq!(ix.line_of_path("t.missing"), Some(2));
        assert_eq!(ix.line_of_path("nowhere"), None);
        let at = |s: &str| {
            let i = text.find(s).unwrap();
            ix.path_at(&(i..i + s.len()))
        };
        assert_eq!(at("y"), "t.heave[1].y");
        assert_eq!(at("{y = 2}"), "t.heave[1]");
        assert_eq!(at("[t]"), "t");
        assert_eq!(at("[1, 2]"), "t.b");
        assert_eq!(ix.path_at(&(0..0)), "");
    }
}
