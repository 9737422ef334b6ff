//! NIST StRD Longley (higher difficulty): latdyn's least squares against the certified values.

use latdyn::analysis::fit_ols;

fn certified() -> Vec<(String, Vec<f64>)> {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/reference/nist-longley/certified.txt"))
            .unwrap();
    text.lines()
        .filter_map(|l| {
            let mut parts = l.split_whitespace();
            let key = parts.next()?.to_string();
            let nums: Vec<f64> = parts.filter_map(|p| p.parse().ok()).collect();
            (!nums.is_empty()).then_some((key, nums))
        })
        .collect()
}

/// NIST's log relative error: the number of correct significant digits.
fn lre(got: f64, cert: f64) -> f64 {
    if got == cert {
        15.0
    } else {
        -((got - cert).abs() / cert.abs()).log10()
    }
}

#[test]
fn longley_coefficients_errors_sigma_r2_and_f_match_nist_to_nine_digits() {
    let data = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/data/reference/nist-longley/longley.csv"))
        .unwrap();
    let rows: Vec<Vec<f64>> =
        data.lines().skip(1).map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 16);
    let y: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    let mut cols = vec![vec![1.0; 16]];
    for j in 1..=6 {
        cols.push(rows.iter().map(|r| r[j]).collect());
    }
    let names: Vec<String> = ["B0", "B1", "B2", "B3", "B4", "B5", "B6"].iter().map(|s| s.to_string()).collect();
    let fit = fit_ols(&names, &cols, &y, true).unwrap();
    let cert = certified();
    let get = |k: &str| cert.iter().find(|(n, _)| n == k).unwrap_or_else(|| panic!("{k} certified")).1.clone();
    let mut worst = f64::INFINITY;
    for (i, name) in names.iter().enumerate() {
        let c = get(name);
        let t = &fit.terms[i];
        let (e, se) = (lre(t.estimate.unwrap(), c[0]), lre(t.std_error.unwrap(), c[1]));
        println!("{name}: estimate LRE {e:.1}, standard error LRE {se:.1}");
        worst = worst.min(e).min(se);
    }
    let sigma = lre(fit.residual_std_error.unwrap(), get("Residual")[0]);
    let r2 = lre(fit.r_squared.unwrap(), get("R-squared")[0]);
    let f = lre(fit.f_statistic.unwrap(), *get("regression").last().unwrap());
    println!("residual sd LRE {sigma:.1}, R² LRE {r2:.1}, F LRE {f:.1}");
    worst = worst.min(sigma).min(r2).min(f);
    println!("fewest correct digits: {worst:.1}");
    assert!(worst >= 9.0, "only {worst:.1} correct significant digits");
    assert_eq!((fit.df_model, fit.df_resid), (6, 9));
}
