//! The designs against independent references: scipy's Sobol', SALib's Saltelli and Morris,
//! pyDOE3's Latin hypercube, central composite and Box–Behnken designs (run from the test through
//! tests/reference/designs.py in the repository's Python venv), plus the structural properties
//! each design promises.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;

use latdyn_sensitivity::lhs::{latin_hypercube, min_distance, MAXIMIN_CANDIDATES};
use latdyn_sensitivity::morris::{MorrisDesign, MorrisRun, MorrisSelection};
use latdyn_sensitivity::rsm::{box_behnken, ccd_alpha, central_composite, Alpha};
use latdyn_sensitivity::saltelli::{Block, SaltelliDesign, SaltelliRun};
use latdyn_sensitivity::sobol_seq::{SobolSequence, MAX_DIMENSION};
use latdyn_sensitivity::DesignError;

const REPO: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

/// The venv interpreter with scipy, SALib and pyDOE3 (created on first use).
fn python() -> &'static Path {
    static PY: OnceLock<PathBuf> = OnceLock::new();
    PY.get_or_init(|| {
        let out = Command::new(Path::new(REPO).join("tests/support/python-env")).output().expect("python-env runs");
        assert!(out.status.success(), "no Python test tools: {}", String::from_utf8_lossy(&out.stderr));
        PathBuf::from(String::from_utf8_lossy(&out.stdout).trim())
    })
}

/// A row-major matrix as exchanged with designs.py.
#[derive(Debug, Clone, PartialEq)]
struct Matrix {
    rows: usize,
    cols: usize,
    values: Vec<f64>,
}

impl Matrix {
    fn from_rows(rows: &[Vec<f64>]) -> Matrix {
        let cols = rows.first().map_or(0, Vec::len);
        Matrix { rows: rows.len(), cols, values: rows.concat() }
    }

    fn row(&self, i: usize) -> &[f64] {
        &self.values[i * self.cols..(i + 1) * self.cols]
    }

    fn encode(&self, buf: &mut Vec<u8>) {
        for v in [self.rows as f64, self.cols as f64].iter().chain(&self.values) {
            buf.extend_from_slice(&v.to_le_bytes());
        }
    }
}

/// Runs `designs.py args…` with `input` on stdin and decodes the matrices it writes.
fn reference(args: &[&str], input: &[Matrix]) -> Vec<Matrix> {
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/reference/designs.py");
    let mut child = Command::new(python())
        .arg(script)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("python runs");
    let mut buf = Vec::new();
    input.iter().for_each(|m| m.encode(&mut buf));
    let mut stdin = child.stdin.take().expect("stdin");
    let writer = std::thread::spawn(move || stdin.write_all(&buf));
    let out = child.wait_with_output().expect("python finishes");
    writer.join().expect("writer").expect("stdin written");
    assert!(out.status.success(), "designs.py {args:?} failed:\n{}", String::from_utf8_lossy(&out.stderr));
    let words: Vec<f64> =
        out.stdout.chunks_exact(8).map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes"))).collect();
    let mut matrices = Vec::new();
    let mut at = 0;
    while at < words.len() {
        let (rows, cols) = (words[at] as usize, words[at + 1] as usize);
        matrices.push(Matrix { rows, cols, values: words[at + 2..at + 2 + rows * cols].to_vec() });
        at += 2 + rows * cols;
    }
    matrices
}

/// Runs several one-matrix commands in one Python process (each start costs a second).
fn reference_batch(commands: &[Vec<String>]) -> Vec<Matrix> {
    let args: Vec<&str> = commands
        .iter()
        .enumerate()
        .flat_map(|(i, c)| (i > 0).then_some("+").into_iter().chain(c.iter().map(String::as_str)))
        .collect();
    let out = reference(&args, &[]);
    assert_eq!(out.len(), commands.len());
    out
}

fn command(words: &[&dyn ToString]) -> Vec<String> {
    words.iter().map(|w| w.to_string()).collect()
}

fn bits(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

// ---------------------------------------------------------------------------------------------
// Sobol' points

fn sobol_points(seq: &SobolSequence, from: u64, n: u64) -> Vec<f64> {
    let mut out = vec![0.0; n as usize * seq.dimension()];
    for (i, row) in out.chunks_exact_mut(seq.dimension()).enumerate() {
        seq.point(from + i as u64, row);
    }
    out
}

#[test]
fn plain_sobol_equals_scipy_bit_for_bit() {
    let n = 1u64 << 12;
    let mut dims: Vec<usize> = (2..=64).collect();
    dims.push(MAX_DIMENSION);
    let args: Vec<String> = std::iter::once(n.to_string()).chain(dims.iter().map(|d| d.to_string())).collect();
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let scipy = reference(&["sobol"].iter().copied().chain(args).collect::<Vec<_>>(), &[]);
    assert_eq!(scipy.len(), dims.len());
    for (&d, want) in dims.iter().zip(&scipy) {
        assert_eq!((want.rows, want.cols), (n as usize, d));
        let seq = SobolSequence::new(d, None).unwrap();
        let got = sobol_points(&seq, 0, n);
        if bits(&got) != bits(&want.values) {
            let i = got.iter().zip(&want.values).position(|(a, b)| a.to_bits() != b.to_bits()).unwrap();
            panic!("d = {d}: point {} coordinate {}: {} vs scipy {}", i / d, i % d, got[i], want.values[i]);
        }
    }
}

/// Whether each of the 2^m points `points[k·d..]` (dimension d) puts exactly one coordinate `dim`
/// in every interval [k/2^m, (k+1)/2^m).
fn one_per_interval(points: &[f64], d: usize, dim: usize, m: u32) -> bool {
    let mut seen = vec![false; 1 << m];
    for p in points.chunks_exact(d) {
        let cell = (p[dim] * f64::from(1u32 << m)) as usize;
        if cell >= seen.len() || std::mem::replace(&mut seen[cell], true) {
            return false;
        }
    }
    true
}

#[test]
fn scrambled_sobol_is_deterministic_seeded_and_in_the_unit_interval() {
    let n = 1 << 10;
    let a = sobol_points(&SobolSequence::new(12, Some(7)).unwrap(), 0, n);
    let again = sobol_points(&SobolSequence::new(12, Some(7)).unwrap(), 0, n);
    let other = sobol_points(&SobolSequence::new(12, Some(8)).unwrap(), 0, n);
    let plain = sobol_points(&SobolSequence::new(12, None).unwrap(), 0, n);
    assert_eq!(bits(&a), bits(&again));
    assert!(a.iter().all(|x| (0.0..1.0).contains(x)));
    for (what, b) in [("another seed", &other), ("the plain sequence", &plain)] {
        let same = a.iter().zip(b.iter()).filter(|(x, y)| x == y).count();
        assert!(same < 4, "{same} coordinates equal to {what}");
    }
    // Each dimension gets its own scramble: no two columns of the scrambled points coincide.
    for i in 0..12 {
        for j in 0..i {
            assert!((0..n as usize).any(|k| a[k * 12 + i] != a[k * 12 + j]), "columns {i} and {j} equal");
        }
    }
    // A block computed on its own equals the same rows of the whole.
    let block = sobol_points(&SobolSequence::new(12, Some(7)).unwrap(), 300, 20);
    assert_eq!(bits(&block), bits(&a[300 * 12..320 * 12]));
}

#[test]
fn scrambled_sobol_keeps_the_net_property() {
    let d = MAX_DIMENSION;
    for seed in [None, Some(1), Some(0xdead_beef)] {
        let seq = SobolSequence::new(d, seed).unwrap();
        let points = sobol_points(&seq, 0, 1 << 12);
        for m in 0..=12u32 {
            // Every aligned block of 2^m points is a (0, m, 1)-net in every dimension.
            for block in [0, (1usize << (12 - m)) - 1] {
                let rows = &points[(block << m) * d..((block + 1) << m) * d];
                for dim in 0..d {
                    assert!(one_per_interval(rows, d, dim, m), "{seed:?}: m = {m}, block {block}, dim {dim}");
                }
            }
        }
        // The first two dimensions form a (0, m, 2)-net: every 2^a × 2^(m−a) box holds one point.
        for m in 1..=12u32 {
            let rows = &points[..(1 << m) * d];
            for a in 0..=m {
                let mut seen = vec![false; 1 << m];
                for p in rows.chunks_exact(d) {
                    let cell = ((p[0] * f64::from(1u32 << a)) as usize) << (m - a)
                        | (p[1] * f64::from(1u32 << (m - a))) as usize;
                    assert!(!std::mem::replace(&mut seen[cell], true), "{seed:?}: 2-D box taken twice, m = {m}");
                }
            }
        }
    }
}

#[test]
fn scrambled_sobol_means_converge_fast() {
    // ∏ (x_i + 1/2) over 6 dimensions has mean 1; Owen-scrambled nets reach an RMS error of
    // order n^(−3/2) on smooth integrands, far below plain Monte Carlo's n^(−1/2).
    let d = 6;
    let f = |p: &[f64]| p.iter().map(|x| x + 0.5).product::<f64>();
    let rms = |m: u32| {
        let sq: f64 = (0..16u64)
            .map(|seed| {
                let pts = sobol_points(&SobolSequence::new(d, Some(seed)).unwrap(), 0, 1 << m);
                let mean = pts.chunks_exact(d).map(f).sum::<f64>() / f64::from(1u32 << m);
                (mean - 1.0).powi(2)
            })
            .sum();
        (sq / 16.0).sqrt()
    };
    let (coarse, fine) = (rms(8), rms(14));
    let mc_error = ((13.0f64 / 12.0).powi(d as i32) - 1.0).sqrt() / 128.0; // σ_f / √(2^14)
    assert!(fine < mc_error / 50.0, "rms {fine} at 2^14 vs Monte Carlo {mc_error}");
    assert!(fine < coarse / 32.0, "rms {coarse} at 2^8, {fine} at 2^14");
}

// ---------------------------------------------------------------------------------------------
// Saltelli

#[test]
fn plain_saltelli_equals_salib_bit_for_bit() {
    let cases: Vec<(usize, u64, bool)> = [2usize, 3, 5]
        .iter()
        .flat_map(|&d| [8u64, 64, 1024].iter().flat_map(move |&n| [(d, n, false), (d, n, true)]))
        .collect();
    let args: Vec<String> =
        cases.iter().flat_map(|&(d, n, s)| [d.to_string(), n.to_string(), u8::from(s).to_string()]).collect();
    let args: Vec<&str> = std::iter::once("saltelli").chain(args.iter().map(String::as_str)).collect();
    let salib = reference(&args, &[]);
    assert_eq!(salib.len(), cases.len());
    for (&(d, n, second), salib) in cases.iter().zip(&salib) {
        let design = SaltelliDesign::new(d, n, second, None).unwrap();
        let rows = if second { 2 * d + 2 } else { d + 2 } as u64;
        assert_eq!((design.rows_per_sample(), design.len(), design.skipped_points()), (rows, n * rows, 0));
        assert_eq!((salib.rows as u64, salib.cols), (design.len(), d), "D = {d}, N = {n}");
        let mut out = vec![0.0; d];
        for r in 0..design.len() {
            design.run(r, &mut out);
            assert_eq!(bits(&out), bits(salib.row(r as usize)), "D = {d}, N = {n}, second order {second}, run {r}");
        }
    }
}

#[test]
fn saltelli_runs_are_labelled_and_cross_sampled() {
    let (d, n) = (3usize, 16u64);
    let design = SaltelliDesign::new(d, n, true, Some(5)).unwrap();
    let base = SobolSequence::new(2 * d, Some(5)).unwrap();
    let mut out = vec![0.0; d];
    let mut ab = vec![0.0; 2 * d];
    let mut names = Vec::new();
    for r in 0..design.len() {
        let run = design.run(r, &mut out);
        base.point(r / 8, &mut ab);
        let (a, b) = ab.split_at(d);
        assert_eq!(run.sample_index, r / 8);
        let want: Vec<f64> = (0..d)
            .map(|j| match (run.block, run.factor) {
                (Block::A, None) => a[j],
                (Block::B, None) => b[j],
                (Block::AB, Some(k)) => {
                    if j == k {
                        b[j]
                    } else {
                        a[j]
                    }
                }
                (Block::BA, Some(k)) => {
                    if j == k {
                        a[j]
                    } else {
                        b[j]
                    }
                }
                other => panic!("run {r}: inconsistent label {other:?}"),
            })
            .collect();
        assert_eq!(bits(&out), bits(&want), "run {r}");
        if r < 8 {
            names.push(format!("{}{}", run.block.name(), run.factor.map_or(String::new(), |f| f.to_string())));
        }
    }
    assert_eq!(names, ["A", "AB0", "AB1", "AB2", "BA0", "BA1", "BA2", "B"]);
    let first_order = SaltelliDesign::new(d, n, false, None).unwrap();
    assert_eq!(first_order.run(8, &mut out), SaltelliRun { sample_index: 1, block: Block::AB, factor: Some(2) });
    assert_eq!(first_order.run(9, &mut out), SaltelliRun { sample_index: 1, block: Block::B, factor: None });
    assert_eq!(first_order.run(10, &mut out), SaltelliRun { sample_index: 2, block: Block::A, factor: None });
}

#[test]
fn saltelli_refuses_bad_sizes() {
    assert_eq!(SaltelliDesign::new(1, 8, false, None).err(), Some(DesignError::TooFewFactors { min: 2, got: 1 }));
    assert_eq!(SaltelliDesign::new(3, 12, false, None).err(), Some(DesignError::NotPowerOfTwo { n: 12 }));
    assert_eq!(SaltelliDesign::new(3, 0, false, None).err(), Some(DesignError::NotPowerOfTwo { n: 0 }));
    let too_many = MAX_DIMENSION / 2 + 1;
    assert_eq!(
        SaltelliDesign::new(too_many, 8, false, None).err(),
        Some(DesignError::DimensionTooHigh { factors: too_many, dimension: 2 * too_many, max: MAX_DIMENSION })
    );
    assert!(SaltelliDesign::new(MAX_DIMENSION / 2, 1 << 62, true, None).is_err());
    assert!(SaltelliDesign::new(MAX_DIMENSION / 2, 1 << 20, true, None).is_ok());
}

// ---------------------------------------------------------------------------------------------
// Morris

fn morris_matrix(design: &MorrisDesign) -> Matrix {
    let rows: Vec<Vec<f64>> = (0..design.len()).map(|r| design.run(r).0.to_vec()).collect();
    Matrix::from_rows(&rows)
}

#[test]
fn morris_trajectories_are_one_at_a_time_on_the_grid() {
    for (d, p, r, selection) in [
        (2, 2, 5, MorrisSelection::Random),
        (3, 4, 10, MorrisSelection::Random),
        (6, 6, 8, MorrisSelection::Optimised { candidates: 30 }),
        (5, 8, 4, MorrisSelection::Optimised { candidates: 5 }),
    ] {
        let design = MorrisDesign::new(d, r, p, 11, selection).unwrap();
        let delta = p as f64 / (2.0 * (p as f64 - 1.0));
        assert_eq!(
            (design.len(), design.factors(), design.levels(), design.delta()),
            ((r * (d + 1)) as u64, d, p, delta)
        );
        for t in 0..r as u64 {
            let mut moved = vec![0; d];
            for s in 0..=d as u64 {
                let (x, at) = design.run(t * (d as u64 + 1) + s);
                assert_eq!(at, MorrisRun { trajectory: t, step: s });
                for &v in x {
                    let k = (v * (p - 1) as f64).round();
                    assert!((0.0..p as f64).contains(&k) && v == k / (p - 1) as f64, "{v} is off the {p}-level grid");
                }
                if s > 0 {
                    let prev = design.run(t * (d as u64 + 1) + s - 1).0;
                    let changed: Vec<usize> = (0..d).filter(|&i| x[i] != prev[i]).collect();
                    assert_eq!(changed.len(), 1, "trajectory {t} step {s} changes {changed:?}");
                    assert!(((x[changed[0]] - prev[changed[0]]).abs() - delta).abs() < 1e-15);
                    moved[changed[0]] += 1;
                }
            }
            assert_eq!(moved, vec![1; d], "trajectory {t}: each factor moves once");
        }
        assert_eq!(design.run(design.len()).0, &[] as &[f64]);
        assert_eq!(design.run(u64::MAX).0, &[] as &[f64]);
    }
}

#[test]
fn morris_levels_are_used_uniformly() {
    for p in [4usize, 6] {
        let (d, r) = (3usize, 4000);
        let design = MorrisDesign::new(d, r, p, 3, MorrisSelection::Random).unwrap();
        let mut count = vec![vec![0usize; p]; d];
        for run in 0..design.len() {
            for (i, &v) in design.run(run).0.iter().enumerate() {
                count[i][(v * (p - 1) as f64).round() as usize] += 1;
            }
        }
        for (i, c) in count.iter().enumerate() {
            for (level, &n) in c.iter().enumerate() {
                let share = n as f64 / design.len() as f64;
                assert!((share - 1.0 / p as f64).abs() < 0.03, "p = {p}, factor {i}, level {level}: share {share}");
            }
        }
    }
}

#[test]
fn morris_is_deterministic_per_seed() {
    for selection in [MorrisSelection::Random, MorrisSelection::Optimised { candidates: 20 }] {
        let a = morris_matrix(&MorrisDesign::new(4, 6, 4, 42, selection).unwrap());
        let b = morris_matrix(&MorrisDesign::new(4, 6, 4, 42, selection).unwrap());
        let c = morris_matrix(&MorrisDesign::new(4, 6, 4, 43, selection).unwrap());
        assert_eq!(bits(&a.values), bits(&b.values));
        assert_ne!(a.values, c.values);
    }
}

#[test]
fn salib_morris_analysis_reads_our_layout() {
    // Y = Σ c_i x_i on x_i ∈ [lo_i, hi_i]: every elementary effect is c_i (hi_i − lo_i), so SALib
    // must return mu = c_i (hi_i − lo_i), mu* = |mu| and sigma = 0 if it pairs our rows as intended.
    let bounds = [(0.0, 1.0), (-2.0, 3.0), (10.0, 10.5), (-1.0, 0.0)];
    let c = [1.5, -0.75, 4.0, 0.0];
    for (p, selection) in [(4, MorrisSelection::Random), (6, MorrisSelection::Optimised { candidates: 40 })] {
        let design = MorrisDesign::new(4, 12, p, 9, selection).unwrap();
        let unit = morris_matrix(&design);
        let mut x = unit.clone();
        for (k, v) in x.values.iter_mut().enumerate() {
            let (lo, hi) = bounds[k % 4];
            *v = lo + *v * (hi - lo);
        }
        let y: Vec<Vec<f64>> =
            x.values.chunks_exact(4).map(|r| vec![r.iter().zip(&c).map(|(a, b)| a * b).sum()]).collect();
        let args: Vec<String> = std::iter::once(p.to_string())
            .chain(bounds.iter().flat_map(|(lo, hi)| [lo.to_string(), hi.to_string()]))
            .collect();
        let args: Vec<&str> = std::iter::once("morris_analyze").chain(args.iter().map(String::as_str)).collect();
        let si = &reference(&args, &[x, Matrix::from_rows(&y)])[0];
        for i in 0..4 {
            let want = c[i] * (bounds[i].1 - bounds[i].0);
            let (mu, mu_star, sigma) = (si.row(0)[i], si.row(1)[i], si.row(2)[i]);
            assert!((mu - want).abs() < 1e-9 * (1.0 + want.abs()), "p = {p}, factor {i}: mu {mu}, want {want}");
            assert!((mu_star - want.abs()).abs() < 1e-9 * (1.0 + want.abs()), "factor {i}: mu* {mu_star}");
            assert!(sigma.abs() < 1e-9 * (1.0 + want.abs()), "factor {i}: sigma {sigma}");
        }
    }
}

#[test]
fn optimised_morris_spreads_more_than_random_and_salib_agrees_on_the_distances() {
    for (d, r, m, seed) in [(3usize, 4usize, 30usize, 1u64), (5, 6, 50, 2), (8, 10, 60, 3)] {
        let pool = MorrisDesign::new(d, m, 4, seed, MorrisSelection::Random).unwrap();
        let random = MorrisDesign::new(d, r, 4, seed, MorrisSelection::Random).unwrap();
        let best = MorrisDesign::new(d, r, 4, seed, MorrisSelection::Optimised { candidates: m }).unwrap();
        let per = (d + 1) * d;
        let pool_m = morris_matrix(&pool);
        // The random design is the pool's first r; the optimised one is r of the pool's members.
        assert_eq!(bits(&morris_matrix(&random).values), bits(&pool_m.values[..r * per]));
        let best_m = morris_matrix(&best);
        let chosen: Vec<usize> = best_m
            .values
            .chunks_exact(per)
            .map(|t| (0..m).find(|&k| pool_m.values[k * per..(k + 1) * per] == *t).expect("a pool member"))
            .collect();
        assert!(chosen.windows(2).all(|w| w[0] < w[1]), "chosen {chosen:?} in draw order");

        let salib = reference(&["morris_local", &d.to_string(), &r.to_string()], &[pool_m]);
        let (dist, salib_pick) = (&salib[0], &salib[1]);
        for a in 0..m {
            for b in 0..m {
                let ours = pool.distance(a, b);
                assert!(
                    (ours - dist.row(a)[b]).abs() <= 1e-6 * ours,
                    "distance {a}–{b}: {ours} vs SALib {}",
                    dist.row(a)[b]
                );
            }
        }
        let pool_ref = &pool;
        let spread = |set: &[usize]| {
            let pairs = set.iter().enumerate().flat_map(|(i, &a)| set[i + 1..].iter().map(move |&b| (a, b)));
            pairs.map(|(a, b)| pool_ref.distance(a, b).powi(2)).sum::<f64>().sqrt()
        };
        assert!((best.spread() - spread(&chosen)).abs() < 1e-9 * best.spread());
        assert!((random.spread() - spread(&(0..r).collect::<Vec<_>>())).abs() < 1e-9 * random.spread());
        assert!(best.spread() > random.spread(), "optimised {} vs random {}", best.spread(), random.spread());
        let salib_set: Vec<usize> = salib_pick.values.iter().map(|&k| k as usize).collect();
        assert!(
            best.spread() >= spread(&salib_set),
            "ours {} vs SALib's local optimum {}",
            best.spread(),
            spread(&salib_set)
        );
        // A local maximum: no exchange of one chosen for one unchosen trajectory raises the spread.
        for out in 0..r {
            for inn in (0..m).filter(|k| !chosen.contains(k)) {
                let mut other = chosen.clone();
                other[out] = inn;
                assert!(spread(&other) <= best.spread() * (1.0 + 1e-12), "swapping {} for {inn} helps", chosen[out]);
            }
        }
    }
}

#[test]
fn morris_refuses_bad_parameters() {
    let out_of_range = |r: Result<MorrisDesign, DesignError>| matches!(r, Err(DesignError::OutOfRange { .. }));
    assert_eq!(
        MorrisDesign::new(1, 4, 4, 0, MorrisSelection::Random).err(),
        Some(DesignError::TooFewFactors { min: 2, got: 1 })
    );
    assert!(out_of_range(MorrisDesign::new(3, 4, 5, 0, MorrisSelection::Random)));
    assert!(out_of_range(MorrisDesign::new(3, 4, 0, 0, MorrisSelection::Random)));
    assert!(out_of_range(MorrisDesign::new(3, 1, 4, 0, MorrisSelection::Random)));
    assert!(out_of_range(MorrisDesign::new(3, 4, 4, 0, MorrisSelection::Optimised { candidates: 4 })));
    assert!(out_of_range(MorrisDesign::new(3, usize::MAX / 2, 4, 0, MorrisSelection::Random)));
}

// ---------------------------------------------------------------------------------------------
// Latin hypercube

/// Whether every column of `m` has exactly one value in each stratum [k/n, (k+1)/n).
fn one_per_stratum(m: &Matrix) -> bool {
    let n = m.rows as f64;
    (0..m.cols).all(|j| {
        let mut column: Vec<f64> = (0..m.rows).map(|i| m.row(i)[j]).collect();
        column.sort_by(f64::total_cmp);
        column.iter().enumerate().all(|(k, &x)| k as f64 / n <= x && x < (k + 1) as f64 / n)
    })
}

#[test]
fn latin_hypercubes_have_one_point_per_stratum_like_pydoe3() {
    // pyDOE3's maximin fails on a single point (no pairwise distance); ours returns the plain one.
    let cases: Vec<(usize, usize, bool)> = [(1usize, 1usize), (2, 3), (10, 4), (37, 2), (200, 7)]
        .iter()
        .flat_map(|&(n, d)| [(n, d, false), (n, d, true)])
        .filter(|&(n, _, maximin)| n > 1 || !maximin)
        .collect();
    let commands: Vec<Vec<String>> = cases
        .iter()
        .map(|&(n, d, maximin)| command(&[&"lhs", &n, &d, &17, &if maximin { "maximin" } else { "none" }]))
        .collect();
    for (&(n, d, maximin), theirs) in cases.iter().zip(&reference_batch(&commands)) {
        let ours = Matrix::from_rows(&latin_hypercube(n, d, 17, maximin).unwrap());
        assert_eq!((ours.rows, ours.cols), (theirs.rows, theirs.cols));
        assert!(one_per_stratum(theirs), "pyDOE3 n = {n}, d = {d}, maximin {maximin}");
        assert!(one_per_stratum(&ours), "ours n = {n}, d = {d}, maximin {maximin}");
    }
    assert!(one_per_stratum(&Matrix::from_rows(&latin_hypercube(1, 3, 17, true).unwrap())));
    // The check itself rejects a design with two points in a stratum.
    assert!(!one_per_stratum(&Matrix::from_rows(&[vec![0.1, 0.2], vec![0.3, 0.9]])));
}

#[test]
fn latin_hypercubes_are_deterministic_and_maximin_helps() {
    let (n, d) = (30, 5);
    let plain = latin_hypercube(n, d, 5, false).unwrap();
    assert_eq!(plain, latin_hypercube(n, d, 5, false).unwrap());
    assert_ne!(plain, latin_hypercube(n, d, 6, false).unwrap());
    let mut some_better = false;
    for seed in 0..20 {
        let plain = latin_hypercube(n, d, seed, false).unwrap();
        let best = latin_hypercube(n, d, seed, true).unwrap();
        assert_eq!(best, latin_hypercube(n, d, seed, true).unwrap());
        assert!(min_distance(&best) >= min_distance(&plain), "seed {seed}");
        some_better |= min_distance(&best) > min_distance(&plain);
    }
    assert!(some_better, "maximin never beat the plain design of {MAXIMIN_CANDIDATES} candidates");
    assert!((min_distance(&[vec![0.0, 0.0], vec![0.3, 0.4], vec![1.0, 1.0]]) - 0.5).abs() < 1e-15);
    assert_eq!(
        latin_hypercube(0, 2, 0, false),
        Err(DesignError::OutOfRange {
            what: "points",
            value: 0.0,
            reason: "a Latin hypercube needs at least one point"
        })
    );
    assert_eq!(latin_hypercube(3, 0, 0, true), Err(DesignError::TooFewFactors { min: 1, got: 0 }));
    assert!(latin_hypercube(usize::MAX, 2, 0, false).is_err());
}

// ---------------------------------------------------------------------------------------------
// Response surfaces

/// Our design equals pyDOE3's: ±1 and 0 to the bit, ±α within 1e-15.
fn assert_same_design(ours: &[Vec<f64>], theirs: &Matrix, what: &str) {
    let ours = Matrix::from_rows(ours);
    assert_eq!((ours.rows, ours.cols), (theirs.rows, theirs.cols), "{what}: shape");
    for (k, (a, b)) in ours.values.iter().zip(&theirs.values).enumerate() {
        let exact = [-1.0, 0.0, 1.0].contains(b);
        assert!(
            if exact { a.to_bits() == b.to_bits() } else { (a - b).abs() <= 1e-15 },
            "{what}: row {} column {}: {a} vs pyDOE3 {b}",
            k / ours.cols,
            k % ours.cols
        );
    }
}

#[test]
fn central_composite_designs_equal_pydoe3() {
    let mut cases = Vec::new();
    for k in 2..=6usize {
        for center in [(0usize, 0usize), (1, 1), (4, 4), (2, 3), (3, 0)] {
            for alpha in [
                (Alpha::Rotatable, "rotatable", "circumscribed"),
                (Alpha::FaceCentered, "orthogonal", "faced"),
                (Alpha::Orthogonal, "orthogonal", "circumscribed"),
            ] {
                cases.push((k, center, alpha));
            }
        }
    }
    let commands: Vec<Vec<String>> =
        cases.iter().map(|&(k, c, (_, name, face))| command(&[&"ccd", &k, &c.0, &c.1, &name, &face])).collect();
    for (&(k, center, (alpha, name, face)), theirs) in cases.iter().zip(&reference_batch(&commands)) {
        let what = format!("ccdesign({k}, center={center:?}, alpha={name}, face={face})");
        assert_same_design(&central_composite(k, alpha, center).unwrap(), theirs, &what);
        let largest = theirs.values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!((ccd_alpha(k, alpha, center) - largest).abs() <= 1e-15, "{what}: alpha");
    }
    assert!((ccd_alpha(2, Alpha::Rotatable, (0, 0)) - 2f64.sqrt()).abs() < 1e-15);
    assert!((ccd_alpha(3, Alpha::Orthogonal, (4, 4)) - (10.0f64 / 3.0).sqrt()).abs() < 1e-15);
    assert_eq!(central_composite(1, Alpha::Rotatable, (1, 1)), Err(DesignError::TooFewFactors { min: 2, got: 1 }));
    assert!(matches!(central_composite(64, Alpha::Rotatable, (1, 1)), Err(DesignError::OutOfRange { .. })));
}

#[test]
fn box_behnken_designs_equal_pydoe3() {
    let cases: Vec<(usize, Option<usize>)> =
        (3..=6usize).flat_map(|k| [None, Some(0), Some(1), Some(5)].map(|c| (k, c))).collect();
    let arg = |c: Option<usize>| c.map_or("default".to_string(), |c| c.to_string());
    let commands: Vec<Vec<String>> = cases.iter().map(|&(k, c)| command(&[&"bbd", &k, &arg(c)])).collect();
    for (&(k, center), theirs) in cases.iter().zip(&reference_batch(&commands)) {
        let what = format!("bbdesign({k}, center={})", arg(center));
        assert_same_design(&box_behnken(k, center).unwrap(), theirs, &what);
    }
    assert_eq!(box_behnken(2, None), Err(DesignError::TooFewFactors { min: 3, got: 2 }));
    assert!(box_behnken(usize::MAX, Some(1)).is_err());
}
