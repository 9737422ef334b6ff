//! The lock-step batch engine: W runs advanced together in `Lanes<W>` (structure of arrays),
//! compiled for the CPU's widest vector unit and chosen at run time. Every path performs the
//! scalar path's IEEE operations in the same order (no FMA contraction: Rust never fuses
//! without `mul_add`), so a lane's results are bit-identical to `simulate` on that run. Paths
//! with hardware FMA divide by shared divisors through their reciprocals, with Markstein's
//! correction ([`crate::lanes::Divisor`]): the same correctly rounded quotients, without the divider.

use super::metrics::{LaneMetrics, MetricsAccumulator};
use super::simulate::{run_grid, simulate_into, simulate_lanes, RunOutcome};
use super::{ModelConfig, Params};
use serde::{Deserialize, Serialize};

/// Which engine path runs a batch.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Engine {
    /// The widest path this CPU supports.
    #[default]
    Auto,
    /// One run at a time (`simulate`).
    Scalar,
    /// 4 lanes, compiled for the baseline target (SSE2 on x86-64), any CPU.
    Portable,
    /// 8 lanes with AVX2 and FMA (two registers per value), 4 without FMA.
    Avx2,
    /// 16 lanes with AVX-512 (two registers per value: two dependency chains hide the latencies).
    Avx512,
}

impl Engine {
    pub const ALL: [Engine; 5] = [Engine::Auto, Engine::Scalar, Engine::Portable, Engine::Avx2, Engine::Avx512];

    pub fn name(self) -> &'static str {
        match self {
            Engine::Auto => "auto",
            Engine::Scalar => "scalar",
            Engine::Portable => "portable",
            Engine::Avx2 => "avx2",
            Engine::Avx512 => "avx512",
        }
    }

    /// Whether this CPU can run the path.
    pub fn available(self) -> bool {
        match self {
            Engine::Auto | Engine::Scalar | Engine::Portable => true,
            #[cfg(target_arch = "x86_64")]
            Engine::Avx2 => std::arch::is_x86_feature_detected!("avx2"),
            #[cfg(target_arch = "x86_64")]
            Engine::Avx512 => {
                std::arch::is_x86_feature_detected!("avx512f")
                    && std::arch::is_x86_feature_detected!("avx512dq")
                    && std::arch::is_x86_feature_detected!("fma")
            }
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

/// Reusable per-thread state: metrics accumulators sized for a step count.
#[derive(Debug, Default)]
pub struct Workspace {
    scalar: Option<MetricsAccumulator>,
    lanes4: Option<LaneMetrics<4>>,
    lanes8: Option<LaneMetrics<8>>,
    lanes16: Option<LaneMetrics<16>>,
    key: Option<(usize, u64, super::MetricsDef)>,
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

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,fma")]
fn lanes16_avx512(p: &[Params; 16], model: &ModelConfig, steps: usize, m: &mut LaneMetrics<16>) -> [RunOutcome; 16] {
    // FMA detected again at run time, not the literal `true`: with the literal, two builds ran at
    // 1.0x and 1.27x main's time, perf showing the lane operations split into 2- and 4-lane pieces
    simulate_lanes::<16>(p, model, steps, has_fma(), m)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn lanes8_avx2_fma(p: &[Params; 8], model: &ModelConfig, steps: usize, m: &mut LaneMetrics<8>) -> [RunOutcome; 8] {
    simulate_lanes::<8>(p, model, steps, has_fma(), m)
}

/// AVX2 on a CPU without FMA: plain division (software `fma` would cost more than the divider).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn lanes4_avx2(p: &[Params; 4], model: &ModelConfig, steps: usize, m: &mut LaneMetrics<4>) -> [RunOutcome; 4] {
    simulate_lanes::<4>(p, model, steps, false, m)
}

/// The baseline target: FMA division only if the whole build enables FMA (`-C target-feature`).
fn lanes4_portable(p: &[Params; 4], model: &ModelConfig, steps: usize, m: &mut LaneMetrics<4>) -> [RunOutcome; 4] {
    simulate_lanes::<4>(p, model, steps, cfg!(target_feature = "fma"), m)
}

#[cfg(target_arch = "x86_64")]
pub(crate) fn has_fma() -> bool {
    std::arch::is_x86_feature_detected!("fma")
}

/// Simulates `points` (in order) on `engine`: whole batches of runs that share their step count
/// in lock-step, the rest (a short tail, or mixed step counts) one by one.
pub fn simulate_many(points: &[Params], model: &ModelConfig, engine: Engine, ws: &mut Workspace) -> Vec<RunOutcome> {
    let engine = engine.resolve();
    let w = engine.lanes();
    let mut out = Vec::with_capacity(points.len());
    let mut i = 0;
    while i < points.len() {
        let (steps, h) = run_grid(&points[i]).expect("validated parameters have whole step counts");
        ws.prepare(model, steps, h);
        let same =
            w > 1 && i + w <= points.len() && points[i..i + w].iter().all(|p| run_grid(p).ok() == Some((steps, h)));
        if !same {
            let acc = ws.scalar.get_or_insert_with(|| MetricsAccumulator::new(model.metrics, steps, h));
            out.push(simulate_into(&points[i], model, steps, h, acc));
            i += 1;
            continue;
        }
        let batch = &points[i..i + w];
        match (engine, w) {
            #[cfg(target_arch = "x86_64")]
            (Engine::Avx512, _) => {
                let m = ws.lanes16.get_or_insert_with(|| LaneMetrics::new(model.metrics, steps, h));
                // SAFETY: `resolve` chose this path only after detecting AVX-512F/DQ and FMA at run time.
                out.extend(unsafe { lanes16_avx512(batch.try_into().expect("16 runs"), model, steps, m) });
            }
            #[cfg(target_arch = "x86_64")]
            (Engine::Avx2, 8) => {
                let m = ws.lanes8.get_or_insert_with(|| LaneMetrics::new(model.metrics, steps, h));
                // SAFETY: `lanes` chose 8 lanes only after detecting AVX2 and FMA at run time.
                out.extend(unsafe { lanes8_avx2_fma(batch.try_into().expect("8 runs"), model, steps, m) });
            }
            #[cfg(target_arch = "x86_64")]
            (Engine::Avx2, _) => {
                let m = ws.lanes4.get_or_insert_with(|| LaneMetrics::new(model.metrics, steps, h));
                // SAFETY: `resolve` chose this path only after detecting AVX2 at run time.
                out.extend(unsafe { lanes4_avx2(batch.try_into().expect("4 runs"), model, steps, m) });
            }
            _ => {
                let m = ws.lanes4.get_or_insert_with(|| LaneMetrics::new(model.metrics, steps, h));
                out.extend(lanes4_portable(batch.try_into().expect("4 runs"), model, steps, m));
            }
        }
        i += w;
    }
    out
}
