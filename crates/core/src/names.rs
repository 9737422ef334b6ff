//! Names typed by users: the nearest valid name for "did you mean" messages, and enums chosen by name.

/// Levenshtein distance between two strings, by characters.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = if ca == cb { prev } else { 1 + prev.min(row[j]).min(cur) };
            prev = cur;
        }
    }
    row[b.len()]
}

/// The candidate closest to `word` by edit distance.
pub fn nearest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    candidates.into_iter().min_by_key(|c| edit_distance(word, c))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn edit_distance_counts_insertions_deletions_and_substitutions() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("same", "same"), 0);
        assert_eq!(nearest("thesys", ["thesis", "corrected"]), Some("thesis"));
    }
}

/// An enum chosen by name on the command line or in a study file.
pub trait Named: Sized + Copy + 'static {
    const ALL: &'static [Self];
    fn name(self) -> &'static str;

    /// Parses a name, or says which names are valid and which is nearest.
    fn from_name(s: &str) -> Result<Self, String> {
        let want = s.trim().to_ascii_lowercase();
        if let Some(v) = Self::ALL.iter().copied().find(|v| v.name() == want) {
            return Ok(v);
        }
        let names: Vec<&str> = Self::ALL.iter().map(|v| v.name()).collect();
        let near = nearest(&want, names.iter().copied()).unwrap_or("");
        Err(format!("`{s}` is not one of {} (did you mean `{near}`?)", names.join(", ")))
    }
}

/// Implements [`Named`] from the enum's strum derives (`VariantArray`, `IntoStaticStr`), so its
/// names are declared once, on the enum, with `#[strum(serialize_all = "snake_case")]`.
#[macro_export]
macro_rules! named_by_strum {
    ($($t:ty),* $(,)?) => {$(
        impl $crate::Named for $t {
            const ALL: &'static [Self] = <$t as $crate::strum::VariantArray>::VARIANTS;
            fn name(self) -> &'static str {
                self.into()
            }
        }
    )*};
}

#[cfg(test)]
mod strum_tests {
    use super::Named;

    #[derive(Clone, Copy, Debug, PartialEq, strum::VariantArray, strum::IntoStaticStr)]
    #[strum(serialize_all = "snake_case")]
    enum Kind {
        StepSteer,
        Ramp,
    }
    crate::named_by_strum!(Kind);

    #[test]
    fn strum_names_serve_named() {
        assert_eq!(Kind::ALL, &[Kind::StepSteer, Kind::Ramp]);
        assert_eq!(Kind::StepSteer.name(), "step_steer");
        assert_eq!(Kind::from_name(" Ramp "), Ok(Kind::Ramp));
        assert!(Kind::from_name("step_ster").unwrap_err().contains("did you mean `step_steer`"));
    }
}
