//! Property tests of the YAML → spec → expansion path: whatever the text, parsing returns a study
//! or an error naming the file, never a panic; every run a valid study expands to is physical.

use latdyn::study::{parse, Grid};
use proptest::prelude::*;
use std::path::Path;

const SEEDS: &[&str] = &[
    include_str!("../../studies/grau2002/factorial.yaml"),
    include_str!("../../studies/grau2002/oat.yaml"),
    include_str!("../../studies/grau2002/exp-sf-via-height-oat.yaml"),
    include_str!("../../studies/medium-mass-oat.yaml"),
    "name: l\nvehicle: [small, {preset: suv, name: big, mass_kg: 2500}]\nmaneuver: {duration_s: 2}\n\
     design:\n  list:\n    - {m: 1200, delta: 3}\n    - {b: 1.2, l: 2.5, v: 30}\n",
    "name: f\nvehicle: {preset: medium, cg_height_m: 0.6}\nmodel: {formulation: corrected, tire: magic_formula}\n\
     design:\n  full_factorial:\n    b: {levels: [1.0, 1.4, 1.8]}\n    l: {levels: [2.0, 2.75, 3.2]}\n\
     analysis:\n  - kind: multiple\n    terms: [b, l]\n    interactions: pairwise\n",
];

/// Fragments a mutation may insert: YAML syntax, keys, and numbers at and beyond every limit.
const FRAGMENTS: &[&str] = &[
    ":",
    " ",
    "\n",
    "- ",
    "{",
    "}",
    "[",
    "]",
    ",",
    "#",
    "'",
    "\"",
    "&a",
    "*a",
    "!!str ",
    "<<: ",
    "~",
    "null",
    "0",
    "-1",
    "1e308",
    "-1e308",
    "1e-320",
    ".nan",
    ".inf",
    "-.inf",
    "99.9999",
    "100",
    "1000001",
    "18446744073709551616",
    "2.75",
    "l",
    "b",
    "h",
    "m",
    "iz",
    "sf",
    "krs",
    "v",
    "delta",
    "steps",
    "span_pct",
    "levels",
    "hold_track",
    "true",
    "max_runs",
    "duration_s",
    "step_s",
    "preset",
    "name",
    "design",
    "list",
    "full_factorial",
    "one_at_a_time",
    "analysis",
    "kind",
    "terms",
    "at_nominal",
    "semi_log",
    "missing_as",
    "\t",
    "\u{feff}",
    "é",
];

#[derive(Debug, Clone)]
enum Edit {
    Delete { at: usize, len: usize },
    Insert { at: usize, fragment: usize },
    ReplaceNumber { nth: usize, fragment: usize },
    DuplicateLine { nth: usize },
    SwapLines { a: usize, b: usize },
}

fn edit() -> impl Strategy<Value = Edit> {
    prop_oneof![
        (any::<usize>(), 1usize..8).prop_map(|(at, len)| Edit::Delete { at, len }),
        (any::<usize>(), 0..FRAGMENTS.len()).prop_map(|(at, fragment)| Edit::Insert { at, fragment }),
        (any::<usize>(), 0..FRAGMENTS.len()).prop_map(|(nth, fragment)| Edit::ReplaceNumber { nth, fragment }),
        any::<usize>().prop_map(|nth| Edit::DuplicateLine { nth }),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Edit::SwapLines { a, b }),
    ]
}

/// Byte offset of the char boundary nearest below `at % (len + 1)`.
fn boundary(s: &str, at: usize) -> usize {
    let mut i = at % (s.len() + 1);
    while !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

fn apply(text: &str, e: &Edit) -> String {
    let mut s = text.to_string();
    match *e {
        Edit::Delete { at, len } => {
            let a = boundary(&s, at);
            let b = boundary(&s, a + len.min(s.len() - a));
            s.replace_range(a..b.max(a), "");
        }
        Edit::Insert { at, fragment } => {
            let a = boundary(&s, at);
            s.insert_str(a, FRAGMENTS[fragment]);
        }
        Edit::ReplaceNumber { nth, fragment } => {
            let spans: Vec<(usize, usize)> = numbers(&s);
            if !spans.is_empty() {
                let (a, b) = spans[nth % spans.len()];
                s.replace_range(a..b, FRAGMENTS[fragment]);
            }
        }
        Edit::DuplicateLine { nth } => {
            let mut lines: Vec<&str> = s.lines().collect();
            if !lines.is_empty() {
                let i = nth % lines.len();
                lines.insert(i, lines[i]);
            }
            s = lines.join("\n");
        }
        Edit::SwapLines { a, b } => {
            let mut lines: Vec<&str> = s.lines().collect();
            if !lines.is_empty() {
                let n = lines.len();
                lines.swap(a % n, b % n);
            }
            s = lines.join("\n");
        }
    }
    s
}

/// Byte spans of the numbers written in `s`.
fn numbers(s: &str) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let b = s.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit() && (i == 0 || !b[i - 1].is_ascii_alphanumeric() && b[i - 1] != b'_') {
            let start = if i > 0 && b[i - 1] == b'-' { i - 1 } else { i };
            let mut j = i;
            while j < b.len() && (b[j].is_ascii_digit() || b".eE-+".contains(&b[j])) {
                j += 1;
            }
            out.push((start, j));
            i = j;
        } else {
            i += 1;
        }
    }
    out
}

/// Parses `text` and checks the invariants of the result; panics (fails) only on a broken invariant.
fn check(text: &str) {
    let path = Path::new("fuzz.yaml");
    match parse(path, text) {
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.starts_with("fuzz.yaml"), "an error that does not name the file: {msg}");
        }
        Ok(study) => {
            let grid = Grid::new(&study);
            assert!(!grid.is_empty() && grid.len() <= study.max_runs, "{} runs", grid.len());
            let n = grid.len();
            for id in [0, n / 3, n / 2, n - 1] {
                let p = grid.point(id);
                assert_eq!(p.run_id, id);
                assert!(p.params.problems().is_empty(), "run {id} of a valid study: {:?}", p.params.problems());
                assert!(p.params.steps().is_some(), "run {id} has no whole number of steps");
            }
            let again = parse(path, &study.canonical_yaml()).expect("the canonical form of a valid study parses");
            assert_eq!(again.sha256(), study.sha256(), "canonical form round trip");
        }
    }
}

proptest! {
    // a fixed seed keeps CI reproducible (PROPTEST_RNG_SEED is then ignored); 100,000 cases per
    // test with random seeds also passed when this was written
    #![proptest_config(ProptestConfig {
        cases: 2000,
        failure_persistence: None,
        rng_seed: proptest::test_runner::RngSeed::Fixed(2002),
        ..ProptestConfig::default()
    })]

    #[test]
    fn mutated_studies_parse_or_fail_cleanly(seed in 0..SEEDS.len(), edits in prop::collection::vec(edit(), 1..6)) {
        let mut text = SEEDS[seed].to_string();
        for e in &edits {
            text = apply(&text, e);
        }
        check(&text);
    }

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,200}") {
        check(&text);
    }

    #[test]
    fn generated_axes_expand_to_the_product_of_their_levels(
        axes in prop::collection::vec((0usize..8, -50.0f64..150.0, -3i64..12), 1..4),
        factorial in any::<bool>(),
    ) {
        const NAMES: [&str; 8] = ["m", "iz", "sf", "krs", "b", "l", "h", "v"];
        let mut text = format!("name: g\nvehicle: medium\nmaneuver: {{duration_s: 1}}\ndesign:\n  {}:\n",
            if factorial { "full_factorial" } else { "one_at_a_time" });
        for (p, span, steps) in &axes {
            text.push_str(&format!("    {}: {{span_pct: {span}, steps: {steps}}}\n", NAMES[*p]));
        }
        check(&text);
        if let Ok(study) = parse(Path::new("g.yaml"), &text) {
            let counts: Vec<u64> = axes.iter().map(|a| a.2 as u64).collect();
            // one-at-a-time: the nominal run once, and each axis's levels but its middle (odd) one
            let expected = if factorial {
                counts.iter().product::<u64>()
            } else {
                1 + counts.iter().map(|c| c - c % 2).sum::<u64>()
            };
            prop_assert_eq!(Grid::new(&study).len(), expected);
        }
    }
}

#[test]
fn every_seed_is_a_valid_study_so_mutations_start_from_valid_text() {
    for (i, s) in SEEDS.iter().enumerate() {
        assert!(parse(Path::new("seed.yaml"), s).is_ok(), "seed {i}: {:?}", parse(Path::new("seed.yaml"), s).err());
        check(s);
    }
}
