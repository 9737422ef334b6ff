//! The lock-step batch engine: W runs advanced together in `Lanes<W>` (structure of arrays),
//! compiled for the CPU's widest vector unit and chosen at run time. Every path performs the
//! scalar path's IEEE operations in the same order (no FMA contraction: Rust never fuses
//! without `mul_add`), so a lane's results are bit-identical to `simulate` on that run. The
//! AVX-512 path (and the portable one built with FMA) divides by shared divisors through their
//! reciprocals, with Markstein's correction ([`crate::lanes::Divisor`]): the same correctly
//! rounded quotients, without the divider; the AVX2 path divides with `/`, faster there.
//!
//! One dispatcher (`dispatch`) serves the step steer ([`simulate_many`]) and the maneuvers: it
//! groups runs by step count and step and sends each group's full batches down the engine's path.

use crate::metrics::{LaneMetrics, MetricsAccumulator, MetricsDef};
use crate::params::Params;
use crate::simulate::{run_grid, simulate_into, simulate_lanes, ModelConfig, RunOutcome};
use serde::{Deserialize, Serialize};

/// Which engine path runs a batch.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[derive(strum::VariantArray, strum::IntoStaticStr, strum::EnumString, strum::Display)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum Engine {
    /// The widest path this CPU supports.
    #[default]
    Auto,
    /// One run at a time (`simulate`).
    Scalar,
    /// 4 lanes, compiled for the baseline target (SSE2 on x86-64), any CPU.
    Portable,
    /// 8 lanes with AVX2 and FMA (two registers per value, true division), 4 without FMA.
    Avx2,
    /// 16 lanes with AVX-512 (two registers per value: two dependency chains hide the latencies).
    Avx512,
}

latdyn_core::named_by_strum!(Engine);

impl Engine {
    /// Whether this CPU can run the path.
    pub fn available(self) -> bool {
        match self {
            Engine::Auto | Engine::Scalar | Engine::Portable => true,
            #[cfg(target_arch = "x86_64")]
            Engine::Avx2 => std::arch::is_x86_feature_detected!("avx2"),
            #[cfg(target_arch = "x86_64")]
            Engine::Avx512 => has_avx512(),
            #[cfg(not(target_arch = "x86_64"))]
            _ => false,
        }
    }

    /// The path that runs: `Auto`, or a path this CPU lacks, becomes the widest available one.
    pub fn resolve(self) -> Engine {
        match self {
            e if e != Engine::Auto && e.available() => e,
            _ => [Engine::Avx512, Engine::Avx2, Engine::Portable]
                .into_iter()
                .find(|e| e.available())
                .unwrap_or(Engine::Scalar),
        }
    }

    /// Runs advanced together.
    pub fn lanes(self) -> usize {
        match self.resolve() {
            Engine::Scalar => 1,
            Engine::Portable => 4,
            #[cfg(target_arch = "x86_64")]
            Engine::Avx2 if has_fma() => 8,
            Engine::Avx2 => 4,
            Engine::Avx512 | Engine::Auto => 16,
        }
    }
}

/// What [`dispatch`] runs: a path's runs (the step steer's, a maneuver's), one at a time or, through
/// [`Lockstep`], at every engine's width.
pub(crate) trait Kernel {
    type Outcome;
    /// Readies the path for runs of `steps` steps of `h` (called before each group).
    fn prepare(&mut self, steps: usize, h: f64);
    /// One run (the scalar engine, and a group's tail).
    fn one(&mut self, point: &Params, steps: usize, h: f64) -> Self::Outcome;
}

/// A path's runs W at a time: lane k gives bit for bit what [`Kernel::one`] gives for
/// `points[k]`. `fma`: the caller is compiled with hardware FMA, so shared divisors divide
/// through their reciprocals. Implementations are `#[inline(always)]`: each engine's
/// `#[target_feature]` function below then holds the path's whole physics, monomorphic.
pub(crate) trait Lockstep<const W: usize>: Kernel {
    fn lanes(&mut self, points: &[Params; W], steps: usize, fma: bool) -> [Self::Outcome; W];
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,fma")]
fn lanes16_avx512<K: Lockstep<16>>(k: &mut K, p: &[Params; 16], steps: usize) -> [K::Outcome; 16] {
    // FMA detected again at run time, not the literal `true`: with the literal, two builds ran at
    // 1.0x and 1.27x main's time, perf showing the lane operations split into 2- and 4-lane pieces
    k.lanes(p, steps, has_fma())
}

/// AVX2 and FMA, dividing with `/`: on an AMD EPYC (Zen 3) the divider beat Markstein's shared
/// reciprocals, 0.667 s against 0.749 s for the printed code's 2,401 runs, and only with the
/// literal `false` (a run-time flag that turned them off ran 0.73 s: the dead Markstein paths cost
/// registers).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn lanes8_avx2_fma<K: Lockstep<8>>(k: &mut K, p: &[Params; 8], steps: usize) -> [K::Outcome; 8] {
    k.lanes(p, steps, false)
}

/// AVX2 on a CPU without FMA: plain division (software `fma` would cost more than the divider).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn lanes4_avx2<K: Lockstep<4>>(k: &mut K, p: &[Params; 4], steps: usize) -> [K::Outcome; 4] {
    k.lanes(p, steps, false)
}

/// The baseline target: FMA division only if the whole build enables FMA (`-C target-feature`).
fn lanes4_portable<K: Lockstep<4>>(k: &mut K, p: &[Params; 4], steps: usize) -> [K::Outcome; 4] {
    k.lanes(p, steps, cfg!(target_feature = "fma"))
}

#[cfg(target_arch = "x86_64")]
fn has_fma() -> bool {
    std::arch::is_x86_feature_detected!("fma")
}

/// Whether the CPU runs [`lanes8_avx2_fma`]'s code.
#[cfg(target_arch = "x86_64")]
pub(crate) fn has_avx2_and_fma() -> bool {
    std::arch::is_x86_feature_detected!("avx2") && has_fma()
}

/// Whether the CPU runs [`lanes16_avx512`]'s code.
#[cfg(target_arch = "x86_64")]
pub(crate) fn has_avx512() -> bool {
    std::arch::is_x86_feature_detected!("avx512f")
        && std::arch::is_x86_feature_detected!("avx512dq")
        && std::arch::is_x86_feature_detected!("avx512vl")
        && has_fma()
}

/// Runs that share their step count and step: `batches` (a whole number of the engine's width,
/// in lock-step) and `singles` (one by one), indices into the points, each in the points' order.
#[derive(Debug, PartialEq)]
struct Group {
    steps: usize,
    h: f64,
    batches: Vec<usize>,
    singles: Vec<usize>,
}

/// What runs must share to share a batch: step count, step (its bits) and [`Params::batch_key`].
type GroupKey = (usize, u64, crate::params::BatchKey);

/// The groups of `points` by (step count, step), ascending; `width` 1 runs every point singly.
fn groups(points: &[Params], width: usize) -> Vec<Group> {
    // runs with property-file tires or a steering-ratio table share a batch only with runs of the same files
    let grid: Vec<GroupKey> = points
        .iter()
        .map(|p| {
            run_grid(p)
                .map(|(n, h)| (n, h.to_bits(), p.batch_key()))
                .expect("validated parameters have whole step counts")
        })
        .collect();
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by_key(|&i| grid[i]);
    order
        .chunk_by(|&i, &j| grid[i] == grid[j])
        .map(|group| {
            let (steps, h, _) = grid[group[0]];
            let whole = if width > 1 { group.len() / width * width } else { 0 };
            Group { steps, h: f64::from_bits(h), batches: group[..whole].to_vec(), singles: group[whole..].to_vec() }
        })
        .collect()
}

/// Runs `points` through `kernel` on `engine`, outcomes in the points' order: runs that share
/// their step count and step (a study may vary `duration_s`; a maneuver's length follows its
/// parameters) go in lock-step batches at the engine's width, each group's tail one by one.
pub(crate) fn dispatch<K>(points: &[Params], engine: Engine, kernel: &mut K) -> Vec<K::Outcome>
where
    K: Lockstep<4> + Lockstep<8> + Lockstep<16>,
{
    let engine = engine.resolve();
    let w = engine.lanes();
    let mut out: Vec<Option<K::Outcome>> = (0..points.len()).map(|_| None).collect();
    for Group { steps, h, batches, singles } in groups(points, w) {
        kernel.prepare(steps, h);
        for idx in batches.chunks(w) {
            let gather = |k: usize| points[idx[k]];
            match (engine, w) {
                #[cfg(target_arch = "x86_64")]
                // SAFETY: `resolve` chose this path only after detecting AVX-512F/DQ and FMA at run time.
                (Engine::Avx512, _) => {
                    place(&mut out, idx, unsafe { lanes16_avx512(kernel, &std::array::from_fn(gather), steps) })
                }
                #[cfg(target_arch = "x86_64")]
                // SAFETY: `lanes` chose 8 lanes only after detecting AVX2 and FMA at run time.
                (Engine::Avx2, 8) => {
                    place(&mut out, idx, unsafe { lanes8_avx2_fma(kernel, &std::array::from_fn(gather), steps) })
                }
                #[cfg(target_arch = "x86_64")]
                // SAFETY: `resolve` chose this path only after detecting AVX2 at run time.
                (Engine::Avx2, _) => {
                    place(&mut out, idx, unsafe { lanes4_avx2(kernel, &std::array::from_fn(gather), steps) })
                }
                _ => place(&mut out, idx, lanes4_portable(kernel, &std::array::from_fn(gather), steps)),
            }
        }
        for &i in &singles {
            out[i] = Some(kernel.one(&points[i], steps, h));
        }
    }
    out.into_iter().map(|o| o.expect("every run simulated")).collect()
}

/// Puts a batch's outcomes at their points' places.
fn place<T, const N: usize>(out: &mut [Option<T>], idx: &[usize], results: [T; N]) {
    for (&i, r) in idx.iter().zip(results) {
        out[i] = Some(r);
    }
}

/// Reusable per-thread state of the step steer: metrics accumulators sized for a step count.
#[derive(Debug, Default)]
pub struct Workspace {
    scalar: Option<MetricsAccumulator>,
    lanes4: Option<LaneMetrics<4>>,
    lanes8: Option<LaneMetrics<8>>,
    lanes16: Option<LaneMetrics<16>>,
    key: Option<(usize, u64, MetricsDef)>,
}

impl Workspace {
    /// Drops accumulators sized for another step count, step or definition.
    fn prepare(&mut self, model: &ModelConfig, steps: usize, h: f64) {
        let key = Some((steps, h.to_bits(), model.metrics));
        if self.key != key {
            *self = Workspace { key, ..Workspace::default() };
        }
    }
}

/// The step steer through a [`Workspace`].
struct StepSteer<'a> {
    model: &'a ModelConfig,
    ws: &'a mut Workspace,
    /// The current group's step, for the accumulators.
    h: f64,
}

/// The lock-step step steer at each width, with that width's accumulator.
macro_rules! step_steer_lanes {
    ($($w:literal => $slot:ident),*) => {$(
        impl Lockstep<$w> for StepSteer<'_> {
            #[inline(always)]
            fn lanes(&mut self, p: &[Params; $w], steps: usize, fma: bool) -> [RunOutcome; $w] {
                let (model, h) = (self.model, self.h);
                let m = self.ws.$slot.get_or_insert_with(|| LaneMetrics::new(model.metrics, steps, h));
                simulate_lanes::<$w>(p, model, steps, fma, m)
            }
        }
    )*};
}
step_steer_lanes!(4 => lanes4, 8 => lanes8, 16 => lanes16);

impl Kernel for StepSteer<'_> {
    type Outcome = RunOutcome;

    fn prepare(&mut self, steps: usize, h: f64) {
        self.ws.prepare(self.model, steps, h);
        self.h = h;
    }

    fn one(&mut self, p: &Params, steps: usize, h: f64) -> RunOutcome {
        let acc = self.ws.scalar.get_or_insert_with(|| MetricsAccumulator::new(self.model.metrics, steps, h));
        simulate_into(p, self.model, steps, h, acc)
    }
}

/// Simulates `points` (outcomes in their order) on `engine` through the dispatcher: runs sharing
/// their step count and step in lock-step batches, each group's tail one by one.
pub fn simulate_many(points: &[Params], model: &ModelConfig, engine: Engine, ws: &mut Workspace) -> Vec<RunOutcome> {
    dispatch(points, engine, &mut StepSteer { model, ws, h: f64::NAN })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Preset;
    use crate::simulate::simulate;
    use latdyn_core::Named;

    /// Points whose step counts alternate (a study varying `duration_s`), `mass_kg` their index.
    fn alternating_durations(n: usize) -> Vec<Params> {
        (0..n)
            .map(|i| {
                let mut p = Preset::ALL[i % 3].params();
                p.duration_s = [0.5, 0.75, 1.0][i % 3];
                p.steer_deg = if i % 2 == 0 { 2.0 } else { -3.0 };
                p.mass_kg = 1000.0 + i as f64;
                p
            })
            .collect()
    }

    /// Records which points a dispatch ran in lanes and which alone; a run's outcome is its index.
    #[derive(Default)]
    struct Recorder {
        in_lanes: Vec<usize>,
        alone: Vec<usize>,
        steps: usize,
    }

    fn index(p: &Params) -> usize {
        (p.mass_kg - 1000.0) as usize
    }

    impl Kernel for Recorder {
        type Outcome = usize;
        fn prepare(&mut self, steps: usize, _h: f64) {
            self.steps = steps;
        }
        fn one(&mut self, p: &Params, steps: usize, _h: f64) -> usize {
            assert_eq!(steps, self.steps);
            self.alone.push(index(p));
            index(p)
        }
    }

    impl<const W: usize> Lockstep<W> for Recorder {
        fn lanes(&mut self, p: &[Params; W], steps: usize, _fma: bool) -> [usize; W] {
            assert!(p.iter().all(|q| q.steps() == Some(steps)), "a batch shares its step count");
            self.in_lanes.extend(p.iter().map(index));
            p.map(|q| index(&q))
        }
    }

    #[test]
    fn runs_of_different_step_counts_are_grouped_into_full_batches() {
        // 3 step counts of 9 runs each, interleaved: nothing consecutive shares a step count
        let points = alternating_durations(27);
        let mut rec = Recorder::default();
        let out = dispatch(&points, Engine::Portable, &mut rec);
        assert_eq!(out, (0..27).collect::<Vec<_>>(), "outcomes in the points' order");
        assert_eq!(rec.in_lanes.len(), 24, "two batches of 4 per step count");
        assert_eq!(rec.alone.len(), 3, "one tail run per step count");
        let mut all: Vec<usize> = rec.in_lanes.iter().chain(&rec.alone).copied().collect();
        all.sort();
        assert_eq!(all, (0..27).collect::<Vec<_>>(), "every run once");

        let mut rec = Recorder::default();
        assert_eq!(dispatch(&points, Engine::Scalar, &mut rec), (0..27).collect::<Vec<_>>());
        assert!(rec.in_lanes.is_empty() && rec.alone.len() == 27, "the scalar engine runs every point alone");
    }

    fn bits(o: &RunOutcome) -> (crate::simulate::RunStatus, Option<u64>, Vec<Option<u64>>) {
        (o.status, o.status_time_s.map(f64::to_bits), o.response.values().iter().map(|v| v.map(f64::to_bits)).collect())
    }

    #[test]
    fn a_study_varying_duration_runs_in_lanes_bit_for_bit_as_one_run_at_a_time() {
        let points = alternating_durations(40);
        let one: Vec<_> = points.iter().map(|p| bits(&simulate(p, &ModelConfig::THESIS).unwrap())).collect();
        for &engine in Engine::ALL.iter().filter(|e| e.available()) {
            let mut ws = Workspace::default();
            let many = simulate_many(&points, &ModelConfig::THESIS, engine, &mut ws);
            assert_eq!(many.iter().map(bits).collect::<Vec<_>>(), one, "{engine}");
        }
    }
}
