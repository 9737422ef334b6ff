//! YAML reading helpers: order-preserving maps with source positions, and errors that name the
//! file, line, column and key.

use latdyn_core::Error;
use serde::de::{Deserialize, Deserializer, MapAccess, Visitor};
use serde_saphyr::Spanned;
use std::fmt;
use std::marker::PhantomData;
use std::path::Path;

/// A YAML mapping kept in source order (order decides which factor varies fastest).
#[derive(Debug, Clone)]
pub(crate) struct OrderedMap<K, V>(pub Vec<(K, V)>);

impl<'de, K: Deserialize<'de>, V: Deserialize<'de>> Deserialize<'de> for OrderedMap<K, V> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V_<K, V>(PhantomData<(K, V)>);
        impl<'de, K: Deserialize<'de>, V: Deserialize<'de>> Visitor<'de> for V_<K, V> {
            type Value = OrderedMap<K, V>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a mapping")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Self::Value, A::Error> {
                let mut out = Vec::new();
                while let Some((k, v)) = map.next_entry()? {
                    out.push((k, v));
                }
                Ok(OrderedMap(out))
            }
        }
        d.deserialize_map(V_(PhantomData))
    }
}

/// A source position (1-based line and column; 0 means unknown).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct Pos {
    pub line: u64,
    pub column: u64,
}

impl Pos {
    pub(crate) fn of<T>(s: &Spanned<T>) -> Pos {
        Pos { line: s.referenced.line(), column: s.referenced.column() }
    }
}

/// Builds spec errors for one source file.
#[derive(Debug, Clone)]
pub(crate) struct Source<'a> {
    pub path: &'a Path,
    pub text: &'a str,
}

impl Source<'_> {
    /// An error at `pos` about `key`.
    pub(crate) fn error(&self, pos: Pos, key: impl Into<String>, message: impl Into<String>) -> Error {
        Error::Spec {
            file: self.path.to_path_buf(),
            line: (pos.line > 0).then_some(pos.line),
            column: (pos.column > 0).then_some(pos.column),
            key: key.into(),
            message: message.into(),
        }
    }

    /// The mapping key that owns position `pos`: the last `key:` before it on its line
    /// (flow mappings put several on one line), else the line's first key.
    pub(crate) fn key_at(&self, pos: Pos) -> Option<String> {
        let text = self.text.lines().nth(pos.line.checked_sub(1)? as usize)?;
        let upto: String = text.chars().take(pos.column.saturating_sub(1) as usize).collect();
        let is_key_char = |c: char| c.is_alphanumeric() || c == '_' || c == '.' || c == '-';
        // scan colons right to left; a key is the identifier just before one
        for (i, _) in upto.char_indices().rev().filter(|(_, c)| *c == ':') {
            let key: String = upto[..i]
                .trim_end()
                .chars()
                .rev()
                .take_while(|c| is_key_char(*c))
                .collect::<Vec<_>>()
                .into_iter()
                .rev()
                .collect();
            if !key.is_empty() {
                return Some(key);
            }
        }
        let t = text.trim_start().trim_start_matches("- ").trim_start();
        let (key, _) = t.split_once(':')?;
        let key = key.trim().trim_matches(|c| c == '"' || c == '\'');
        (!key.is_empty() && !key.contains(' ') && !key.starts_with('#')).then(|| key.to_string())
    }

    /// The scalar written at `pos` (up to a delimiter), for "found …" in messages.
    pub(crate) fn token_at(&self, pos: Pos) -> Option<String> {
        let text = self.text.lines().nth(pos.line.checked_sub(1)? as usize)?;
        let from: String = text.chars().skip(pos.column.saturating_sub(1) as usize).collect();
        let tok: String = from.chars().take_while(|c| !",}]#".contains(*c)).collect();
        let tok = tok.trim();
        (!tok.is_empty()).then(|| tok.to_string())
    }

    /// Where `word` is first written at or after `from` (for a value inside a mapping).
    pub(crate) fn find_from(&self, from: Pos, word: &str) -> Option<Pos> {
        let first = from.line.checked_sub(1)? as usize;
        self.text.lines().enumerate().skip(first).find_map(|(i, line)| {
            let skip = if i == first { from.column.saturating_sub(1) as usize } else { 0 };
            let col = line.char_indices().skip(skip).find(|(b, _)| line[*b..].starts_with(word)).map(|(b, _)| b)?;
            Some(Pos { line: i as u64 + 1, column: line[..col].chars().count() as u64 + 1 })
        })
    }

    /// [`Source::error`] as the `Err` of a result.
    pub(crate) fn fail<T>(&self, pos: Pos, key: impl Into<String>, message: impl Into<String>) -> Result<T, Error> {
        Err(self.error(pos, key, message))
    }

    /// Turns a YAML/serde error into a spec error with the key and, for unknown names, the nearest.
    pub(crate) fn yaml_error(&self, e: &serde_saphyr::Error) -> Error {
        self.yaml_error_hiding(e, &[])
    }

    /// [`Source::yaml_error`], leaving the names `hidden` out of the valid names it lists.
    pub(crate) fn yaml_error_hiding(&self, e: &serde_saphyr::Error, hidden: &[&str]) -> Error {
        let pos = e.location().map(|l| Pos { line: l.line(), column: l.column() }).unwrap_or_default();
        let raw = first_line(&e.to_string());
        let mut message = with_suggestion(&raw, hidden)
            .replace("invalid i64", "expected a whole number")
            .replace("invalid u64", "expected a whole number >= 0")
            .replace("invalid f64", "expected a number");
        if message.starts_with("expected") && !message.contains("found") {
            if let Some(tok) = self.token_at(pos) {
                message = format!("{message}: found `{tok}`");
            }
        }
        if self.text.lines().all(|l| l.trim().is_empty() || l.trim_start().starts_with('#')) {
            message = "the study is empty: it needs at least `name`, `vehicle` and `design`".to_string();
        }
        let missing = raw.strip_prefix("missing field `").and_then(|r| r.split_once('`')).map(|(n, _)| n.to_string());
        let key = match unknown_name(&raw) {
            Some((name, _)) if raw.starts_with("unknown field") => Some(name),
            _ => missing.or_else(|| self.key_at(pos)),
        };
        self.error(pos, key.unwrap_or_else(|| "(document)".to_string()), message)
    }
}

/// The first meaningful line of an error's text (the library may add a source snippet below).
fn first_line(s: &str) -> String {
    let line = s.lines().find(|l| !l.trim().is_empty()).unwrap_or(s).trim();
    let line = line.strip_prefix("error:").unwrap_or(line).trim();
    // drop a trailing " at line X column Y" that we print in front instead
    match line.find(" at line ") {
        Some(i) => line[..i].to_string(),
        None => line.to_string(),
    }
}

/// `unknown field `x`, expected one of `a`, `b`` → ("x", ["a", "b"]); also for variants.
fn unknown_name(msg: &str) -> Option<(String, Vec<String>)> {
    let rest = msg.strip_prefix("unknown field `").or_else(|| msg.strip_prefix("unknown variant `"))?;
    let (name, tail) = rest.split_once('`')?;
    let expected: Vec<String> = tail.split('`').skip(1).step_by(2).map(str::to_string).collect();
    Some((name.to_string(), expected))
}

/// `msg` with the nearest valid name added, and the `hidden` names left out of those it lists.
pub(crate) fn with_suggestion(msg: &str, hidden: &[&str]) -> String {
    match unknown_name(msg) {
        Some((name, mut expected)) if !expected.is_empty() => {
            let all = expected.len();
            expected.retain(|e| !hidden.contains(&e.as_str()));
            let near = latdyn_core::nearest(&name, expected.iter().map(String::as_str)).unwrap_or("");
            let listed = if expected.len() == all || expected.is_empty() {
                msg.to_string()
            } else {
                // serde's wording, without the hidden names
                let quoted: Vec<String> = expected.iter().map(|e| format!("`{e}`")).collect();
                let valid = match quoted.as_slice() {
                    [one] => one.clone(),
                    [a, b] => format!("{a} or {b}"),
                    many => format!("one of {}", many.join(", ")),
                };
                let head = msg.split_once(", expected").map_or(msg, |(h, _)| h);
                format!("{head}, expected {valid}")
            };
            format!("{listed} (did you mean `{near}`?)")
        }
        _ => msg.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unknown_field_messages_gain_the_nearest_valid_name() {
        let m = with_suggestion("unknown field `desing`, expected one of `name`, `vehicle`, `design`", &[]);
        assert!(m.ends_with("(did you mean `design`?)"), "{m}");
        assert_eq!(with_suggestion("invalid type", &[]), "invalid type");
    }

    #[test]
    fn hidden_names_are_neither_listed_nor_suggested() {
        let msg = "unknown variant `thesis_b`, expected one of `thesis`, `corrected`, `thesis_b_rear_sign_flipped`";
        let m = with_suggestion(msg, &["thesis_b_rear_sign_flipped"]);
        assert_eq!(m, "unknown variant `thesis_b`, expected `thesis` or `corrected` (did you mean `thesis`?)");
    }

    #[test]
    fn the_key_is_read_off_the_source_line() {
        let text = "name: x\ndesign:\n  one_at_a_time:\n    m: {span_pct: 50, steps: eleven}\n";
        let src = Source { path: Path::new("s.yaml"), text };
        assert_eq!(src.key_at(Pos { line: 1, column: 7 }).as_deref(), Some("name"));
        assert_eq!(src.key_at(Pos { line: 4, column: 30 }).as_deref(), Some("steps"));
        assert_eq!(src.token_at(Pos { line: 4, column: 30 }).as_deref(), Some("eleven"));
        assert_eq!(src.key_at(Pos { line: 9, column: 1 }), None);
    }
}
