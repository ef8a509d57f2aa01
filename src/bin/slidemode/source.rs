//! Scenario files as text: TOML or JSON parsed into one value tree, keys located back to
//! `file:line:col`, and every error of a file named by its key path.

use serde::de::DeserializeOwned;
use serde_json::Value;
use std::fmt;
use std::path::{Path, PathBuf};

/// One step of a key path: a table key or an array index.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Seg {
    /// A key of a table / object.
    Key(String),
    /// An index of an array (0-based).
    Index(usize),
}

/// A key path such as `controller.law.Modified.theta` or `plant.q0[1]`.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct KeyPath(pub Vec<Seg>);

impl KeyPath {
    /// Parses `a.b[2].c` (an all-digit segment `a.2` is an index too).
    pub fn parse(s: &str) -> Option<Self> {
        let mut out = Vec::new();
        for part in s.split('.') {
            let (name, mut rest) = match part.find('[') {
                Some(i) => (&part[..i], &part[i..]),
                None => (part, ""),
            };
            if name.is_empty() && rest.is_empty() {
                return None;
            }
            if !name.is_empty() {
                match name.parse::<usize>() {
                    Ok(i) => out.push(Seg::Index(i)),
                    Err(_) => out.push(Seg::Key(name.to_string())),
                }
            }
            while !rest.is_empty() {
                let close = rest.find(']')?;
                out.push(Seg::Index(rest[1..close].parse().ok()?));
                rest = &rest[close + 1..];
                if !rest.is_empty() && !rest.starts_with('[') {
                    return None;
                }
            }
        }
        Some(Self(out))
    }

    /// This path followed by `more`.
    pub fn join(&self, more: &KeyPath) -> KeyPath {
        let mut v = self.0.clone();
        v.extend(more.0.iter().cloned());
        KeyPath(v)
    }

    /// This path followed by key `k`.
    pub fn key(&self, k: &str) -> KeyPath {
        let mut v = self.0.clone();
        v.push(Seg::Key(k.to_string()));
        KeyPath(v)
    }
}

impl fmt::Display for KeyPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.0.is_empty() {
            return f.write_str("(top level)");
        }
        for (i, s) in self.0.iter().enumerate() {
            match s {
                Seg::Key(k) if i == 0 => write!(f, "{k}")?,
                Seg::Key(k) => write!(f, ".{k}")?,
                Seg::Index(n) => write!(f, "[{n}]")?,
            }
        }
        Ok(())
    }
}

/// The file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// TOML (`.toml`).
    Toml,
    /// JSON (`.json`).
    Json,
}

/// A scenario file's text and its parsed tree.
#[derive(Debug, Clone)]
pub struct Source {
    /// The path as given on the command line.
    pub path: PathBuf,
    /// The text.
    pub text: String,
    /// The format (from the extension).
    pub format: Format,
    /// The parsed document.
    pub tree: Value,
}

/// A problem with a scenario file, located at `file:line:col` and named by its key.
#[derive(Debug, Clone, thiserror::Error)]
#[error("{file}:{line}:{col}: {key}: {message}")]
pub struct FileError {
    /// The file.
    pub file: String,
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub col: usize,
    /// The key path (`(top level)` for the document itself).
    pub key: String,
    /// What is wrong.
    pub message: String,
}

/// An error of a value tree, before it is located in a file.
#[derive(Debug, Clone)]
pub struct TreeError {
    /// Where.
    pub path: KeyPath,
    /// What.
    pub message: String,
}

impl TreeError {
    /// An error at `path`.
    pub fn at(path: KeyPath, message: impl Into<String>) -> Self {
        Self {
            path,
            message: message.into(),
        }
    }
}

impl Source {
    /// Reads and parses `path`; the extension decides the format (`.json`, else TOML).
    pub fn load(path: &Path) -> Result<Self, FileError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| FileError {
            file: file.clone(),
            line: 1,
            col: 1,
            key: "(top level)".into(),
            message: format!("cannot read the file: {e}"),
        })?;
        Self::from_text(path, text)
    }

    /// Parses `text` as the contents of `path` (whose extension decides the format).
    pub fn from_text(path: &Path, text: String) -> Result<Self, FileError> {
        let file = path.display().to_string();
        let format = if path.extension().is_some_and(|e| e == "json") {
            Format::Json
        } else {
            Format::Toml
        };
        let parsed = match format {
            Format::Toml => toml::from_str::<Value>(&text).map_err(|e| {
                let (line, col) = e.span().map_or((1, 1), |s| line_col(&text, s.start));
                (line, col, e.message().to_string())
            }),
            Format::Json => serde_json::from_str::<Value>(&text)
                .map_err(|e| (e.line().max(1), e.column().max(1), e.to_string())),
        };
        let tree = parsed.map_err(|(line, col, message)| FileError {
            file: file.clone(),
            line,
            col,
            key: "(top level)".into(),
            message: format!("syntax error: {message}"),
        })?;
        Ok(Self {
            path: path.to_path_buf(),
            text,
            format,
            tree,
        })
    }

    /// Locates `err` in the file: the position of the deepest key of its path that the
    /// text has.
    pub fn locate(&self, err: &TreeError) -> FileError {
        let offset = match self.format {
            Format::Toml => toml_offset(&self.text, &err.path),
            Format::Json => json_offset(&self.text, &err.path),
        };
        let (line, col) = line_col(&self.text, offset.unwrap_or(0));
        FileError {
            file: self.path.display().to_string(),
            line,
            col,
            key: err.path.to_string(),
            message: err.message.clone(),
        }
    }
}

/// 1-based line and column (in characters) of byte `offset`.
fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let offset = offset.min(text.len());
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[start..].chars().count() + 1)
}

/// The byte offset of the deepest key of `path` present in the TOML text.
fn toml_offset(text: &str, path: &KeyPath) -> Option<usize> {
    use toml::de::{DeTable, DeValue};
    let root = DeTable::parse(text).ok()?;
    let mut best = None;
    let mut table = Some(root.get_ref());
    let mut array: Option<&toml::de::DeArray<'_>> = None;
    for seg in &path.0 {
        let next = match (seg, table, array) {
            (Seg::Key(k), Some(t), _) => {
                let Some((key, value)) = t.iter().find(|(key, _)| key.get_ref().as_ref() == k)
                else {
                    break;
                };
                best = Some(key.span().start);
                value
            }
            (Seg::Index(i), _, Some(a)) => {
                let Some(v) = a.get(*i) else { break };
                best = Some(v.span().start);
                v
            }
            _ => break,
        };
        table = None;
        array = None;
        match next.get_ref() {
            DeValue::Table(t) => table = Some(t),
            DeValue::Array(a) => array = Some(a),
            _ => {}
        }
    }
    best
}

/// The byte offset of the deepest key of `path` present in the JSON text (a small scanner
/// over the already-validated text).
fn json_offset(text: &str, path: &KeyPath) -> Option<usize> {
    let b = text.as_bytes();
    let mut pos = skip_ws(b, 0);
    let mut best = None;
    for seg in &path.0 {
        match (seg, b.get(pos)) {
            (Seg::Key(k), Some(b'{')) => {
                let mut p = skip_ws(b, pos + 1);
                let mut found = None;
                while b.get(p) == Some(&b'"') {
                    let key_start = p;
                    let end = skip_string(b, p)?;
                    let key: String = serde_json::from_str(&text[p..end]).ok()?;
                    p = skip_ws(b, end);
                    p = skip_ws(b, p + 1); // ':'
                    if key == *k {
                        found = Some((key_start, p));
                        break;
                    }
                    p = skip_ws(b, skip_value(b, p)?);
                    if b.get(p) == Some(&b',') {
                        p = skip_ws(b, p + 1);
                    }
                }
                let Some((k_at, v_at)) = found else { break };
                best = Some(k_at);
                pos = v_at;
            }
            (Seg::Index(i), Some(b'[')) => {
                let mut p = skip_ws(b, pos + 1);
                for _ in 0..*i {
                    p = skip_ws(b, skip_value(b, p)?);
                    if b.get(p) != Some(&b',') {
                        return best;
                    }
                    p = skip_ws(b, p + 1);
                }
                best = Some(p);
                pos = p;
            }
            _ => break,
        }
    }
    best
}

fn skip_ws(b: &[u8], mut p: usize) -> usize {
    while p < b.len() && b[p].is_ascii_whitespace() {
        p += 1;
    }
    p
}

/// The offset just after the string starting at `p` (a `"`).
fn skip_string(b: &[u8], mut p: usize) -> Option<usize> {
    p += 1;
    while p < b.len() {
        match b[p] {
            b'\\' => p += 2,
            b'"' => return Some(p + 1),
            _ => p += 1,
        }
    }
    None
}

/// The offset just after the value starting at `p`.
fn skip_value(b: &[u8], p: usize) -> Option<usize> {
    match *b.get(p)? {
        b'"' => skip_string(b, p),
        b'{' | b'[' => {
            let mut depth = 0usize;
            let mut q = p;
            while q < b.len() {
                match b[q] {
                    b'"' => {
                        q = skip_string(b, q)?;
                        continue;
                    }
                    b'{' | b'[' => depth += 1,
                    b'}' | b']' => {
                        depth -= 1;
                        if depth == 0 {
                            return Some(q + 1);
                        }
                    }
                    _ => {}
                }
                q += 1;
            }
            None
        }
        _ => {
            let mut q = p;
            while q < b.len() && !matches!(b[q], b',' | b'}' | b']') && !b[q].is_ascii_whitespace()
            {
                q += 1;
            }
            Some(q)
        }
    }
}

/// Deserialises `T` from `value`; an unknown key anywhere is an error, and every error
/// names its key path (prefixed by `prefix`).
pub fn from_tree<T: DeserializeOwned>(value: &Value, prefix: &KeyPath) -> Result<T, TreeError> {
    let mut unknown: Option<KeyPath> = None;
    let result = {
        let mut note = |p: serde_ignored::Path<'_>| {
            if unknown.is_none() {
                unknown = Some(ignored_path(&p));
            }
        };
        let de = serde_ignored::Deserializer::new(value, &mut note);
        serde_path_to_error::deserialize::<_, T>(de)
    };
    if let Some(p) = unknown {
        let path = prefix.join(&with_variants(value, &p));
        return Err(TreeError::at(path, "unknown key"));
    }
    result.map_err(|e| {
        let mut segs = prefix.0.clone();
        for s in e.path().iter() {
            match s {
                serde_path_to_error::Segment::Seq { index } => segs.push(Seg::Index(*index)),
                serde_path_to_error::Segment::Map { key } => segs.push(Seg::Key(key.clone())),
                serde_path_to_error::Segment::Enum { variant } => {
                    segs.push(Seg::Key(variant.clone()))
                }
                serde_path_to_error::Segment::Unknown => {}
            }
        }
        let mut message = e.into_inner().to_string();
        let rel = KeyPath(segs[prefix.0.len()..].to_vec());
        if let Some(rest) = message.strip_prefix("unknown field `") {
            // deny_unknown_fields (internally tagged tables): name the key itself.
            if let Some((key, expected)) = rest.split_once('`') {
                // Plain structs name it in the path already; internally tagged ones not.
                if segs.last() != Some(&Seg::Key(key.to_string())) {
                    segs.push(Seg::Key(key.to_string()));
                }
                message = format!("unknown key{expected}");
            }
        } else if let Some(k) = key_of_value(value, &rel, &message) {
            segs.push(Seg::Key(k));
        } else if let Some(inner) = get(value, &rel).and_then(|t| offending_value(t, &message)) {
            // An internally tagged table is deserialised from a buffer, past which
            // serde_path_to_error cannot follow: find the value the message names.
            segs.extend(inner.0);
        }
        TreeError::at(KeyPath(segs), message)
    })
}

/// `err` with the key of its table that holds the offending number appended to its path,
/// when exactly one does (see [`key_of_value`]).
pub fn refine(tree: &Value, mut err: TreeError) -> TreeError {
    if let Some(k) = key_of_value(tree, &err.path, &err.message) {
        err.path.0.push(Seg::Key(k));
    }
    err
}

/// `path` with the variant names serde_ignored leaves out (the single key of an
/// externally tagged enum's table) put back, found by walking `tree`.
fn with_variants(tree: &Value, path: &KeyPath) -> KeyPath {
    let mut out = Vec::new();
    let mut v = tree;
    for seg in &path.0 {
        let next = match seg {
            Seg::Key(k) => v.get(k.as_str()),
            Seg::Index(i) => v.get(*i),
        };
        let next = match next {
            Some(n) => n,
            None => match v.as_object() {
                Some(m) if m.len() == 1 => {
                    let (tag, inner) = m.iter().next().expect("one entry");
                    let found = match seg {
                        Seg::Key(k) => inner.get(k.as_str()),
                        Seg::Index(i) => inner.get(*i),
                    };
                    match found {
                        Some(n) => {
                            out.push(Seg::Key(tag.clone()));
                            n
                        }
                        None => {
                            out.push(seg.clone());
                            return KeyPath(out);
                        }
                    }
                }
                _ => {
                    out.push(seg.clone());
                    return KeyPath(out);
                }
            },
        };
        out.push(seg.clone());
        v = next;
    }
    KeyPath(out)
}

/// For a parameter error ("… `θ` = 1.5: …") at a table, the one key of that table whose
/// value is the offending number, so that the message points at the key itself.
fn key_of_value(root: &Value, at: &KeyPath, message: &str) -> Option<String> {
    let start = message.find("` = ")? + 4;
    let end = start + message[start..].find(':')?;
    let bad: f64 = message[start..end].trim().parse().ok()?;
    let Value::Object(table) = get(root, at)? else {
        return None;
    };
    let hits: Vec<&String> = table
        .iter()
        .filter(|(_, v)| match v {
            Value::Number(n) => n.as_f64() == Some(bad),
            Value::Array(a) => a.iter().any(|x| x.as_f64() == Some(bad)),
            _ => false,
        })
        .map(|(k, _)| k)
        .collect();
    (hits.len() == 1).then(|| hits[0].clone())
}

/// Inside `table`, the one value that serde's "invalid type: …" / "invalid value: …"
/// `message` describes (`string "x"`, `integer `-7``, `floating point `1.5``,
/// `boolean `true``), as a path relative to `table`; `None` if there is not exactly one.
fn offending_value(table: &Value, message: &str) -> Option<KeyPath> {
    if !table.is_object() {
        return None;
    }
    let what = message
        .strip_prefix("invalid type: ")
        .or_else(|| message.strip_prefix("invalid value: "))?;
    let what = &what[..what.rfind(", expected")?];
    let matches: Box<dyn Fn(&Value) -> bool> = if let Some(s) = what.strip_prefix("string ") {
        let s: String = serde_json::from_str(s).ok()?;
        Box::new(move |v| v.as_str() == Some(s.as_str()))
    } else if let Some(n) = what.strip_prefix("integer `") {
        let n: i128 = n.trim_end_matches('`').parse().ok()?;
        Box::new(move |v| {
            let as_int = v.as_i64().map(i128::from).or(v.as_u64().map(i128::from));
            as_int == Some(n)
        })
    } else if let Some(x) = what.strip_prefix("floating point `") {
        let x: f64 = x.trim_end_matches('`').parse().ok()?;
        Box::new(move |v| v.is_f64() && v.as_f64() == Some(x))
    } else if let Some(b) = what.strip_prefix("boolean `") {
        let b = b.trim_end_matches('`') == "true";
        Box::new(move |v| v.as_bool() == Some(b))
    } else {
        return None;
    };
    let mut hits = Vec::new();
    find_values(table, &matches, &mut Vec::new(), &mut hits);
    (hits.len() == 1).then(|| KeyPath(hits.swap_remove(0)))
}

/// Collects the paths of the values under `v` (not `v` itself) that `matches` accepts.
fn find_values(
    v: &Value,
    matches: &dyn Fn(&Value) -> bool,
    path: &mut Vec<Seg>,
    hits: &mut Vec<Vec<Seg>>,
) {
    let mut visit = |seg: Seg, child: &Value, hits: &mut Vec<Vec<Seg>>| {
        path.push(seg);
        if matches(child) {
            hits.push(path.clone());
        }
        find_values(child, matches, path, hits);
        path.pop();
    };
    match v {
        Value::Object(m) => {
            for (k, child) in m {
                visit(Seg::Key(k.clone()), child, hits);
            }
        }
        Value::Array(a) => {
            for (i, child) in a.iter().enumerate() {
                visit(Seg::Index(i), child, hits);
            }
        }
        _ => {}
    }
}

fn ignored_path(p: &serde_ignored::Path<'_>) -> KeyPath {
    fn walk(p: &serde_ignored::Path<'_>, out: &mut Vec<Seg>) {
        use serde_ignored::Path as P;
        match p {
            P::Root => {}
            P::Seq { parent, index } => {
                walk(parent, out);
                out.push(Seg::Index(*index));
            }
            P::Map { parent, key } => {
                walk(parent, out);
                out.push(Seg::Key(key.clone()));
            }
            P::Some { parent } | P::NewtypeStruct { parent } | P::NewtypeVariant { parent } => {
                walk(parent, out)
            }
        }
    }
    let mut v = Vec::new();
    walk(p, &mut v);
    KeyPath(v)
}

/// The value at `path` in `tree`, if any.
pub fn get<'a>(tree: &'a Value, path: &KeyPath) -> Option<&'a Value> {
    let mut v = tree;
    for s in &path.0 {
        v = match s {
            Seg::Key(k) => v.get(k.as_str())?,
            Seg::Index(i) => v.get(*i)?,
        };
    }
    Some(v)
}

/// Sets the value at `path` (which must exist up to its parent; a missing last key of a
/// table is added).
pub fn set(tree: &mut Value, path: &KeyPath, new: Value) -> Result<(), TreeError> {
    let Some((last, parents)) = path.0.split_last() else {
        return Err(TreeError::at(
            path.clone(),
            "cannot replace the whole scenario",
        ));
    };
    let mut v = tree;
    for s in parents {
        v = match s {
            Seg::Key(k) => v.get_mut(k.as_str()),
            Seg::Index(i) => v.get_mut(*i),
        }
        .ok_or_else(|| TreeError::at(path.clone(), "no such key in the scenario"))?;
    }
    match (last, v) {
        (Seg::Key(k), Value::Object(m)) => {
            m.insert(k.clone(), new);
            Ok(())
        }
        (Seg::Index(i), Value::Array(a)) if *i < a.len() => {
            a[*i] = new;
            Ok(())
        }
        _ => Err(TreeError::at(path.clone(), "no such key in the scenario")),
    }
}
