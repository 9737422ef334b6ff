//! The four-wheel model of chapter 4: normal loads (eqs. 4.3–4.6), friction (A.28), normalized
//! slip (A.9–A.11), and the equations of motion (4.1–4.2) in the printed code's form: the lateral
//! equation as a quadratic in V̇y (coefficients A, B, C_) and the yaw equation as Ω̇ = DN − EN.
//!
//! Every expression is grouped as MATLAB evaluates the printed line (left to right), so the
//! `thesis` formulation reproduces Appendix B to the last bit the arithmetic allows.

use crate::lanes::{pow2, Divisor, Mask, Pair, Real};
use crate::params::{Params, GRAVITY_MPS2};
use crate::relaxation::RelaxationLength;
use crate::steering::SteeringRatioTable;
use crate::tire::{MfLateral, MfWheels, TireModel, TireSide};
use serde::{Deserialize, Serialize};

/// Which equations of motion are solved.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[derive(strum::VariantArray, strum::IntoStaticStr, strum::EnumString, strum::Display)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum Formulation {
    /// Appendix B exactly as printed: CN = C_ + A·Vx²Ω² + Vx·Ω·(B + 1) (i.e. m(V̇y + 2VxΩ) = ΣFy)
    /// and `B = 1-( P*(f1-f2) - Q*(f3-f4) )` with its outer parentheses.
    Thesis,
    /// Eq. 4.1 as written, m(V̇y + VxΩ) = ΣFy with the loads of eqs. 4.3–4.6:
    /// CN = C_ + A·Vx²Ω² + B·Vx·Ω and B = 1 − P(f1 − f2) − Q(f4 − f3).
    #[default]
    Corrected,
    /// `thesis` with the sign of B's rear term flipped, B = 1 − P(f1 − f2) − Q(f3 − f4): the
    /// listing read without its outer parentheses. Kept as evidence in the grau2002 report.
    ThesisBRearSignFlipped,
}

latdyn_core::named_by_strum!(Formulation);

impl Formulation {
    /// Whether CN carries the printed Vx·Ω·(B + 1) instead of B·Vx·Ω.
    fn doubled_centripetal(self) -> bool {
        !matches!(self, Formulation::Corrected)
    }

    /// Whether V̇y is taken as 2·CN/(−BN − √D) (where BN ≥ 0 in every lane), the quadratic's root
    /// without cancellation; the printed formulations keep (−BN + √D)/(2A) and its |A| < 1e-5 branch.
    fn cancellation_free_root(self) -> bool {
        matches!(self, Formulation::Corrected)
    }

    /// Whether B's rear difference enters with its sign flipped, −Q(f3 − f4) overall, rather
    /// than as eqs. 4.5–4.6 (and the printed parentheses) give.
    fn b_rear_sign_flipped(self) -> bool {
        matches!(self, Formulation::ThesisBRearSignFlipped)
    }
}

/// Per-run constants, each computed once in the grouping the printed code uses.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Vehicle<R> {
    /// a = l − b: mass centre to front axle, m.
    pub cg_to_front_axle_m: R,
    /// b, m.
    pub cg_to_rear_axle_m: R,
    /// m, kg (for [`Vehicle::direct_forces`]).
    #[cfg(test)]
    mass_kg: R,
    /// V², (m/s)².
    speed_sq: R,
    /// δ in radians (`Delta*pi/180`).
    pub steer_rad: R,
    /// Ackermann share of the front geometry, a fraction (0: parallel steer).
    pub ackermann_share: R,
    /// c/(2l): half the track over the wheelbase, for the Ackermann angles.
    half_track_over_wheelbase: R,
    /// Cα,f and Cα,r, N/rad: the front wheels' (1, 2) and the rear wheels' (3, 4).
    pub cornering_stiffness_front: R,
    pub cornering_stiffness_rear: R,
    /// c_s in rad per N of front-axle lateral force (0: rigid steering).
    pub steering_compliance: R,
    /// Whether some lane has a steering system (compliance or a variable ratio; else the steer
    /// is the input's).
    pub(crate) steering_system: bool,
    /// The steering-ratio table of every lane (the engines group runs by it), and i0.
    steering_table: Option<&'static SteeringRatioTable>,
    steering_ratio: R,
    /// µ0 of the front and rear wheels (1 on an axle with a file tire, whose force is Fy0/Fz).
    mu0_front: R,
    mu0_rear: R,
    /// m·b·g/((a+b)·2) and m·a·g/((a+b)·2): static load per front / rear wheel, N.
    pub static_load_front_n: R,
    pub static_load_rear_n: R,
    /// m·b·g/(a+b) and m·a·g/(a+b): whole axle load handed to a wheel whose partner lifts, N.
    pub axle_load_front_n: R,
    pub axle_load_rear_n: R,
    /// m·b·h·krf and m·a·h·krs: numerators of the load transfer per unit lateral acceleration.
    transfer_front: R,
    transfer_rear: R,
    /// (a+b)·c.
    transfer_den: Divisor<R>,
    /// su/(m·g): the code's friction slope per newton (A.28 prints Fz/W instead); front, rear
    /// (0 on an axle with a file tire).
    su_per_weight_front: R,
    su_per_weight_rear: R,
    /// The property-file tires of the front and rear axles (every lane names the same files).
    file_tires: FileTires<R>,
    /// The tires' relaxation length, where their slip lags (the engines group runs by it).
    pub(crate) relaxation: Option<RelaxationLength<R>>,
    /// Coefficients of A (front, rear).
    quad_front: R,
    quad_rear: R,
    /// P and Q: coefficients of B's front and rear differences.
    b_front: R,
    b_rear: R,
    /// Coefficients of C_ (front, rear).
    const_front: R,
    const_rear: R,
    /// m·a·b/((a+b)·Iz).
    yaw_gain: R,
    /// (µ/2)g − (su/4)g·b/(a+b) and the rear counterpart with a.
    yaw_static_front: R,
    yaw_static_rear: R,
    /// su·b·h²·krf² and su·a·h²·krs².
    yaw_sq_front: R,
    yaw_sq_rear: R,
    /// c²·g·(a+b).
    yaw_sq_den: Divisor<R>,
    /// c, as the divisor of the yaw equation's arms.
    track_divisor: Divisor<R>,
    /// Whether per-step divisors (h, 2A, Vx) share reciprocals too: the FMA batch paths.
    pub(crate) fma: bool,
    /// h·krf and h·krs.
    yaw_arm_front: R,
    yaw_arm_rear: R,
    /// −µ + su·b/(a+b) and µ − su·a/(a+b).
    yaw_diff_front: R,
    yaw_diff_rear: R,
    /// The six numerator constants of the divisions by (a+b)·c, c²·g·(a+b) and c (transfer_*,
    /// yaw_sq_*, yaw_arm_*) are ±0 or in [`ACCEL_PRODUCT_RANGE`] in every lane.
    accel_products_in_range: bool,
}

/// Magnitudes of the numerator constants and of X for which every numerator constant·X and
/// constant·X² is ±0 or within the shared dividend range, 2^±600 inside 2^±700: so one check of X
/// vouches for all six dividends of a load-transfer and yaw evaluation.
pub(crate) const ACCEL_PRODUCT_RANGE: (f64, f64) = (pow2(-300), pow2(300));
/// The range of X (±0 aside) that [`ACCEL_PRODUCT_RANGE`] pairs with.
pub(crate) const ACCEL_RANGE: (f64, f64) = (pow2(-150), pow2(150));

/// The file tire of an axle's two wheels, with each lane's scaling and pressure; lanes of one
/// batch name the same files (the engines group runs by them).
#[inline(always)]
fn file_tire<R: Real>(params: &impl Fn(usize) -> Params, front: bool) -> Option<MfWheels<Pair<R>>> {
    let first = params(0);
    let file = if front { first.tires.front } else { first.tires.rear }?;
    // each wheel's half of the pair holds the batch's lanes
    let tires = MfLateral::new(|i| {
        let p = params(i % R::LANES);
        debug_assert_eq!(p.tires.key(), first.tires.key(), "a batch mixes tire files");
        (file, if front { p.front_tire_scaling } else { p.rear_tire_scaling }, p.tire_pressure_pa)
    });
    let wheels = if front { [TireSide::Left, TireSide::Right] } else { [TireSide::Right, TireSide::Left] };
    Some(MfWheels::axle(tires, file.side, wheels))
}

/// The axles' property-file tires: both as one evaluation where both axles have one (the four
/// wheels' chains overlap: a file-tire run 10 % faster on `avx2` and `avx512`), else each its own.
#[derive(Clone, Copy, Debug)]
enum FileTires<R> {
    Axles { front: Option<MfWheels<Pair<R>>>, rear: Option<MfWheels<Pair<R>>> },
    Car(MfWheels<Pair<Pair<R>>>),
}

impl<R: Real> FileTires<R> {
    fn new(front: Option<MfWheels<Pair<R>>>, rear: Option<MfWheels<Pair<R>>>) -> Self {
        match (&front, &rear) {
            (Some(f), Some(r)) => MfWheels::car(f, r).map_or(FileTires::Axles { front, rear }, FileTires::Car),
            _ => FileTires::Axles { front, rear },
        }
    }
}

/// Wheels' (tan α, f = Fy0(α, Fz)/Fz) of file tires, both 0 on an unloaded wheel, all evaluated
/// side by side (`P`, a [`Pair`] of `R` or of pairs: their chains of divisions and
/// transcendentals overlap). Out of line (inlined into every kernel, it ran the model crate's
/// release build past 20 minutes), and for an engine's lanes compiled with that engine's target
/// features: a closure or a plain function out of line is compiled for the baseline (a closure
/// here was, and took 80 % of a file-tire run on `avx2`).
#[inline(always)]
fn file_wheels<R: Real, P: Real>(file: &MfWheels<P>, tan: P, fz: P) -> (P, P) {
    #[cfg(target_arch = "x86_64")]
    {
        if R::LANES == 8 && crate::batch::has_avx2_and_fma() {
            // SAFETY: the CPU has AVX2 and FMA (checked above).
            return unsafe { file_wheels_avx2(file, tan, fz) };
        }
        if R::LANES == 16 && crate::batch::has_avx512() {
            // SAFETY: the CPU has the AVX-512 path's features (checked above).
            return unsafe { file_wheels_avx512(file, tan, fz) };
        }
    }
    file_wheels_baseline(file, tan, fz)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline(never)]
fn file_wheels_avx2<P: Real>(file: &MfWheels<P>, tan: P, fz: P) -> (P, P) {
    file_wheels_at(file, tan, fz)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512dq,avx512vl,fma")]
#[inline(never)]
fn file_wheels_avx512<P: Real>(file: &MfWheels<P>, tan: P, fz: P) -> (P, P) {
    file_wheels_at(file, tan, fz)
}

#[inline(never)]
fn file_wheels_baseline<P: Real>(file: &MfWheels<P>, tan: P, fz: P) -> (P, P) {
    file_wheels_at(file, tan, fz)
}

/// [`file_wheels`]'s body: the slips' tangents and the normalized forces.
#[inline(always)]
fn file_wheels_at<P: Real>(file: &MfWheels<P>, tan: P, fz: P) -> (P, P) {
    let zero = P::splat(0.0);
    let f = file.force_per_load(tan, fz);
    let unloaded = fz.eq(zero);
    (P::select(unloaded, zero, tan), P::select(unloaded, zero, f))
}

/// The steering-ratio table of a batch's lanes (they share it: the engines group runs by it).
fn steering_table<R: Real>(params: &impl Fn(usize) -> Params) -> Option<&'static SteeringRatioTable> {
    let first = params(0).steering_ratio_table;
    let addr = |t: Option<&'static SteeringRatioTable>| t.map(|t| t as *const SteeringRatioTable);
    debug_assert!((0..R::LANES).all(|i| addr(params(i).steering_ratio_table) == addr(first)), "a batch mixes tables");
    first
}

impl<R: Real> Vehicle<R> {
    /// Builds the constants for `R::LANES` runs, lane `i` from `params(i)`.
    #[inline(always)]
    pub(crate) fn new(params: impl Fn(usize) -> Params) -> Self {
        let get = |f: fn(&Params) -> f64| R::from_fn(|i| f(&params(i)));
        Self::from_getter(&params, get)
    }

    /// Builds the constants from `get`, which gives each parameter's value (the field one getter
    /// reads) as an `R`: a dual number seeds the parameters' derivatives here. `params` gives
    /// what is no number (the tire files, whether any lane is compliant).
    #[inline(always)]
    pub(crate) fn from_getter(params: &impl Fn(usize) -> Params, get: impl Fn(fn(&Params) -> f64) -> R) -> Self {
        let s = R::splat;
        let l = get(|p| p.wheelbase_m);
        let b = get(|p| p.cg_to_rear_axle_m);
        let m = get(|p| p.mass_kg);
        let iz = get(|p| p.yaw_inertia_kgm2);
        let hh = get(|p| p.cg_height_m);
        let c = s(2.0) * get(|p| p.stability_factor) * hh;
        let krs = get(|p| p.rear_roll_stiffness_coeff);
        // krf enters each front term as krs enters its rear counterpart; × 1 is exact, so the
        // default leaves every constant bit for bit what it was
        let krf = get(|p| p.front_roll_stiffness_coeff);
        // an axle with a file tire takes its force Fy0(α, Fz) as f·Fz: µ = 1 and su = 0 there
        // (each axle's constants below use its own µ and su; without file tires, the same values)
        let mu_f = get(|p| if p.tires.front.is_some() { 1.0 } else { p.friction_mu0 });
        let su_f = get(|p| if p.tires.front.is_some() { 0.0 } else { p.friction_load_slope });
        let mu_r = get(|p| if p.tires.rear.is_some() { 1.0 } else { p.friction_mu0 });
        let su_r = get(|p| if p.tires.rear.is_some() { 0.0 } else { p.friction_load_slope });
        let v = get(|p| p.speed_mps);
        let delta = get(|p| p.steer_deg);
        let g = s(GRAVITY_MPS2);
        let a = l - b;
        let ab = a + b;
        let ab2 = ab * ab;
        let pi = s(std::f64::consts::PI);
        Vehicle {
            cg_to_front_axle_m: a,
            cg_to_rear_axle_m: b,
            #[cfg(test)]
            mass_kg: m,
            speed_sq: v * v,
            steer_rad: delta * pi / s(180.0),
            ackermann_share: get(|p| p.ackermann_pct) / s(100.0),
            half_track_over_wheelbase: c / (s(2.0) * l),
            cornering_stiffness_front: get(|p| p.front_cornering_stiffness()),
            cornering_stiffness_rear: get(|p| p.rear_cornering_stiffness()),
            steering_compliance: get(|p| p.steering_compliance_rad_per_n()),
            steering_system: (0..R::LANES).any(|i| params(i).has_steering_system()),
            steering_table: steering_table::<R>(params),
            steering_ratio: get(|p| p.steering_ratio),
            mu0_front: mu_f,
            mu0_rear: mu_r,
            static_load_front_n: m * b * g / (ab * s(2.0)),
            static_load_rear_n: m * a * g / (ab * s(2.0)),
            axle_load_front_n: m * b * g / ab,
            axle_load_rear_n: m * a * g / ab,
            transfer_front: m * b * hh * krf,
            transfer_rear: m * a * hh * krs,
            transfer_den: Divisor::plain(ab * c),
            su_per_weight_front: su_f / (m * g),
            su_per_weight_rear: su_r / (m * g),
            file_tires: FileTires::new(file_tire(params, true), file_tire(params, false)),
            relaxation: RelaxationLength::new(params, get(|p| p.relaxation_length_m)),
            quad_front: su_f * (b * b) * (hh * hh) * (krf * krf) / ((c * c) * g * ab2),
            quad_rear: su_r * (a * a) * (hh * hh) * (krs * krs) / ((c * c) * g * ab2),
            b_front: (mu_f * b * hh * krf / (c * ab)) - (su_f * (b * b) * hh * krf / (c * ab2)),
            b_rear: (mu_r * a * hh * krs / (c * ab)) - (su_r * (a * a) * hh * krs / (c * ab2)),
            const_front: ((su_f / s(4.0)) * g * (b * b) / ab2) - ((mu_f / s(2.0)) * g * b / ab),
            const_rear: ((su_r / s(4.0)) * g * (a * a) / ab2) - ((mu_r / s(2.0)) * g * a / ab),
            yaw_gain: m * a * b / (ab * iz),
            yaw_static_front: (mu_f / s(2.0)) * g - ((su_f / s(4.0)) * g * b / ab),
            yaw_static_rear: (mu_r / s(2.0)) * g - ((su_r / s(4.0)) * g * a / ab),
            yaw_sq_front: su_f * b * (hh * hh) * (krf * krf),
            yaw_sq_rear: su_r * a * (hh * hh) * (krs * krs),
            yaw_sq_den: Divisor::plain((c * c) * g * ab),
            track_divisor: Divisor::plain(c),
            fma: false,
            yaw_arm_front: hh * krf,
            yaw_arm_rear: hh * krs,
            yaw_diff_front: -mu_f + (su_f * b / ab),
            yaw_diff_rear: mu_r - (su_r * a / ab),
            accel_products_in_range: false,
        }
        .with_accel_products_checked()
    }

    #[inline(always)]
    fn with_accel_products_checked(mut self) -> Self {
        let (lo, hi) = ACCEL_PRODUCT_RANGE;
        self.accel_products_in_range = [
            self.transfer_front,
            self.transfer_rear,
            self.yaw_sq_front,
            self.yaw_sq_rear,
            self.yaw_arm_front,
            self.yaw_arm_rear,
        ]
        .iter()
        .all(|c| c.all_zero_or_within(lo, hi));
        self
    }

    /// Whether every dividend constant·X and constant·X² of the loads and the yaw equation at
    /// lateral acceleration `accel` = X is ±0 or within the shared dividend range (one check for six).
    #[inline(always)]
    fn accel_vouches(&self, accel: R) -> bool {
        let (lo, hi) = ACCEL_RANGE;
        self.accel_products_in_range && accel.all_zero_or_within(lo, hi)
    }

    /// The same vehicle dividing by its per-run constants through shared reciprocals (with
    /// Markstein's correction, so bit for bit as before) where `fma`: for paths with hardware FMA.
    #[inline(always)]
    pub(crate) fn with_fma_division(mut self, fma: bool) -> Self {
        self.transfer_den = self.transfer_den.fused(fma);
        self.yaw_sq_den = self.yaw_sq_den.fused(fma);
        self.track_divisor = self.track_divisor.fused(fma);
        self.fma = fma;
        self
    }

    /// Vx = √(V² − Vy²): the total speed is held constant (§4.2, item 8).
    #[inline(always)]
    pub(crate) fn forward_speed(&self, vy: R) -> R {
        (self.speed_sq - vy * vy).sqrt()
    }
}

/// Wheels in the code's numbering: 1 front left, 2 front right, 3 rear right, 4 rear left.
pub(crate) const WHEEL_NAMES: [&str; 4] = ["fl", "fr", "rr", "rl"];

/// Normal loads, friction, slip and normalized force of the four wheels at one evaluation.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TireState<R: Real> {
    /// Fz1…Fz4 after clamping at zero and handing a lifted wheel's load to its partner, N.
    pub normal_load_n: [R; 4],
    /// µ1…µ4.
    pub friction: [R; 4],
    /// Normalized slip ᾱ1…ᾱ4 (zero on an unloaded wheel).
    pub normalized_slip: [R; 4],
    /// Normalized lateral force f1…f4.
    pub normalized_force: [R; 4],
    /// Some wheel's load clamped to zero.
    pub wheel_lift: R::Mask,
    /// Both wheels of one side unloaded (the code's "Two-wheel lift … Discard result").
    pub two_wheel_lift: R::Mask,
}

impl<R: Real> TireState<R> {
    /// `self` in the lanes of `take`, `other` elsewhere.
    #[inline(always)]
    pub(crate) fn select_lanes(&self, take: R::Mask, other: &Self) -> Self {
        let pick = |a: &[R; 4], b: &[R; 4]| std::array::from_fn(|k| R::select(take, a[k], b[k]));
        TireState {
            normal_load_n: pick(&self.normal_load_n, &other.normal_load_n),
            friction: pick(&self.friction, &other.friction),
            normalized_slip: pick(&self.normalized_slip, &other.normalized_slip),
            normalized_force: pick(&self.normalized_force, &other.normalized_force),
            wheel_lift: (take & self.wheel_lift) | (!take & other.wheel_lift),
            two_wheel_lift: (take & self.two_wheel_lift) | (!take & other.two_wheel_lift),
        }
    }
}

/// Iteration cap of the compliant steer's secant solve (a lane that reaches it is `not_converged`).
pub(crate) const STEER_MAX_ITERATIONS: usize = 50;
/// Its convergence test at δ: |H(δ)| ≤ tol·(10⁻³ + |δ|), δ in rad.
pub(crate) const STEER_TOLERANCE: f64 = 1e-13;

/// The lateral quadratic's coefficients, fixed by the four normalized forces.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Quadratic<R> {
    pub a: R,
    pub b: R,
    pub c: R,
}

impl<R: Real> Vehicle<R> {
    /// Loads (4.3–4.6) at lateral acceleration `accel` = V̇y + VxΩ, then friction, slip and force,
    /// with the run's constant steer δ.
    #[cfg(test)]
    #[inline(always)]
    pub(crate) fn tires(&self, tire: TireModel, vy: R, yaw_rate: R, vx: R, accel: R) -> TireState<R> {
        self.tires_at(tire, vy, yaw_rate, vx, accel, self.steer_rad)
    }

    /// Front-left and front-right road-wheel angles for a road-wheel steer `steer` (rad): both
    /// `steer` with parallel steer; with an Ackermann share p each moves p of the way to the full
    /// Ackermann angle about the same turn centre (tan δ = l/R, tan δ_fl,fr = l/(R ± c/2)). For
    /// δ > 0 the load moves onto wheel 1 (fl), the outer wheel.
    #[inline(always)]
    pub(crate) fn front_wheel_angles(&self, steer: R) -> (R, R) {
        let zero = R::splat(0.0);
        let parallel = self.ackermann_share.eq(zero);
        if parallel.all() {
            return (steer, steer);
        }
        self.ackermann_angles(steer, parallel)
    }

    /// [`Vehicle::front_wheel_angles`] off parallel steer, kept out of line: inlined, its sin and
    /// atans were computed ahead of the branch and cost 8 % of a parallel-steer run.
    #[inline(never)]
    fn ackermann_angles(&self, steer: R, parallel: R::Mask) -> (R, R) {
        let one = R::splat(1.0);
        let sin = steer.sin();
        let tan = sin / (one - sin * sin).sqrt();
        let k = self.half_track_over_wheelbase;
        let outer = (tan / (one + k * tan)).atan();
        let inner = (tan / (one - k * tan)).atan();
        let p = self.ackermann_share;
        (
            R::select(parallel, steer, steer + p * (outer - steer)),
            R::select(parallel, steer, steer + p * (inner - steer)),
        )
    }

    /// [`Vehicle::tires`] with the road-wheel steer `steer` (rad) of this instant.
    #[inline(always)]
    pub(crate) fn tires_at(&self, tire: TireModel, vy: R, yaw_rate: R, vx: R, accel: R, steer: R) -> TireState<R> {
        self.tires_with(tire, &self.slip_tangents(vy, yaw_rate, vx, steer), accel)
    }

    /// tan α of the four wheels, (−Vy − aΩ)/Vx + δ front and (−Vy + bΩ)/Vx rear: what the slips
    /// take from the motion, independent of the loads (so the load loop computes it once).
    #[inline(always)]
    pub(crate) fn slip_tangents(&self, vy: R, yaw_rate: R, vx: R, steer: R) -> [R; 4] {
        let by_vx = Divisor::new(vx, self.fma);
        let (steer_fl, steer_fr) = self.front_wheel_angles(steer);
        let front_kinematic = by_vx.divide((-vy) - self.cg_to_front_axle_m * yaw_rate);
        let rear_angle = by_vx.divide((-vy) + self.cg_to_rear_axle_m * yaw_rate);
        [front_kinematic + steer_fl, front_kinematic + steer_fr, rear_angle, rear_angle]
    }

    /// Loads (4.3–4.6) at lateral acceleration `accel`, then friction, slip and force, with the
    /// slip tangents of [`Vehicle::slip_tangents`].
    #[inline(always)]
    pub(crate) fn tires_with(&self, tire: TireModel, tangents: &[R; 4], accel: R) -> TireState<R> {
        self.tires_by::<false>(tire, tangents, accel)
    }

    /// [`Vehicle::tires_with`], the piece-wise curve in lanes by the coefficient chain where
    /// `COEFFICIENT_CHAIN` (see [`crate::tire::piecewise_by`]): `rk4`'s load loop.
    #[inline(always)]
    pub(crate) fn tires_by<const COEFFICIENT_CHAIN: bool>(
        &self,
        tire: TireModel,
        tangents: &[R; 4],
        accel: R,
    ) -> TireState<R> {
        let zero = R::splat(0.0);
        let vouched = self.accel_vouches(accel);
        let front = self.transfer_den.divide_vouched(self.transfer_front * accel, vouched);
        let rear = self.transfer_den.divide_vouched(self.transfer_rear * accel, vouched);
        let mut fz1 = clamp_at_zero(self.static_load_front_n + front);
        let mut fz2 = clamp_at_zero(self.static_load_front_n - front);
        let mut fz3 = clamp_at_zero(self.static_load_rear_n - rear);
        let mut fz4 = clamp_at_zero(self.static_load_rear_n + rear);
        let lifted = [fz1.eq(zero), fz2.eq(zero), fz3.eq(zero), fz4.eq(zero)];
        let two_wheel_lift = (lifted[0] & lifted[3]) | (lifted[1] & lifted[2]);
        let wheel_lift = lifted[0] | lifted[1] | lifted[2] | lifted[3];
        // the code's four if-blocks, in order: a lifted wheel's partner carries the axle
        fz2 = R::select(fz1.eq(zero), self.axle_load_front_n, fz2);
        fz1 = R::select(fz2.eq(zero), self.axle_load_front_n, fz1);
        fz4 = R::select(fz3.eq(zero), self.axle_load_rear_n, fz4);
        fz3 = R::select(fz4.eq(zero), self.axle_load_rear_n, fz3);
        let (front, rear) = (true, false);
        let friction =
            [self.friction(front, fz1), self.friction(front, fz2), self.friction(rear, fz3), self.friction(rear, fz4)];
        let (slip, force) = match &self.file_tires {
            FileTires::Car(car) => {
                let pairs = |v: [R; 4]| Pair([Pair([v[0], v[1]]), Pair([v[2], v[3]])]);
                let (slip, force) = file_wheels::<R, _>(car, pairs(*tangents), pairs([fz1, fz2, fz3, fz4]));
                let wheels = |p: Pair<Pair<R>>| [p.0[0].0[0], p.0[0].0[1], p.0[1].0[0], p.0[1].0[1]];
                (wheels(slip), wheels(force))
            }
            FileTires::Axles { front: front_file, rear: rear_file } => {
                let (front_slip, front_force) = self.axle_forces::<COEFFICIENT_CHAIN>(
                    front,
                    tire,
                    front_file.as_ref(),
                    [friction[0], friction[1]],
                    [fz1, fz2],
                    [tangents[0], tangents[1]],
                );
                let (rear_slip, rear_force) = self.axle_forces::<COEFFICIENT_CHAIN>(
                    rear,
                    tire,
                    rear_file.as_ref(),
                    [friction[2], friction[3]],
                    [fz3, fz4],
                    [tangents[2], tangents[3]],
                );
                (
                    [front_slip[0], front_slip[1], rear_slip[0], rear_slip[1]],
                    [front_force[0], front_force[1], rear_force[0], rear_force[1]],
                )
            }
        };
        TireState {
            normal_load_n: [fz1, fz2, fz3, fz4],
            friction,
            normalized_slip: slip,
            normalized_force: force,
            wheel_lift,
            two_wheel_lift,
        }
    }

    /// The tires at lateral acceleration `accel` with the road-wheel steer δ the steering system
    /// settles at for the commanded `steer`: δ = δ_r − c_s·(Fy1 + Fy2), δ_r the commanded steer
    /// through the steering-ratio table ([`Vehicle::road_wheel_steer`]), solved by the
    /// secant method on H(δ) = δ − δ_r + c_s·Fyf(δ) (H′ = 1 + c_s·∂Fyf/∂δ ≥ 1 − c_s·|f′|µFz·…,
    /// near 1: H is monotone, and exact in two steps where the tire is linear). Lanes with c_s = 0
    /// keep δ = δ_r bit for bit. Returns the tires, δ and where |H| met its tolerance.
    #[inline(always)]
    pub(crate) fn compliant_tires(
        &self,
        tire: TireModel,
        vy: R,
        yaw_rate: R,
        vx: R,
        accel: R,
        steer: R,
    ) -> (TireState<R>, R, R::Mask) {
        let zero = R::splat(0.0);
        // the commanded steer through the steering-ratio table (the rack's angle); the compliance
        // turns the wheels from there
        let steer = self.road_wheel_steer(steer);
        let c = self.steering_compliance;
        let rigid = c.eq(zero);
        let at = |delta: R| {
            let t = self.tires_with(tire, &self.slip_tangents(vy, yaw_rate, vx, delta), accel);
            let front: R = (0..2).fold(zero, |sum, k| sum + t.normalized_force[k] * t.friction[k] * t.normal_load_n[k]);
            // rigid lanes have H = 0 exactly, whatever the force (0·∞ would be NaN)
            (t, R::select(rigid, zero, delta - steer + c * front))
        };
        let (mut delta, (mut tires, mut h)) = (steer, at(steer));
        let tol = |d: R| R::splat(STEER_TOLERANCE) * (R::splat(1e-3) + d.abs());
        let mut settled = h.abs().le(tol(delta));
        let (mut before, mut h_before) = (delta, h);
        for pass in 0..STEER_MAX_ITERATIONS {
            if settled.all() {
                break;
            }
            // the first step is the fixed point δ − H (= steer − c_s·Fyf), then secant steps
            let slope = if pass == 0 { R::splat(1.0) } else { (h - h_before) / (delta - before) };
            let slope = R::select(slope.is_finite() & !slope.eq(zero), slope, R::splat(1.0));
            let next = R::select(settled, delta, delta - h / slope);
            (before, h_before) = (delta, h);
            let (t, hn) = at(next);
            let moved = !settled;
            tires = t.select_lanes(moved, &tires);
            h = R::select(moved, hn, h);
            delta = next;
            settled = settled | h.abs().le(tol(delta)) | next.eq(before);
        }
        (tires, delta, settled)
    }

    /// The road-wheel steer (rad) of the commanded `steer` with tires `t` whose slip lags: through
    /// the steering-ratio table, then turned back by c_s·(Fy1 + Fy2), which with lagged slips
    /// does not depend on the steer, so it is explicit (no iteration). Lanes with c_s = 0 keep
    /// the table's angle bit for bit.
    #[inline(always)]
    pub(crate) fn lagged_tires_steer(&self, t: &TireState<R>, steer: R) -> R {
        if !self.steering_system {
            return steer;
        }
        let zero = R::splat(0.0);
        let steer = self.road_wheel_steer(steer);
        let c = self.steering_compliance;
        let front: R = (0..2).fold(zero, |sum, k| sum + t.normalized_force[k] * t.friction[k] * t.normal_load_n[k]);
        R::select(c.eq(zero), steer, steer - c * front)
    }

    /// The road-wheel steer of a commanded one (rad): through the steering-ratio table where the
    /// vehicle has one (see [`SteeringRatioTable::road_wheel`]), else the command itself.
    #[inline(always)]
    pub(crate) fn road_wheel_steer(&self, commanded: R) -> R {
        match self.steering_table {
            Some(table) => table.road_wheel(commanded, self.steering_ratio),
            None => commanded,
        }
    }

    /// The slips and normalized forces of the front or rear axle's two wheels (front: 1 left, 2
    /// right; rear: 3 right, 4 left): the model's curve f(ᾱ) with the axle's Cα, or with its file
    /// tire `file` tan α and f = Fy0(α, Fz)/Fz (0 on an unloaded wheel).
    #[inline(always)]
    fn axle_forces<const COEFFICIENT_CHAIN: bool>(
        &self,
        front: bool,
        tire: TireModel,
        file: Option<&MfWheels<Pair<R>>>,
        mu: [R; 2],
        fz: [R; 2],
        tan: [R; 2],
    ) -> ([R; 2], [R; 2]) {
        let stiffness = if front { self.cornering_stiffness_front } else { self.cornering_stiffness_rear };
        let Some(file) = file else {
            let slip =
                [normalized_slip(stiffness, mu[0], fz[0], tan[0]), normalized_slip(stiffness, mu[1], fz[1], tan[1])];
            let force = [
                tire.normalized_force_by::<R, COEFFICIENT_CHAIN>(slip[0]),
                tire.normalized_force_by::<R, COEFFICIENT_CHAIN>(slip[1]),
            ];
            return (slip, force);
        };
        let (slip, force) = file_wheels::<R, _>(file, Pair(tan), Pair(fz));
        (slip.0, force.0)
    }

    /// µ = µ0 − su·Fz/(m·g), as the code computes it, on a front or rear wheel.
    #[inline(always)]
    fn friction(&self, front: bool, fz: R) -> R {
        if front {
            self.mu0_front - self.su_per_weight_front * fz
        } else {
            self.mu0_rear - self.su_per_weight_rear * fz
        }
    }

    /// A, B, C_ of the lateral equation A·X² + B·X + C_ = 0 in X = V̇y + VxΩ.
    #[inline(always)]
    pub(crate) fn quadratic(&self, formulation: Formulation, f: &[R; 4]) -> Quadratic<R> {
        let [f1, f2, f3, f4] = *f;
        let rear_diff = if formulation.b_rear_sign_flipped() { f4 - f3 } else { f3 - f4 };
        Quadratic {
            a: self.quad_front * (f1 + f2) + self.quad_rear * (f3 + f4),
            b: R::splat(1.0) - (self.b_front * (f1 - f2) - self.b_rear * rear_diff),
            c: self.const_front * (f1 + f2) + self.const_rear * (f3 + f4),
        }
    }

    /// V̇y at yaw rate `yaw_rate`: the root (−BN + √(BN² − 4A·CN))/(2A), or −CN/BN when |A| < 1e-5
    /// (`corrected`: the same root in its cancellation-free form).
    #[inline(always)]
    pub(crate) fn lateral_accel(&self, formulation: Formulation, q: &Quadratic<R>, vx: R, yaw_rate: R) -> R {
        self.lateral_accel_by(formulation, q, &Divisor::plain(R::splat(2.0) * q.a), vx, yaw_rate)
    }

    /// [`Vehicle::lateral_accel`] with 2A given as a divisor (shared over a step's stages).
    #[inline(always)]
    pub(crate) fn lateral_accel_by(
        &self,
        formulation: Formulation,
        q: &Quadratic<R>,
        two_a: &Divisor<R>,
        vx: R,
        yaw_rate: R,
    ) -> R {
        let bn = R::splat(2.0) * q.a * vx * yaw_rate + q.b;
        let centripetal = if formulation.doubled_centripetal() { q.b + R::splat(1.0) } else { q.b };
        let cn = q.c + q.a * (vx * vx) * (yaw_rate * yaw_rate) + vx * yaw_rate * centripetal;
        let sqrt_disc = ((bn * bn) - R::splat(4.0) * q.a * cn).sqrt();
        if !formulation.cancellation_free_root() {
            return printed_root(q.a, bn, cn, sqrt_disc, two_a);
        }
        // the same root as 2·CN/(−BN − √D) where BN ≥ 0: no cancellation of −BN + √D when A is
        // small, whose rounding noise kept the rk4 load loop from meeting its tolerance near zero steer
        let stable = (R::splat(2.0) * cn) / ((-bn) - sqrt_disc);
        let negative = bn.lt(R::splat(0.0));
        if negative.any() {
            R::select(negative, printed_root(q.a, bn, cn, sqrt_disc, two_a), stable)
        } else {
            stable
        }
    }

    /// Ω̇ = DN − EN (eq. 4.2 divided by Iz) with load transfer at lateral acceleration `accel`.
    #[inline(always)]
    pub(crate) fn yaw_accel(&self, f: &[R; 4], accel: R) -> R {
        let [f1, f2, f3, f4] = *f;
        let sq = accel * accel;
        let vouched = self.accel_vouches(accel);
        let (sq_den, track) = (&self.yaw_sq_den, &self.track_divisor);
        let dn = self.yaw_gain
            * ((self.yaw_static_front - sq_den.divide_vouched(self.yaw_sq_front * sq, vouched)) * (f1 + f2)
                + track.divide_vouched(self.yaw_arm_front * accel, vouched) * self.yaw_diff_front * (f2 - f1));
        let en = self.yaw_gain
            * ((self.yaw_static_rear - sq_den.divide_vouched(self.yaw_sq_rear * sq, vouched)) * (f3 + f4)
                + track.divide_vouched(self.yaw_arm_rear * accel, vouched) * self.yaw_diff_rear * (f4 - f3));
        dn - en
    }

    /// ΣFy/m and the yaw moment over Iz computed directly from the wheels' forces Fy = f·µ·Fz.
    /// Used to check that a formulation's quadratic solves eq. 4.1, never in the integration.
    #[cfg(test)]
    pub(crate) fn direct_forces(&self, t: &TireState<R>, iz: R) -> (R, R) {
        let fy: [R; 4] = std::array::from_fn(|k| t.normalized_force[k] * t.friction[k] * t.normal_load_n[k]);
        let lateral = (fy[0] + fy[1] + fy[2] + fy[3]) / self.mass_kg;
        let yaw = (self.cg_to_front_axle_m * (fy[0] + fy[1]) - self.cg_to_rear_axle_m * (fy[2] + fy[3])) / iz;
        (lateral, yaw)
    }
}

/// (−BN + √D)/(2A) as printed, or −CN/BN when |A| < 1e-5.
#[inline(always)]
fn printed_root<R: Real>(a: R, bn: R, cn: R, sqrt_disc: R, two_a: &Divisor<R>) -> R {
    let root = two_a.divide((-bn) + sqrt_disc);
    let small = a.abs().lt(R::splat(1e-5));
    // the linear branch costs a division, so only where some lane takes it
    if small.any() {
        R::select(small, (-cn) / bn, root)
    } else {
        root
    }
}

/// µ at normal load `fz` (N) by the law the model integrates, µ = µ0 − su·Fz/(m·g).
pub fn friction_coefficient(p: &Params, fz: f64) -> f64 {
    Vehicle::<f64>::new(|_| *p).friction(true, fz)
}

/// One front tire's lateral force Fy = f(ᾱ)·µ·Fz (N) at slip angle `slip_angle_rad` and normal
/// load `fz`, computed as the model computes each wheel's force (the rear: with Cα,r for Cα,f).
pub fn tire_lateral_force(p: &Params, tire: TireModel, slip_angle_rad: f64, fz: f64) -> f64 {
    let v = Vehicle::<f64>::new(|_| *p);
    let mu = v.friction(true, fz);
    tire.normalized_force(normalized_slip(v.cornering_stiffness_front, mu, fz, slip_angle_rad.tan())) * mu * fz
}

/// ᾱ = Cα/(µ·Fz)·tanα with the wheel's axle stiffness `stiffness`, zero on an unloaded wheel.
#[inline(always)]
fn normalized_slip<R: Real>(stiffness: R, mu: R, fz: R, tan_angle: R) -> R {
    let zero = R::splat(0.0);
    R::select(fz.eq(zero), zero, (stiffness / (mu * fz)) * tan_angle)
}

/// Negative loads clamp at zero (`if Fz1<0 Fz1=0; end`).
#[inline(always)]
fn clamp_at_zero<R: Real>(x: R) -> R {
    R::select(x.lt(R::splat(0.0)), R::splat(0.0), x)
}

/// True in lanes where every value is finite.
#[inline(always)]
pub(crate) fn all_finite<R: Real>(values: &[R]) -> R::Mask {
    // a finite sum has finite terms (±∞ and NaN never cancel back to a finite value), so the
    // common case takes one check; an overflowing sum or a non-finite term checks term by term.
    // Only in 16 lanes: the thesis grid measured -6 % there, but +38 % in 8 lanes and +5 % in one
    if R::LANES >= 16 {
        let mut sum = values[0];
        for v in &values[1..] {
            sum = sum + *v;
        }
        let quick = sum.is_finite();
        if quick.all() {
            return quick;
        }
    }
    let mut m = values[0].is_finite();
    for v in &values[1..] {
        m = m & v.is_finite();
    }
    m
}

#[cfg(test)]
mod tests;
