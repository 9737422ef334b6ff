//! A stand-alone 8-lane kernel of the printed code's step (Appendix B: the frozen forces, the
//! four stages, the printed update) on the 2,401-run factorial grid, against latdyn's AVX2 path:
//! the bound issue 27 measures the engine by. Plain `[f64; 8]` loops compiled for AVX2 and FMA,
//! with what the response data need (the 2.5 s window's samples, the running extremes, the
//! steady sample) and nothing else: no flags, no checks, one tire, one formulation, parallel
//! steer. Its steady Vy and Ω must equal latdyn's bit for bit, so both compute the same thing.
//! `cargo run --release -p latdyn-model --example printed_kernel`.

#![allow(clippy::needless_range_loop)]

#[path = "support/grid.rs"]
mod grid;

use latdyn_model::{simulate_many, Engine, ModelConfig, Params, Preset, Workspace, GRAVITY_MPS2};
use std::time::Instant;

const W: usize = 8;
type V = [f64; W];

/// The per-run constants, in the groupings the printed code (and `Vehicle::new`) uses.
struct Constants {
    a: V,
    b: V,
    speed_sq: V,
    steer: V,
    stiffness_front: V,
    stiffness_rear: V,
    mu0: V,
    su_per_weight: V,
    static_front: V,
    static_rear: V,
    axle_front: V,
    axle_rear: V,
    transfer_front: V,
    transfer_rear: V,
    transfer_den: V,
    quad_front: V,
    quad_rear: V,
    b_front: V,
    b_rear: V,
    const_front: V,
    const_rear: V,
    yaw_gain: V,
    yaw_static_front: V,
    yaw_static_rear: V,
    yaw_sq_front: V,
    yaw_sq_rear: V,
    yaw_sq_den: V,
    track: V,
    yaw_arm_front: V,
    yaw_arm_rear: V,
    yaw_diff_front: V,
    yaw_diff_rear: V,
}

fn constants(p: &[Params; W]) -> Constants {
    let lane = |f: &dyn Fn(&Params) -> f64| -> V { std::array::from_fn(|i| f(&p[i])) };
    let g = GRAVITY_MPS2;
    let parts = |p: &Params| {
        let (l, b, m, iz, hh) = (p.wheelbase_m, p.cg_to_rear_axle_m, p.mass_kg, p.yaw_inertia_kgm2, p.cg_height_m);
        let c = 2.0 * p.stability_factor * hh;
        let (krs, krf, mu, su) =
            (p.rear_roll_stiffness_coeff, p.front_roll_stiffness_coeff, p.friction_mu0, p.friction_load_slope);
        let a = l - b;
        let ab = a + b;
        (a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab * ab)
    };
    macro_rules! field {
        (|$a:ident, $b:ident, $m:ident, $iz:ident, $hh:ident, $c:ident, $krs:ident, $krf:ident, $mu:ident, $su:ident, $ab:ident, $ab2:ident| $e:expr) => {
            lane(&|p| {
                #[allow(unused_variables)]
                let ($a, $b, $m, $iz, $hh, $c, $krs, $krf, $mu, $su, $ab, $ab2) = parts(p);
                $e
            })
        };
    }
    Constants {
        a: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| a),
        b: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| b),
        speed_sq: lane(&|p| p.speed_mps * p.speed_mps),
        steer: lane(&|p| p.steer_deg * std::f64::consts::PI / 180.0),
        stiffness_front: lane(&|p| p.front_cornering_stiffness()),
        stiffness_rear: lane(&|p| p.rear_cornering_stiffness()),
        mu0: lane(&|p| p.friction_mu0),
        su_per_weight: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| su / (m * g)),
        static_front: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| m * b * g / (ab * 2.0)),
        static_rear: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| m * a * g / (ab * 2.0)),
        axle_front: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| m * b * g / ab),
        axle_rear: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| m * a * g / ab),
        transfer_front: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| m * b * hh * krf),
        transfer_rear: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| m * a * hh * krs),
        transfer_den: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| ab * c),
        quad_front: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| su * (b * b) * (hh * hh) * (krf * krf)
            / ((c * c) * g * ab2)),
        quad_rear: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| su * (a * a) * (hh * hh) * (krs * krs)
            / ((c * c) * g * ab2)),
        b_front: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| (mu * b * hh * krf / (c * ab))
            - (su * (b * b) * hh * krf / (c * ab2))),
        b_rear: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| (mu * a * hh * krs / (c * ab))
            - (su * (a * a) * hh * krs / (c * ab2))),
        const_front: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| ((su / 4.0) * g * (b * b) / ab2)
            - ((mu / 2.0) * g * b / ab)),
        const_rear: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| ((su / 4.0) * g * (a * a) / ab2)
            - ((mu / 2.0) * g * a / ab)),
        yaw_gain: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| m * a * b / (ab * iz)),
        yaw_static_front: field!(
            |a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| (mu / 2.0) * g - ((su / 4.0) * g * b / ab)
        ),
        yaw_static_rear: field!(
            |a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| (mu / 2.0) * g - ((su / 4.0) * g * a / ab)
        ),
        yaw_sq_front: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| su * b * (hh * hh) * (krf * krf)),
        yaw_sq_rear: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| su * a * (hh * hh) * (krs * krs)),
        yaw_sq_den: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| (c * c) * g * ab),
        track: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| c),
        yaw_arm_front: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| hh * krf),
        yaw_arm_rear: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| hh * krs),
        yaw_diff_front: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| -mu + (su * b / ab)),
        yaw_diff_rear: field!(|a, b, m, iz, hh, c, krs, krf, mu, su, ab, ab2| mu - (su * a / ab)),
    }
}

macro_rules! lanes {
    (|$i:ident| $e:expr) => {{
        let mut out = [0.0f64; W];
        for $i in 0..W {
            out[$i] = $e;
        }
        out
    }};
}

/// Appendix A.1's piece-wise curve as the listing's `if/elseif` chain, as selects.
#[inline(always)]
fn piecewise(slip: V) -> V {
    const P: [(f64, f64); 12] = [
        (0.1, 0.1),
        (0.20, 0.2),
        (0.31, 0.3),
        (0.42, 0.4),
        (0.545, 0.5),
        (0.681, 0.6),
        (0.85, 0.7),
        (1.06, 0.8),
        (1.38, 0.9),
        (2.0, 1.0),
        (3.0, 1.0),
        (8.7, 0.9),
    ];
    let x = lanes!(|i| slip[i].abs());
    let mut f = [P[11].1; W];
    for k in (1..12).rev() {
        let ((p, q), (p0, q0)) = (P[k], P[k - 1]);
        for i in 0..W {
            let segment = if q == q0 { q } else { ((q - q0) / (p - p0)) * (x[i] - p0) + q0 };
            f[i] = select(x[i] <= p, segment, f[i]);
        }
    }
    let origin = P[0].1 / P[0].0;
    for i in 0..W {
        f[i] = select(x[i] <= P[0].0, origin * x[i], f[i]);
    }
    lanes!(|i| select(slip[i] < 0.0, -f[i], select(x[i] <= P[0].0, origin * slip[i], f[i])))
}

/// What one run's response data need, per lane: the window's samples, the extremes, the steady sample.
struct Record {
    keep: usize,
    steady_at: usize,
    vy: Vec<V>,
    yaw: Vec<V>,
    min_vy: V,
    max_vy: V,
    min_yaw: V,
    max_yaw: V,
    max_abs_yaw: V,
    steady: (V, V),
}

impl Record {
    #[inline(always)]
    fn push(&mut self, i: usize, vy: V, yaw: V) {
        if i < self.keep {
            self.vy.push(vy);
            self.yaw.push(yaw);
        }
        for k in 0..W {
            self.min_vy[k] = select(vy[k] < self.min_vy[k], vy[k], self.min_vy[k]);
            self.max_vy[k] = select(vy[k] > self.max_vy[k], vy[k], self.max_vy[k]);
            self.min_yaw[k] = select(yaw[k] < self.min_yaw[k], yaw[k], self.min_yaw[k]);
            self.max_yaw[k] = select(yaw[k] > self.max_yaw[k], yaw[k], self.max_yaw[k]);
            let a = yaw[k].abs();
            self.max_abs_yaw[k] = select(a > self.max_abs_yaw[k], a, self.max_abs_yaw[k]);
        }
        if i == self.steady_at {
            self.steady = (vy, yaw);
        }
    }
}

/// `t` where `m`, else `f`, on the bits: both sides computed, no branch (as latdyn's lanes select).
#[inline(always)]
fn select(m: bool, t: f64, f: f64) -> f64 {
    let mask = (m as u64).wrapping_neg();
    f64::from_bits((t.to_bits() & mask) | (f.to_bits() & !mask))
}

#[inline(always)]
fn clamp(x: f64) -> f64 {
    select(x < 0.0, 0.0, x)
}

/// The printed update y + (k1−y)/3 + 2(k2−y)/3 + (k3−y)/3 + (k4−y)/6, left to right.
#[inline(always)]
fn update(y: f64, a: f64, b: f64, c: f64, d: f64) -> f64 {
    let (third, two_thirds, sixth) = (1.0 / 3.0, 2.0 / 3.0, 1.0 / 6.0);
    y + third * a - third * y + two_thirds * b - two_thirds * y + third * c - third * y + sixth * d - sixth * y
}

/// ᾱ = Cα/(µFz)·tan α, zero on an unloaded wheel.
#[inline(always)]
fn slip(c: &Constants, fz: &V, stiffness: &V, tan: &V) -> V {
    lanes!(|k| {
        let mu = c.mu0[k] - c.su_per_weight[k] * fz[k];
        select(fz[k] == 0.0, 0.0, (stiffness[k] / (mu * fz[k])) * tan[k])
    })
}

/// A step's frozen quadratic and what the stages read with it.
struct Quadratic {
    a: V,
    b: V,
    c: V,
    two_a: V,
    vx: V,
    dvy: V,
    f: [V; 4],
}

/// V̇y (the printed root) and Ω̇ at stage yaw rate `wk`.
#[inline(always)]
fn rates(c: &Constants, q: &Quadratic, wk: &V) -> (V, V) {
    let (qa, qb, qc, two_a, vx, dvy) = (&q.a, &q.b, &q.c, &q.two_a, &q.vx, &q.dvy);
    let [f1, f2, f3, f4] = &q.f;
    let d = lanes!(|k| {
        let bn = 2.0 * qa[k] * vx[k] * wk[k] + qb[k];
        let cn = qc[k] + qa[k] * (vx[k] * vx[k]) * (wk[k] * wk[k]) + vx[k] * wk[k] * (qb[k] + 1.0);
        let root = ((-bn) + ((bn * bn) - 4.0 * qa[k] * cn).sqrt()) / two_a[k];
        select(qa[k].abs() < 1e-5, (-cn) / bn, root)
    });
    let e = lanes!(|k| {
        let x = dvy[k] + vx[k] * wk[k];
        let sq = x * x;
        let dn = c.yaw_gain[k]
            * ((c.yaw_static_front[k] - (c.yaw_sq_front[k] * sq) / c.yaw_sq_den[k]) * (f1[k] + f2[k])
                + ((c.yaw_arm_front[k] * x) / c.track[k]) * c.yaw_diff_front[k] * (f2[k] - f1[k]));
        let en = c.yaw_gain[k]
            * ((c.yaw_static_rear[k] - (c.yaw_sq_rear[k] * sq) / c.yaw_sq_den[k]) * (f3[k] + f4[k])
                + ((c.yaw_arm_rear[k] * x) / c.track[k]) * c.yaw_diff_rear[k] * (f4[k] - f3[k]));
        dn - en
    });
    (d, e)
}

/// The printed code's whole run for 8 lanes: `steps` steps of `h`.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
fn run8(c: &Constants, steps: usize, h: V, rec: &mut Record) {
    let half_h = lanes!(|i| h[i] / 2.0);
    let (mut vy, mut w, mut vy_prev) = ([0.0; W], [0.0; W], [0.0; W]);
    rec.push(0, vy, w);
    for i in 0..steps {
        let dvy = if i == 0 { [0.0; W] } else { lanes!(|k| (vy[k] - vy_prev[k]) / h[k]) };
        let vx = lanes!(|k| (c.speed_sq[k] - vy[k] * vy[k]).sqrt());
        let accel = lanes!(|k| dvy[k] + vx[k] * w[k]);
        let front_kin = lanes!(|k| ((-vy[k]) - c.a[k] * w[k]) / vx[k]);
        let rear_tan = lanes!(|k| ((-vy[k]) + c.b[k] * w[k]) / vx[k]);
        let front_tan = lanes!(|k| front_kin[k] + c.steer[k]);
        let front = lanes!(|k| (c.transfer_front[k] * accel[k]) / c.transfer_den[k]);
        let rear = lanes!(|k| (c.transfer_rear[k] * accel[k]) / c.transfer_den[k]);
        let mut fz1 = lanes!(|k| clamp(c.static_front[k] + front[k]));
        let mut fz2 = lanes!(|k| clamp(c.static_front[k] - front[k]));
        let mut fz3 = lanes!(|k| clamp(c.static_rear[k] - rear[k]));
        let mut fz4 = lanes!(|k| clamp(c.static_rear[k] + rear[k]));
        for k in 0..W {
            fz2[k] = select(fz1[k] == 0.0, c.axle_front[k], fz2[k]);
            fz1[k] = select(fz2[k] == 0.0, c.axle_front[k], fz1[k]);
            fz4[k] = select(fz3[k] == 0.0, c.axle_rear[k], fz4[k]);
            fz3[k] = select(fz4[k] == 0.0, c.axle_rear[k], fz3[k]);
        }
        let f1 = piecewise(slip(c, &fz1, &c.stiffness_front, &front_tan));
        let f2 = piecewise(slip(c, &fz2, &c.stiffness_front, &front_tan));
        let f3 = piecewise(slip(c, &fz3, &c.stiffness_rear, &rear_tan));
        let f4 = piecewise(slip(c, &fz4, &c.stiffness_rear, &rear_tan));
        let qa = lanes!(|k| c.quad_front[k] * (f1[k] + f2[k]) + c.quad_rear[k] * (f3[k] + f4[k]));
        let qb = lanes!(|k| 1.0 - (c.b_front[k] * (f1[k] - f2[k]) - c.b_rear[k] * (f3[k] - f4[k])));
        let qc = lanes!(|k| c.const_front[k] * (f1[k] + f2[k]) + c.const_rear[k] * (f3[k] + f4[k]));
        let two_a = lanes!(|k| 2.0 * qa[k]);
        let q = Quadratic { a: qa, b: qb, c: qc, two_a, vx, dvy, f: [f1, f2, f3, f4] };
        let (d1, e1) = rates(c, &q, &w);
        let k1 = (lanes!(|k| vy[k] + half_h[k] * d1[k]), lanes!(|k| w[k] + half_h[k] * e1[k]));
        let (d2, e2) = rates(c, &q, &k1.1);
        let k2 = (lanes!(|k| vy[k] + half_h[k] * d2[k]), lanes!(|k| w[k] + half_h[k] * e2[k]));
        let (d3, e3) = rates(c, &q, &k2.1);
        let k3 = (lanes!(|k| vy[k] + h[k] * d3[k]), lanes!(|k| w[k] + h[k] * e3[k]));
        let (d4, e4) = rates(c, &q, &k3.1);
        let k4 = (lanes!(|k| vy[k] + h[k] * d4[k]), lanes!(|k| w[k] + h[k] * e4[k]));
        vy_prev = vy;
        vy = lanes!(|k| update(vy[k], k1.0[k], k2.0[k], k3.0[k], k4.0[k]));
        w = lanes!(|k| update(w[k], k1.1[k], k2.1[k], k3.1[k], k4.1[k]));
        rec.push(i + 1, vy, w);
    }
}

#[cfg(target_arch = "x86_64")]
fn main() {
    if !(std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")) {
        eprintln!("this CPU lacks AVX2 or FMA");
        return;
    }
    let points = grid::factorial_2401(Preset::Medium.params());
    assert!(points.iter().all(|p| p.ackermann_pct == 0.0), "the kernel steers parallel");
    let steps = (points[0].duration_s / points[0].step_s).round() as usize;
    let h = points[0].duration_s / steps as f64;
    let keep = ((2.5 / h).round() as usize + 1).min(steps + 1);
    let kernel = || {
        let mut steady = Vec::with_capacity(points.len());
        let mut rec = Record {
            keep,
            steady_at: steps - 1,
            vy: Vec::with_capacity(keep),
            yaw: Vec::with_capacity(keep),
            min_vy: [0.0; W],
            max_vy: [0.0; W],
            min_yaw: [0.0; W],
            max_yaw: [0.0; W],
            max_abs_yaw: [0.0; W],
            steady: ([0.0; W], [0.0; W]),
        };
        for batch in points.chunks_exact(W) {
            let p: [Params; W] = std::array::from_fn(|k| batch[k]);
            rec.vy.clear();
            rec.yaw.clear();
            (rec.min_vy, rec.max_vy) = ([f64::INFINITY; W], [f64::NEG_INFINITY; W]);
            (rec.min_yaw, rec.max_yaw, rec.max_abs_yaw) =
                ([f64::INFINITY; W], [f64::NEG_INFINITY; W], [f64::NEG_INFINITY; W]);
            // SAFETY: AVX2 and FMA were detected above.
            unsafe { run8(&constants(&p), steps, [h; W], &mut rec) };
            std::hint::black_box((&rec.min_vy, &rec.max_vy, &rec.min_yaw, &rec.max_yaw, &rec.max_abs_yaw));
            steady.extend((0..W).map(|k| (rec.steady.0[k], rec.steady.1[k])));
        }
        steady
    };
    let latdyn = || simulate_many(&points, &ModelConfig::THESIS, Engine::Avx2, &mut Workspace::default());
    let (mut best_kernel, mut best_latdyn) = (f64::INFINITY, f64::INFINITY);
    let (mut steady, mut outcomes) = (Vec::new(), Vec::new());
    for _ in 0..7 {
        let t = Instant::now();
        steady = kernel();
        best_kernel = best_kernel.min(t.elapsed().as_secs_f64());
        let t = Instant::now();
        outcomes = latdyn();
        best_latdyn = best_latdyn.min(t.elapsed().as_secs_f64());
    }
    let batched = points.len() / W * W;
    let same = (0..batched).all(|i| {
        let r = &outcomes[i].response;
        r.steady_vy_mps.map(f64::to_bits) == Some(steady[i].0.to_bits())
            && r.steady_yaw_rate_radps.map(f64::to_bits) == Some(steady[i].1.to_bits())
    });
    println!(
        "kernel {best_kernel:.4} s for {batched} runs; latdyn avx2 {best_latdyn:.4} s for {} runs ({:.3}x the kernel per run); steady Vy, Ω bit-identical: {same}",
        points.len(),
        best_latdyn / points.len() as f64 / (best_kernel / batched as f64)
    );
    assert!(same, "the kernel and latdyn disagree");
}

#[cfg(not(target_arch = "x86_64"))]
fn main() {
    eprintln!("x86-64 only");
}
