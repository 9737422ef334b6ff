//! The Sobol' and Morris estimators against SALib 1.6 (run in the project's Python test venv through
//! `tests/reference/estimators_salib.py`) and against the analytic Ishigami indices.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::OnceLock;

use latdyn_sensitivity::morris_indices::morris;
use latdyn_sensitivity::sobol_indices::{sobol, sobol_convergence, AnalyzeError, Bootstrap, Estimate, SobolIndices};
use rand::{RngExt, SeedableRng};

fn repo(rel: &str) -> PathBuf {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../..")).join(rel)
}

/// The venv interpreter with SALib, set up once by the repository's `tests/support/python-env`.
fn python() -> &'static Path {
    static PY: OnceLock<PathBuf> = OnceLock::new();
    PY.get_or_init(|| {
        let out = Command::new(repo("tests/support/python-env")).output().expect("python-env runs");
        assert!(
            out.status.success(),
            "could not set up the Python test tools: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        PathBuf::from(String::from_utf8(out.stdout).unwrap().trim())
    })
}

/// Runs the SALib reference script and parses its `KEY v1 v2 ...` records.
fn salib(args: &[&str]) -> HashMap<String, Vec<f64>> {
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/reference/estimators_salib.py");
    let out = Command::new(python()).arg(script).args(args).output().expect("python runs");
    assert!(out.status.success(), "estimators_salib.py {args:?} failed:\n{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|line| {
            let mut words = line.split_whitespace();
            let key = words.next().unwrap().to_string();
            (key, words.map(|w| w.parse::<f64>().unwrap_or_else(|_| panic!("bad float {w}"))).collect())
        })
        .collect()
}

/// |ours − theirs| scaled by max(1, |theirs|): absolute for indices, relative for large Morris measures.
fn scaled_diff(ours: f64, theirs: f64) -> f64 {
    (ours - theirs).abs() / theirs.abs().max(1.0)
}

/// SALib's bootstrap seed; ours differ, so conf widths agree only within the bootstrap's own sampling error.
const SALIB_SEED: &str = "12345";
const RESAMPLES: usize = 1000;
/// Seeds of our bootstrap used to measure how much a conf width varies from one set of resamples to another.
const SPREAD_SEEDS: u64 = 32;
/// Allowed distance, in measured standard deviations, of SALib's conf from the mean of ours (see `conf_check`).
const SPREAD_SIGMAS: f64 = 5.0;

/// Point estimates and conf widths flattened as S1, ST, S2 (pairs in order), the layout SALib's script prints.
fn flat(s: &SobolIndices) -> (Vec<f64>, Vec<f64>) {
    let all: Vec<&Estimate> = s.first.iter().chain(s.total.iter()).chain(s.second.iter().map(|(_, _, e)| e)).collect();
    (all.iter().map(|e| e.estimate).collect(), all.iter().map(|e| e.conf).collect())
}

/// Checks SALib's conf widths against ours. Both are Z·sd of R = 1000 bootstrap replicates of the same
/// statistic on the same data, differing only in which resamples were drawn, so they share one sampling
/// distribution. We measure that distribution directly: our conf at `SPREAD_SEEDS` seeds gives a mean m and sd s
/// per index, and SALib's value, an independent draw, must lie within m ± 5·s·√(1 + 1/K) (a prediction interval;
/// per comparison P(|t₃₁| > 5) ≈ 2e-5, so ~100 comparisons fail by chance with probability ~0.2 %).
/// Returns the largest |SALib/m − 1| and the largest s/m, the relative spread a single width has.
fn conf_check(case: &str, salib_conf: &[f64], ours: impl Fn(u64) -> Vec<f64>) -> (f64, f64) {
    let runs: Vec<Vec<f64>> = (1..=SPREAD_SEEDS).map(&ours).collect();
    let k = SPREAD_SEEDS as f64;
    let (mut worst_rel, mut worst_spread) = (0.0f64, 0.0f64);
    for (c, &theirs) in salib_conf.iter().enumerate() {
        let m = runs.iter().map(|r| r[c]).sum::<f64>() / k;
        let s = (runs.iter().map(|r| (r[c] - m).powi(2)).sum::<f64>() / (k - 1.0)).sqrt();
        let bound = SPREAD_SIGMAS * s * (1.0 + 1.0 / k).sqrt();
        assert!((theirs - m).abs() <= bound, "{case}: conf #{c}: SALib {theirs} vs ours {m} ± {s} (bound {bound})");
        assert!(m > 0.0 && s > 0.0, "{case}: conf #{c} has no spread to compare ({m} ± {s})");
        worst_rel = worst_rel.max((theirs / m - 1.0).abs());
        worst_spread = worst_spread.max(s / m);
    }
    (worst_rel, worst_spread)
}

fn boot(seed: u64) -> Bootstrap {
    Bootstrap { resamples: RESAMPLES, confidence: 0.95, seed }
}

#[test]
fn sobol_matches_salib() {
    let mut worst_est = 0.0f64;
    for (d, function) in [(3, "ishigami"), (5, "gfun")] {
        for n in [256usize, 1024] {
            for second in [false, true] {
                let case = format!("D = {d} ({function}), N = {n}, second order {second}");
                let r = salib(&[
                    "sobol",
                    &d.to_string(),
                    &n.to_string(),
                    if second { "1" } else { "0" },
                    &RESAMPLES.to_string(),
                    SALIB_SEED,
                    function,
                ]);
                let y = &r["Y"];
                let ours = sobol(y, d, second, &boot(0)).unwrap();
                assert_eq!(ours.base_samples, n);
                assert_eq!(ours.second.len(), if second { d * (d - 1) / 2 } else { 0 });
                let pairs: Vec<(usize, usize)> = ours.second.iter().map(|&(j, k, _)| (j, k)).collect();
                let expected_pairs: Vec<(usize, usize)> =
                    (0..d).flat_map(|j| (j + 1..d).map(move |k| (j, k))).filter(|_| second).collect();
                assert_eq!(pairs, expected_pairs);

                let mut theirs_est = [r["S1"].clone(), r["ST"].clone()].concat();
                let mut theirs_conf = [r["S1_conf"].clone(), r["ST_conf"].clone()].concat();
                if second {
                    theirs_est.extend(&r["S2"]);
                    theirs_conf.extend(&r["S2_conf"]);
                }
                let (est, _) = flat(&ours);
                assert_eq!(est.len(), theirs_est.len());
                let case_worst = est.iter().zip(&theirs_est).map(|(&a, &b)| scaled_diff(a, b)).fold(0.0, f64::max);
                assert!(
                    case_worst <= 1e-10,
                    "{case}: estimates differ from SALib by {case_worst:e}\n{est:?}\n{theirs_est:?}"
                );
                worst_est = worst_est.max(case_worst);

                let (rel, spread) =
                    conf_check(&case, &theirs_conf, |seed| flat(&sobol(y, d, second, &boot(seed)).unwrap()).1);
                println!("{case}: max |Δ estimate| {case_worst:.1e}; conf: max |SALib/ours − 1| {:.1} %, bootstrap spread of one width up to {:.1} %", 100.0 * rel, 100.0 * spread);
            }
        }
    }
    println!("Sobol' estimates: max difference from SALib {worst_est:.2e}");
}

#[test]
fn sobol_degenerate_outputs_match_salib() {
    for function in ["constant", "abconst"] {
        for second in [false, true] {
            let r = salib(&["sobol", "3", "64", if second { "1" } else { "0" }, "100", SALIB_SEED, function]);
            let ours = sobol(&r["Y"], 3, second, &Bootstrap { resamples: 100, confidence: 0.95, seed: 3 }).unwrap();
            let (est, conf) = flat(&ours);
            let mut theirs = [r["S1"].clone(), r["ST"].clone()].concat();
            let mut theirs_conf = [r["S1_conf"].clone(), r["ST_conf"].clone()].concat();
            if second {
                theirs.extend(&r["S2"]);
                theirs_conf.extend(&r["S2_conf"]);
            }
            // SALib reports exact zeros for every index and conf here; so must we.
            assert!(
                theirs.iter().chain(&theirs_conf).all(|&v| v == 0.0),
                "{function}: SALib gave {theirs:?} {theirs_conf:?}"
            );
            assert_eq!(est, theirs, "{function}, second order {second}");
            assert_eq!(conf, theirs_conf, "{function}, second order {second}");
            assert!(ours.first.iter().all(Estimate::contains_zero));
        }
    }
}

#[test]
fn morris_matches_salib() {
    let (d, r_traj, levels) = (5usize, 50usize, 4usize);
    let r = salib(&[
        "morris",
        &d.to_string(),
        &r_traj.to_string(),
        &levels.to_string(),
        &RESAMPLES.to_string(),
        SALIB_SEED,
    ]);
    let (x, y) = (&r["X"], &r["Y"]);
    let ours = morris(x, y, d, levels, &boot(0)).unwrap();
    assert_eq!(ours.trajectories, r_traj);
    let mut worst = 0.0f64;
    for (name, mine) in [
        ("mu", ours.mu.clone()),
        ("mu_star", ours.mu_star.iter().map(|e| e.estimate).collect()),
        ("sigma", ours.sigma.clone()),
    ] {
        for (j, (&a, &b)) in mine.iter().zip(&r[name]).enumerate() {
            let diff = scaled_diff(a, b);
            assert!(diff <= 1e-10, "{name}[{j}]: ours {a}, SALib {b}");
            worst = worst.max(diff);
        }
    }
    let (rel, spread) = conf_check("morris", &r["mu_star_conf"], |seed| {
        morris(x, y, d, levels, &boot(seed)).unwrap().mu_star.iter().map(|e| e.conf).collect()
    });
    println!(
        "Morris: max |Δ| {worst:.1e}; mu_star_conf: max |SALib/ours − 1| {:.1} %, spread of one width up to {:.1} %",
        100.0 * rel,
        100.0 * spread
    );
    // mu* is an average of |EE|, so it bounds |mu|, and every interval is centred on its estimate.
    for (j, e) in ours.mu_star.iter().enumerate() {
        assert!(e.estimate >= ours.mu[j].abs());
        assert_eq!((e.ci_low, e.ci_high), (e.estimate - e.conf, e.estimate + e.conf));
    }
}

const ISHIGAMI_A: f64 = 7.0;
const ISHIGAMI_B: f64 = 0.1;

fn ishigami(u: &[f64]) -> f64 {
    let x: Vec<f64> = u.iter().map(|v| -std::f64::consts::PI + 2.0 * std::f64::consts::PI * v).collect();
    x[0].sin() + ISHIGAMI_A * x[1].sin().powi(2) + ISHIGAMI_B * x[2].powi(4) * x[0].sin()
}

/// Analytic (S1, ST) of Ishigami with uniform inputs on [−π, π]³.
fn ishigami_truth() -> ([f64; 3], [f64; 3]) {
    let (a, b, pi) = (ISHIGAMI_A, ISHIGAMI_B, std::f64::consts::PI);
    let v1 = 0.5 * (1.0 + b * pi.powi(4) / 5.0).powi(2);
    let v2 = a * a / 8.0;
    let v13 = 8.0 * b * b * pi.powi(8) / 225.0;
    let v = v1 + v2 + v13;
    ([v1 / v, v2 / v, 0.0], [(v1 + v13) / v, v2 / v, v13 / v])
}

/// Ishigami outputs in SALib's second-order run order (A, AB_1..3, BA_1..3, B per base sample) on n base
/// samples of a seeded pseudo-random A and B; a prefix of the runs is the same design on fewer base samples.
fn ishigami_runs(n: usize, seed: u64) -> Vec<f64> {
    let d = 3;
    let mut rng = rand_pcg::Pcg64::seed_from_u64(seed);
    let mut y = Vec::with_capacity(n * (2 * d + 2));
    for _ in 0..n {
        let a: Vec<f64> = (0..d).map(|_| rng.random::<f64>()).collect();
        let b: Vec<f64> = (0..d).map(|_| rng.random::<f64>()).collect();
        y.push(ishigami(&a));
        for j in 0..d {
            let mut ab = a.clone();
            ab[j] = b[j];
            y.push(ishigami(&ab));
        }
        for j in 0..d {
            let mut ba = b.clone();
            ba[j] = a[j];
            y.push(ishigami(&ba));
        }
        y.push(ishigami(&b));
    }
    y
}

/// Fixed before the first run and not tuned. With pure Monte Carlo A/B SALib's normal bootstrap intervals are
/// honest 95 % ones, so at any one seed each of the six misses the truth with probability ≈ 5 %, and at this seed
/// one does: ST[2] = 0.2310 ± 0.0096 against 0.2437 (the x₃⁴ term makes its summands heavy-tailed). Rather than
/// search for a seed where all six hold, the test asserts at most one miss here and checks coverage over
/// `COVERAGE_REPS` independent designs (seeds from this one on), where each index must be covered 180..=199 times
/// of 200: P(Binomial(200, 0.95) < 180) = 1.2e-3 and P(= 200) = 3.5e-5.
const ISHIGAMI_SAMPLE_SEED: u64 = 2002;
const ISHIGAMI_BOOT_SEED: u64 = 1;
const COVERAGE_REPS: u64 = 200;

/// S1 and ST of the three factors as six estimates, with the six true values.
fn six(s: &SobolIndices) -> Vec<Estimate> {
    s.first.iter().chain(&s.total).copied().collect()
}

#[test]
fn ishigami_intervals_cover_the_truth_and_error_shrinks() {
    let (s1, st) = ishigami_truth();
    assert!((s1[0] - 0.3139).abs() < 5e-5 && (s1[1] - 0.4424).abs() < 5e-5);
    assert!((st[0] - 0.5576).abs() < 5e-5 && (st[2] - 0.2437).abs() < 5e-5);
    let truth: Vec<f64> = s1.iter().chain(&st).copied().collect();
    let names = ["S1[0]", "S1[1]", "S1[2]", "ST[0]", "ST[1]", "ST[2]"];
    let big = 1 << 13;
    let y = ishigami_runs(big, ISHIGAMI_SAMPLE_SEED);
    let b = boot(ISHIGAMI_BOOT_SEED);
    let step = 8;

    let full = sobol(&y, 3, true, &b).unwrap();
    let mut misses = 0;
    for ((e, t), name) in six(&full).iter().zip(&truth).zip(names) {
        let inside = e.ci_low <= *t && *t <= e.ci_high;
        misses += usize::from(!inside);
        println!(
            "N = 2^13, seed {ISHIGAMI_SAMPLE_SEED}: {name} = {:.4} ± {:.4}, truth {t:.4}, inside {inside}",
            e.estimate, e.conf
        );
    }
    assert!(misses <= 1, "{misses} of six intervals miss the truth at seed {ISHIGAMI_SAMPLE_SEED}");
    for (j, k, e) in &full.second {
        println!("N = 2^13 S2[{j}{k}] = {:.4} ± {:.4}", e.estimate, e.conf);
    }
    assert!(full.first[2].contains_zero() && !full.first[0].contains_zero() && !full.total[2].contains_zero());

    // Coverage: 200 independent designs at N = 2^13, 200 resamples each (enough for the width of one interval).
    // The same designs give the mean error at N = 2^9 (their prefixes) and 2^13, for the Monte Carlo rate.
    let error = |s: &SobolIndices| -> f64 { six(s).iter().zip(&truth).map(|(e, t)| (e.estimate - t).abs()).sum() };
    let mut covered = [0u64; 6];
    let (mut err_small, mut err_big) = (Vec::new(), Vec::new());
    for rep in 0..COVERAGE_REPS {
        let y = ishigami_runs(big, ISHIGAMI_SAMPLE_SEED + rep);
        let b = Bootstrap { resamples: 200, confidence: 0.95, seed: rep };
        let s = sobol(&y, 3, true, &b).unwrap();
        for (c, (e, t)) in six(&s).iter().zip(&truth).enumerate() {
            covered[c] += u64::from(e.ci_low <= *t && *t <= e.ci_high);
        }
        err_big.push(error(&s));
        err_small.push(error(&sobol(&y[..(1 << 9) * step], 3, true, &b).unwrap()));
    }
    println!("coverage of {names:?} over {COVERAGE_REPS} designs at N = 2^13: {covered:?}");
    for (c, &n) in covered.iter().enumerate() {
        assert!((180..=199).contains(&n), "{}: covered {n} of {COVERAGE_REPS} times", names[c]);
    }
    // 16 times the samples: a Monte Carlo error falls by √16 = 4 (within 4 standard errors of the two means).
    let mean_se = |v: &[f64]| {
        let m = v.iter().sum::<f64>() / v.len() as f64;
        let sd = (v.iter().map(|e| (e - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt();
        (m, sd / (v.len() as f64).sqrt())
    };
    let ((m9, se9), (m13, se13)) = (mean_se(&err_small), mean_se(&err_big));
    let ratio = m9 / m13;
    let ratio_se = ratio * ((se9 / m9).powi(2) + (se13 / m13).powi(2)).sqrt();
    println!("mean sum |error| over {COVERAGE_REPS} designs: N = 2^9 {m9:.4} ± {se9:.4}, 2^13 {m13:.4} ± {se13:.4}, ratio {ratio:.2} ± {ratio_se:.2}");
    // One-sided: slower would mean a biased or inconsistent estimator; somewhat faster (4.3 here) is the small-N
    // bias at 2^9 fading, not a fault.
    assert!(ratio >= 4.0 - 4.0 * ratio_se, "mean error falls only {ratio:.2}× from N = 2^9 to 2^13 (± {ratio_se:.2})");

    let errors: Vec<f64> =
        [9, 11, 13].iter().map(|&p| error(&sobol(&y[..(1 << p) * step], 3, true, &b).unwrap())).collect();
    println!("sum |error| of S1 and ST at N = 2^9, 2^11, 2^13: {errors:?}");
    assert!(errors[2] < errors[0], "error does not shrink from N = 2^9 to 2^13: {errors:?}");

    // The convergence table is the analysis of the N/4, N/2 and N prefixes, bit for bit.
    let table = sobol_convergence(&y, 3, true, &b).unwrap();
    assert_eq!(table.iter().map(|s| s.base_samples).collect::<Vec<_>>(), vec![big / 4, big / 2, big]);
    for s in &table {
        assert_eq!(s, &sobol(&y[..s.base_samples * step], 3, true, &b).unwrap());
    }
}

fn bits(s: &SobolIndices) -> Vec<u64> {
    let (est, conf) = flat(s);
    est.iter().chain(&conf).map(|v| v.to_bits()).collect()
}

#[test]
fn deterministic_per_seed() {
    let y = ishigami_runs(512, 9);
    let b = Bootstrap { resamples: 200, confidence: 0.9, seed: 42 };
    let first = sobol(&y, 3, true, &b).unwrap();
    assert_eq!(bits(&first), bits(&sobol(&y, 3, true, &b).unwrap()));
    let other = sobol(&y, 3, true, &Bootstrap { seed: 43, ..b }).unwrap();
    assert_eq!(flat(&first).0, flat(&other).0, "the point estimates do not depend on the bootstrap");
    assert!(flat(&first).1.iter().zip(&flat(&other).1).all(|(a, c)| a != c), "another seed draws other resamples");
    // A wider level only rescales the widths: the same resamples with another Z.
    let wide = sobol(&y, 3, true, &Bootstrap { confidence: 0.99, ..b }).unwrap();
    let ratio = 2.5758293035489004 / 1.6448536269514722;
    for (a, w) in flat(&first).1.iter().zip(&flat(&wide).1) {
        assert!((w / a - ratio).abs() < 1e-12, "{w} / {a}");
    }

    let (x, ym) = morris_design(6, 3, 4);
    let m = morris(&x, &ym, 3, 4, &b).unwrap();
    assert_eq!(m, morris(&x, &ym, 3, 4, &b).unwrap());
    let m2 = morris(&x, &ym, 3, 4, &Bootstrap { seed: 43, ..b }).unwrap();
    assert_eq!((&m.mu, &m.sigma), (&m2.mu, &m2.sigma));
    assert!(m.mu_star.iter().zip(&m2.mu_star).all(|(a, c)| a.estimate == c.estimate && a.conf != c.conf));
}

/// A small Morris design built here: r trajectories on a p-level grid, each from a base point stepping every
/// factor once by +Δ from the lower half of the grid, in a rotated order, with a quadratic output plus an interaction.
fn morris_design(r: usize, d: usize, levels: usize) -> (Vec<f64>, Vec<f64>) {
    let delta = levels as f64 / (2.0 * (levels - 1) as f64);
    let mut rng = rand_pcg::Pcg64::seed_from_u64(5);
    let (mut x, mut y) = (Vec::new(), Vec::new());
    let f = |p: &[f64]| p.iter().enumerate().map(|(j, v)| (j + 1) as f64 * v * v).sum::<f64>() + p[0] * p[1];
    for _ in 0..r {
        let mut p: Vec<f64> = (0..d).map(|_| rng.random_range(0..levels / 2) as f64 / (levels - 1) as f64).collect();
        let mut order: Vec<usize> = (0..d).collect();
        order.rotate_left(rng.random_range(0..d));
        x.extend(&p);
        y.push(f(&p));
        for &j in &order {
            p[j] = if p[j] + delta <= 1.0 { p[j] + delta } else { p[j] - delta };
            x.extend(&p);
            y.push(f(&p));
        }
    }
    (x, y)
}

#[test]
fn morris_on_a_linear_model_gives_its_slopes() {
    // y = Σ (j+1)·x_j: every elementary effect of factor j is exactly j+1, so mu = mu* = j+1, sigma = conf = 0.
    let (d, levels) = (4, 6);
    let (x, _) = morris_design(10, d, levels);
    let y: Vec<f64> = x.chunks(d).map(|p| p.iter().enumerate().map(|(j, v)| (j + 1) as f64 * v).sum()).collect();
    let m = morris(&x, &y, d, levels, &Bootstrap::default()).unwrap();
    for j in 0..d {
        let slope = (j + 1) as f64;
        assert!((m.mu[j] - slope).abs() < 1e-12 && (m.mu_star[j].estimate - slope).abs() < 1e-12, "{m:?}");
        assert!(m.sigma[j] < 1e-12 && m.mu_star[j].conf < 1e-12, "{m:?}");
    }
    let constant = morris(&x, &vec![2.5; y.len()], d, levels, &Bootstrap::default()).unwrap();
    assert!(constant.mu.iter().chain(&constant.sigma).all(|&v| v == 0.0));
    assert!(constant.mu_star.iter().all(|e| *e == Estimate::new(0.0, 0.0)));
}

#[test]
fn sobol_bad_input_is_an_error() {
    let b = Bootstrap::default();
    assert_eq!(b, Bootstrap { resamples: 100, confidence: 0.95, seed: 0 });
    let y = ishigami_runs(16, 3); // 16 base samples of 8 runs
    assert_eq!(sobol(&y[..127], 3, true, &b), Err(AnalyzeError::WrongLength { len: 127, rows_per_sample: 8 }));
    // Second-order runs read as first-order ones: 128 is no multiple of D + 2 = 5.
    assert_eq!(sobol(&y, 3, false, &b), Err(AnalyzeError::WrongLength { len: 128, rows_per_sample: 5 }));
    assert_eq!(sobol(&y[..8], 3, true, &b), Err(AnalyzeError::TooFewSamples { got: 1, min: 2 }));
    assert_eq!(sobol(&[], 3, true, &b), Err(AnalyzeError::TooFewSamples { got: 0, min: 2 }));
    assert_eq!(sobol(&y, 0, true, &b), Err(AnalyzeError::NoFactors));
    for (row, bad) in [(5, f64::NAN), (77, f64::INFINITY), (127, f64::NEG_INFINITY)] {
        let mut z = y.clone();
        z[row] = bad;
        assert_eq!(sobol(&z, 3, true, &b), Err(AnalyzeError::NonFinite { row }));
    }
    assert_eq!(sobol(&y, 3, true, &Bootstrap { resamples: 1, ..b }), Err(AnalyzeError::TooFewResamples { got: 1 }));
    for c in [0.0, 1.0, -0.5, 1.5] {
        assert_eq!(
            sobol(&y, 3, true, &Bootstrap { confidence: c, ..b }),
            Err(AnalyzeError::BadConfidence { value: c })
        );
    }
    assert!(matches!(
        sobol(&y, 3, true, &Bootstrap { confidence: f64::NAN, ..b }),
        Err(AnalyzeError::BadConfidence { .. })
    ));
    assert_eq!(sobol_convergence(&y[..6 * 8], 3, true, &b), Err(AnalyzeError::NotDivisibleBy4 { base_samples: 6 }));
    assert_eq!(sobol_convergence(&y[..4 * 8], 3, true, &b), Err(AnalyzeError::TooFewSamples { got: 1, min: 2 }));
    // The messages name the numbers involved.
    let msg = AnalyzeError::WrongLength { len: 127, rows_per_sample: 8 }.to_string();
    assert!(msg.contains("127") && msg.contains('8'), "{msg}");

    // A constant output, however it standardises, gives SALib's all-zero result rather than NaN.
    for c in [0.0, 0.1, -3.7e12] {
        let s = sobol(&vec![c; y.len()], 3, true, &b).unwrap();
        assert!(s
            .first
            .iter()
            .chain(&s.total)
            .chain(s.second.iter().map(|(_, _, e)| e))
            .all(|e| *e == Estimate::new(0.0, 0.0)));
    }
}

#[test]
fn morris_bad_input_is_an_error() {
    let (d, levels) = (3, 4);
    let (x, y) = morris_design(5, d, levels);
    let b = Bootstrap::default();
    assert!(morris(&x, &y, d, levels, &b).is_ok());
    assert_eq!(morris(&x, &y[..19], d, levels, &b), Err(AnalyzeError::WrongLength { len: 19, rows_per_sample: 4 }));
    assert_eq!(morris(&x[..12], &y[..4], d, levels, &b), Err(AnalyzeError::TooFewSamples { got: 1, min: 2 }));
    assert_eq!(
        morris(&x[..59], &y, d, levels, &b),
        Err(AnalyzeError::DesignShape { x_len: 59, y_len: 20, factors: 3 })
    );
    assert_eq!(morris(&x, &y, 0, levels, &b), Err(AnalyzeError::NoFactors));
    assert_eq!(morris(&x, &y, d, 1, &b), Err(AnalyzeError::TooFewLevels { levels: 1 }));
    assert_eq!(
        morris(&x, &y, d, levels, &Bootstrap { resamples: 0, ..b }),
        Err(AnalyzeError::TooFewResamples { got: 0 })
    );
    let mut bad_y = y.clone();
    bad_y[7] = f64::NAN;
    assert_eq!(morris(&x, &bad_y, d, levels, &b), Err(AnalyzeError::NonFinite { row: 7 }));
    // Physical (not unit) values, and NaN, in the design.
    let mut bad_x = x.clone();
    bad_x[10] = 1.5;
    assert_eq!(morris(&bad_x, &y, d, levels, &b), Err(AnalyzeError::OutsideUnitCube { row: 3, factor: 1, value: 1.5 }));
    bad_x[10] = f64::NAN;
    assert!(matches!(morris(&bad_x, &y, d, levels, &b), Err(AnalyzeError::OutsideUnitCube { row: 3, factor: 1, .. })));
    // The grid size must be the one the design was built with: Δ = 2/3 for p = 4, not 3/5 for p = 6.
    assert!(matches!(
        morris(&x, &y, d, 6, &b),
        Err(AnalyzeError::StepMismatch { trajectory: 0, step: 0, levels: 6, .. })
    ));
    // A row that repeats its predecessor (no factor moves), and a step moving two factors.
    let mut still = x.clone();
    still.copy_within(0..3, 3);
    assert_eq!(
        morris(&still, &y, d, levels, &b),
        Err(AnalyzeError::NotOneAtATime { trajectory: 0, step: 0, changed: 0 })
    );
    let mut two = x.clone();
    for j in 0..d {
        two[12 + 3 + j] = if x[12 + j] < 0.5 { x[12 + j] + 2.0 / 3.0 } else { x[12 + j] - 2.0 / 3.0 };
    }
    assert!(matches!(
        morris(&two, &y, d, levels, &b),
        Err(AnalyzeError::NotOneAtATime { trajectory: 1, step: 0, changed: 3 })
    ));
    // Factor 0 stepped up and back down, then factor 1: every step is one ±Δ move, but factor 0 moves twice.
    let mut twice = x.clone();
    let base = [x[0], x[1], x[2]];
    let up = |v: f64| if v < 0.5 { v + 2.0 / 3.0 } else { v - 2.0 / 3.0 };
    twice[3..6].copy_from_slice(&[up(base[0]), base[1], base[2]]);
    twice[6..9].copy_from_slice(&base);
    twice[9..12].copy_from_slice(&[base[0], up(base[1]), base[2]]);
    assert_eq!(
        morris(&twice, &y, d, levels, &b),
        Err(AnalyzeError::FactorNotMovedOnce { trajectory: 0, factor: 0, moves: 2 })
    );
}
