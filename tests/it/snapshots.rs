//! Whole CLI runs as insta snapshots, so that a change in what a user sees shows up as a diff:
//! `simulate` in its default and printed-code forms, `expand`, and every bad study's message.

use crate::common::*;

#[test]
fn simulate_without_flags_names_the_corrected_model_and_prints_its_response_data() {
    let o = latdyn(&["simulate"]);
    assert!(o.status.success(), "{}", stderr(&o));
    insta::assert_snapshot!(stdout(&o));
}

#[test]
fn simulate_the_printed_code_as_json() {
    let o = latdyn(&["simulate", "--formulation", "thesis", "--integrator", "thesis", "--metrics", "thesis", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    insta::assert_snapshot!(stdout(&o));
}

#[test]
fn expand_the_dissertation_factorial() {
    let o = latdyn(&["expand", "studies/grau2002/factorial.yaml", "--rows", "5"]);
    assert!(o.status.success(), "{}", stderr(&o));
    insta::assert_snapshot!(stdout(&o));
}

#[test]
fn every_bad_study_message() {
    let mut files: Vec<String> = std::fs::read_dir(repo("tests/bad_studies"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    let mut all = String::new();
    for f in files {
        let rel = format!("tests/bad_studies/{f}");
        let o = latdyn(&["validate", &rel]);
        all.push_str(&format!("{} [exit {}]\n{}\n", rel, o.status.code().unwrap_or(-1), stderr(&o).trim_end()));
    }
    insta::assert_snapshot!(all);
}
