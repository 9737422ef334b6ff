//! corrected.md: the dissertation's tables redone with the corrected physics (eq. 4.1 as written)
//! beside the printed code, and §6.3's conclusions re-checked with numbers.

use crate::sources::Sources;
use crate::vocabulary::{
    analyses, and_list, count_word, num, studies, symbol, thousands, Source, OAT_PARAMS, OVERSHOOTS, RESPONSES,
};
use latdyn_analysis::Fits;
use latdyn_model::{Param, Response};
use latdyn_report::{sig, term_label};
use std::fmt::Write;

/// §6.3: "the semi-log fit has r² from 0.79 to 0.98 for six of eight responses".
const SEMI_LOG_R2: (f64, f64) = (0.79, 0.98);
const SEMI_LOG_RESPONSES: usize = 6;
/// §6.3: the other parameters' linear fits have "most r² above 0.65, many above 0.80".
const LINEAR_MOST_R2: f64 = 0.65;
const LINEAR_MANY_R2: f64 = 0.80;
/// §6.3: the multiple regression explains these responses (R² close to 1).
const EXPLAINED: [Response; 3] = [Response::SteadyVy, Response::SteadyYawRate, Response::PeakToSteadyYawRate];

fn slope(f: &Fits, vehicle: &str, response: Response, p: Param) -> Option<f64> {
    f.model(Source::Table5_1.analysis(), vehicle, response, Some(p)).and_then(|m| m.slope)
}

fn r2(f: &Fits, analysis: &str, vehicle: &str, response: Response, p: Option<Param>) -> Option<f64> {
    f.model(analysis, vehicle, response, p).and_then(|m| m.r_squared)
}

/// The parameter with the largest |slope| for a response (Table 5.1's comparison of influence).
fn most_influential(f: &Fits, vehicle: &str, response: Response) -> Option<(Param, f64)> {
    OAT_PARAMS
        .iter()
        .filter_map(|p| slope(f, vehicle, response, *p).map(|s| (*p, s.abs())))
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// The §6.3 checks for one formulation's fits: (statement, result, holds).
fn conclusions(oat: &Fits, factorial: &Fits, vehicle: &str) -> Vec<(String, String, bool)> {
    let mut out = Vec::new();
    let b_first: Vec<Response> = RESPONSES
        .iter()
        .copied()
        .filter(|r| most_influential(oat, vehicle, *r).is_some_and(|(p, _)| p == Param::CgToRearAxleM))
        .collect();
    let others: Vec<Response> = RESPONSES.iter().copied().filter(|r| !OVERSHOOTS.contains(r)).collect();
    let b_first_others = others.iter().filter(|r| b_first.contains(r)).count();
    out.push((
        "b is by far the most influential parameter (largest absolute β1 of Table 5.1) for every response but the overshoots"
            .into(),
        format!(
            "b has the largest absolute slope for {}/{} of the other responses and {}/{} overshoots ({})",
            b_first_others,
            others.len(),
            OVERSHOOTS.iter().filter(|r| b_first.contains(r)).count(),
            OVERSHOOTS.len(),
            b_first.iter().map(|r| symbol(*r)).collect::<Vec<_>>().join(", ")
        ),
        b_first_others == others.len(),
    ));
    let b = Some(Param::CgToRearAxleM);
    let semi: Vec<(f64, f64)> = RESPONSES
        .iter()
        .filter_map(|r| {
            Some((r2(oat, Source::Table5_1.analysis(), vehicle, *r, b)?, r2(oat, analyses::B_LINEAR, vehicle, *r, b)?))
        })
        .collect();
    let (low, high_end) = SEMI_LOG_R2;
    let high = semi.iter().filter(|(s, _)| *s >= low).count();
    let better = semi.iter().filter(|(s, l)| s > l).count();
    out.push((
        format!(
            "b's influence is exponential: the semi-log fit has r² from {low} to {high_end} for {} of {} responses",
            count_word(SEMI_LOG_RESPONSES),
            count_word(RESPONSES.len())
        ),
        format!(
            "semi-log r² ≥ {low} for {high}/{}; the semi-log fit beats a straight line for {better}/{}",
            semi.len(),
            semi.len()
        ),
        high >= SEMI_LOG_RESPONSES && better >= SEMI_LOG_RESPONSES,
    ));
    let lin: Vec<f64> = RESPONSES
        .iter()
        .flat_map(|r| {
            OAT_PARAMS[1..].iter().filter_map(move |p| oat.model(Source::Table5_1.analysis(), vehicle, *r, Some(*p)))
        })
        .filter(|m| !m.notes.contains("constant"))
        .filter_map(|m| m.r_squared)
        .collect();
    let (most, many) = (LINEAR_MOST_R2, LINEAR_MANY_R2);
    let (a, b) = (lin.iter().filter(|r| **r >= most).count(), lin.iter().filter(|r| **r >= many).count());
    out.push((
        format!("the other parameters act nearly linearly: most r² above {most:.2}, many above {many:.2}"),
        format!("{a}/{} non-constant linear fits have r² ≥ {most:.2}, {b}/{} ≥ {many:.2}", lin.len(), lin.len()),
        2 * a > lin.len(),
    ));
    let table_5_2 = Source::Table5_2.analysis();
    let r2s: Vec<(Response, Option<f64>)> =
        RESPONSES.iter().map(|r| (*r, r2(factorial, table_5_2, "medium", *r, None))).collect();
    let lowest_explained =
        r2s.iter().filter(|(r, _)| EXPLAINED.contains(r)).filter_map(|(_, v)| *v).fold(f64::INFINITY, f64::min);
    let highest_other =
        r2s.iter().filter(|(r, _)| !EXPLAINED.contains(r)).filter_map(|(_, v)| *v).fold(f64::NEG_INFINITY, f64::max);
    out.push((
        format!(
            "the multiple regression (Table 5.2) explains steady Vy, steady Ω and Ω overshoot (R² close to 1), not the other {}",
            count_word(RESPONSES.len() - EXPLAINED.len())
        ),
        format!(
            "R²: {}; the {} explained responses' lowest R² {} against the others' highest {}",
            r2s.iter().map(|(r, v)| format!("{} {}", symbol(*r), num(*v))).collect::<Vec<_>>().join(", "),
            count_word(EXPLAINED.len()),
            sig(lowest_explained, 3),
            sig(highest_other, 3)
        ),
        lowest_explained > highest_other,
    ));
    out
}

/// Where the corrected physics breaks the printed code's sign assumption (Vy_ss < 0), what the
/// response data are: the runs with positive steady Vy per corrected study, from the runs tables.
fn signs_section(src: &Sources) -> String {
    let counts: Vec<String> = src
        .corrected_positive_vy
        .iter()
        .map(|(study, positive, all)| format!("{} of {} runs of `{study}`", thousands(*positive), thousands(*all)))
        .collect();
    format!(
        "## Response data along the steady value's sign\n\n\
         The printed definitions compare signed values as if Vy_ss < 0 and Ω_ss > 0, which holds for the \
         printed code's runs. Under the corrected physics steady Vy is positive (the body slips into the turn, \
         as at low speed) in {}. Each series is now measured along its steady value's sign s (Vy < 0.9·Vy_ss \
         becomes s·Vy > 0.9·s·Vy_ss, min Vy the extreme along s), so those runs' Vy rise time, peak time, \
         peak/steady and overshoot are the mirrored run's. Before, they were a rise time at the first sample, \
         no peak time and a peak/steady of |min Vy|/Vy_ss (0 where Vy never went negative, an overshoot of \
         −100 %), and went as such into the fits and indices of earlier versions.\n",
        and_list(&counts.iter().map(String::as_str).collect::<Vec<_>>())
    )
}

/// corrected.md.
pub(crate) fn corrected_md(src: &Sources, vehicle: &str) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "# The corrected physics beside the printed code\n\n\
         **thesis**: `formulation: thesis` (the listing as printed, which reproduces the published \
         tables: see comparison.md). **corrected**: `formulation: corrected`, eq. 4.1 as written, \
         m(V̇y + VxΩ) = ΣFy with the loads of eqs. 4.3–4.6 (studies `{}`, `{}`). \
         Same grids, same response definitions, same fits. Table 5.1 and eqs. 5.1–5.8 for the {vehicle} car.\n",
        studies::CORRECTED_OAT,
        studies::CORRECTED_FACTORIAL
    );
    let _ = writeln!(s, "{}", signs_section(src));
    let _ = writeln!(
        s,
        "## §6.3 re-checked\n\n| conclusion (§6.3) | printed | holds | corrected | holds |\n|---|---|---|---|---|"
    );
    let p = conclusions(&src.thesis_oat, &src.thesis_factorial, vehicle);
    let c = conclusions(&src.corrected_oat, &src.corrected_factorial, vehicle);
    for ((stmt, pr, ph), (_, cr, ch)) in p.iter().zip(&c) {
        let yes = |b: &bool| if *b { "yes" } else { "**no**" };
        let _ = writeln!(s, "| {stmt} | {pr} | {} | {cr} | {} |", yes(ph), yes(ch));
    }
    let _ = writeln!(s, "\n## Table 5.1: slope β1 and r², {vehicle} car\n\n| response | parameter | printed β1 | printed r² | corrected β1 | corrected r² |\n|---|---|---:|---:|---:|---:|");
    for r in RESPONSES {
        for p in OAT_PARAMS {
            let get = |f: &Fits| (slope(f, vehicle, r, p), r2(f, Source::Table5_1.analysis(), vehicle, r, Some(p)));
            let (ps, pr) = get(&src.thesis_oat);
            let (cs, cr) = get(&src.corrected_oat);
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} |",
                symbol(r),
                p.label(),
                num(ps),
                num(pr),
                num(cs),
                num(cr)
            );
        }
    }
    let _ = writeln!(s, "\n## Eqs. 5.1–5.8: y = A·e^(k·b), {vehicle} car\n\n| response | printed A | printed k | corrected A | corrected k |\n|---|---:|---:|---:|---:|");
    for r in RESPONSES {
        let get = |f: &Fits| {
            f.model(Source::Table5_1.analysis(), vehicle, r, Some(Param::CgToRearAxleM))
                .map_or((None, None), |m| (m.semi_log_a, m.semi_log_k))
        };
        let (pa, pk) = get(&src.thesis_oat);
        let (ca, ck) = get(&src.corrected_oat);
        let _ = writeln!(s, "| {} | {} | {} | {} | {} |", symbol(r), num(pa), num(pk), num(ca), num(ck));
    }
    for table in Source::MULTIPLE_REGRESSIONS {
        let analysis = table.analysis();
        let _ = writeln!(s, "\n## {table}: F and R², medium car\n\n| response | printed F | printed R² | corrected F | corrected R² |\n|---|---:|---:|---:|---:|");
        for r in RESPONSES {
            let get =
                |f: &Fits| f.model(analysis, "medium", r, None).map_or((None, None), |m| (m.f_statistic, m.r_squared));
            let (pf, pr) = get(&src.thesis_factorial);
            let (cf, cr) = get(&src.corrected_factorial);
            if pf.is_some() || cf.is_some() {
                let _ = writeln!(s, "| {} | {} | {} | {} | {} |", symbol(r), num(pf), num(pr), num(cf), num(cr));
            }
        }
    }
    let _ = writeln!(
        s,
        "\n## Table 5.2 coefficients, medium car\n\n| response | term | printed | corrected |\n|---|---|---:|---:|"
    );
    for r in RESPONSES {
        let (Some(pm), Some(cm)) = (
            src.thesis_factorial.model(Source::Table5_2.analysis(), "medium", r, None),
            src.corrected_factorial.model(Source::Table5_2.analysis(), "medium", r, None),
        ) else {
            continue;
        };
        for t in src.thesis_factorial.terms.iter().filter(|t| t.model_id == pm.model_id) {
            let c = src.corrected_factorial.term(cm, &t.term).and_then(|t| t.estimate);
            let label = if t.term == "intercept" { "intercept".to_string() } else { term_label(&t.term) };
            let _ = writeln!(s, "| {} | {label} | {} | {} |", symbol(r), num(t.estimate), num(c));
        }
    }
    s
}
