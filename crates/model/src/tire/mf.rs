//! The pure lateral force Fy0(α, Fz) of a property file at zero camber, as Pacejka's *Tire and
//! Vehicle Dynamics* §4.3.2 gives it (MF 5.2: 2nd ed., eqs. 4.E19–4.E30 without camber; MF 6.1:
//! 3rd ed., with PKY4 and the pressure terms), α* = tan α, in the file's ISO-W convention;
//! generic over [`Real`] so the batch engines evaluate it lane by lane like every other force.

use super::elementary::{atan, sin};
use super::file::{LateralCoefficients, MfVersion, TireFile, TireSide};
use crate::lanes::{Pair, Real};

/// εy of By = Kyα/(Cy·Dy + εy·sgn Dy): keeps By finite at zero load (MFeval's choice of size).
pub(crate) const EPSILON_Y: f64 = 1e-6;
/// Aµ of the degressive friction scaling λ′µy = Aµ·λµy/(1 + (Aµ − 1)·λµy) (3rd ed. eq. 4.E8).
const A_MU: f64 = 10.0;

/// The factors a study multiplies a file's own scaling factors λ by (1: the file as written).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TireScaling {
    /// λFz0: nominal load.
    pub lfzo: f64,
    /// λµy: peak friction.
    pub lmuy: f64,
    /// λKyα: cornering stiffness.
    pub lky: f64,
    /// λCy: shape factor.
    pub lcy: f64,
    /// λEy: curvature factor.
    pub ley: f64,
}

impl TireScaling {
    /// The file as written.
    pub const ONE: TireScaling = TireScaling { lfzo: 1.0, lmuy: 1.0, lky: 1.0, lcy: 1.0, ley: 1.0 };
}

/// A file's lateral coefficients with the study's scaling and pressure folded in, per lane.
#[derive(Clone, Copy, Debug)]
pub(crate) struct MfLateral<R> {
    /// Fz0′ = FNOMIN·λFz0, N.
    fz0_prime: R,
    /// 1/Fz0′: dfz by a product (the load loop evaluates it four times a pass).
    fz0_prime_recip: R,
    /// Cy = PCY1·λCy.
    shape: R,
    pdy1: R,
    pdy2: R,
    /// λµy·(1 + PPY3·dpi + PPY4·dpi²).
    friction_scale: R,
    pey1: R,
    pey2: R,
    pey3: R,
    ley: R,
    /// PKY1·Fz0′·(1 + PPY1·dpi)·λKyα.
    stiffness_peak: R,
    /// 1/(PKY2·(1 + PPY2·dpi)·Fz0′): the reciprocal of the load of the stiffness's extreme (MF
    /// 5.2: with PKY4 = 2).
    stiffness_load_recip: R,
    pky4: R,
    /// PKY4 = 2 (every MF 5.2 file): sin(2·atan u) is evaluated as 2u/(1 + u²), its identity,
    /// without the two transcendental calls.
    pky4_is_two: bool,
    phy1: R,
    phy2: R,
    lhy: R,
    pvy1: R,
    pvy2: R,
    /// λVy·λµy (MF 5.2) or λVy·λ′µy (MF 6.x).
    shift_scale: R,
}

/// The scalar factors of one lane.
struct Folded {
    c: LateralCoefficients,
    version: MfVersion,
    s: TireScaling,
    /// dpi = (p − NOMPRES)/NOMPRES (0 for MF 5.2, whose equations have no pressure).
    dpi: f64,
}

fn fold(file: &TireFile, scaling: &TireScaling, pressure_pa: f64) -> Folded {
    let c = file.coefficients;
    let dpi = if file.version == MfVersion::Mf52 || c.nompres == 0.0 || pressure_pa == 0.0 {
        0.0
    } else {
        (pressure_pa - c.nompres) / c.nompres
    };
    Folded { c, version: file.version, s: *scaling, dpi }
}

impl<R: Real> MfLateral<R> {
    /// Lane `i` from `lane(i)`: its file, the study's scaling and the inflation pressure (Pa; 0 =
    /// the file's NOMPRES).
    pub(crate) fn new<'a>(lane: impl Fn(usize) -> (&'a TireFile, TireScaling, f64)) -> Self {
        let folded: Vec<Folded> = (0..R::LANES)
            .map(|i| {
                let (f, s, p) = lane(i);
                fold(f, &s, p)
            })
            .collect();
        let get = |g: fn(&Folded) -> f64| R::from_fn(|i| g(&folded[i]));
        fn fz0(f: &Folded) -> f64 {
            f.c.fnomin * (f.c.lfzo * f.s.lfzo)
        }
        MfLateral {
            fz0_prime: get(fz0),
            fz0_prime_recip: get(|f| 1.0 / fz0(f)),
            shape: get(|f| f.c.pcy1 * (f.c.lcy * f.s.lcy)),
            pdy1: get(|f| f.c.pdy1),
            pdy2: get(|f| f.c.pdy2),
            friction_scale: get(|f| (f.c.lmuy * f.s.lmuy) * (1.0 + f.c.ppy3 * f.dpi + f.c.ppy4 * (f.dpi * f.dpi))),
            pey1: get(|f| f.c.pey1),
            pey2: get(|f| f.c.pey2),
            pey3: get(|f| f.c.pey3),
            ley: get(|f| f.c.ley * f.s.ley),
            stiffness_peak: get(|f| f.c.pky1 * fz0(f) * (1.0 + f.c.ppy1 * f.dpi) * (f.c.lky * f.s.lky)),
            stiffness_load_recip: get(|f| 1.0 / (f.c.pky2 * (1.0 + f.c.ppy2 * f.dpi) * fz0(f))),
            pky4: get(|f| f.c.pky4),
            pky4_is_two: folded.iter().all(|f| f.c.pky4 == 2.0),
            phy1: get(|f| f.c.phy1),
            phy2: get(|f| f.c.phy2),
            lhy: get(|f| f.c.lhy),
            pvy1: get(|f| f.c.pvy1),
            pvy2: get(|f| f.c.pvy2),
            shift_scale: get(|f| {
                let lmuy = f.c.lmuy * f.s.lmuy;
                let degressive = match f.version {
                    MfVersion::Mf52 => lmuy,
                    MfVersion::Mf61 | MfVersion::Mf62 => A_MU * lmuy / (1.0 + (A_MU - 1.0) * lmuy),
                };
                f.c.lvy * degressive
            }),
        }
    }

    /// dfz = (Fz − Fz0′)/Fz0′.
    #[inline(always)]
    fn load_increment(&self, fz: R) -> R {
        (fz - self.fz0_prime) * self.fz0_prime_recip
    }

    /// µy(Fz) = (PDY1 + PDY2·dfz)·λµy·(pressure), signed as the file's PDY1.
    #[inline(always)]
    pub(crate) fn friction(&self, fz: R) -> R {
        self.friction_at(self.load_increment(fz))
    }

    /// µy at the load increment dfz.
    #[inline(always)]
    fn friction_at(&self, dfz: R) -> R {
        (self.pdy1 + self.pdy2 * dfz) * self.friction_scale
    }

    /// Kyα(Fz) = PKY1·Fz0′·sin(PKY4·atan(Fz/(PKY2·Fz0′)))·λKyα (with the pressure terms), N/rad,
    /// as a fraction: PKY4 = 2 gives sin(2·atan u) = 2u/(1 + u²), whose division the caller
    /// shares with its own.
    #[inline(always)]
    fn cornering_stiffness_fraction(&self, fz: R) -> (R, R) {
        let u = fz * self.stiffness_load_recip;
        if self.pky4_is_two {
            return (self.stiffness_peak * (R::splat(2.0) * u), R::splat(1.0) + u * u);
        }
        (self.stiffness_peak * sin(self.pky4 * atan(u)), R::splat(1.0))
    }

    /// Kyα(Fz), N/rad.
    #[inline(always)]
    pub(crate) fn cornering_stiffness(&self, fz: R) -> R {
        let (numerator, denominator) = self.cornering_stiffness_fraction(fz);
        numerator / denominator
    }

    /// Fy0/Fz at α* = `alpha` (tan α) and load `fz`, ISO-W: the force per unit load, by µy and
    /// SVy/Fz instead of a division by Fz (finite at Fz = 0, where By is 0).
    #[inline(always)]
    pub(crate) fn force_per_load(&self, alpha: R, fz: R) -> R {
        let (zero, one) = (R::splat(0.0), R::splat(1.0));
        let dfz = self.load_increment(fz);
        let alpha_y = alpha + (self.phy1 + self.phy2 * dfz) * self.lhy;
        let mu = self.friction_at(dfz);
        let dy = mu * fz;
        let sign_alpha = R::select(alpha_y.gt(zero), one, R::select(alpha_y.lt(zero), -one, zero));
        let curvature = (self.pey1 + self.pey2 * dfz) * (one - self.pey3 * sign_alpha) * self.ley;
        // Ey ≤ 1 (Pacejka's constraint; MFeval and Chrono clip it too)
        let ey = R::select(curvature.gt(one), one, curvature);
        let sign_dy = R::select(dy.lt(zero), -one, one);
        // By = Kyα/(Cy·Dy + εy·sgn Dy), one division with Kyα's own denominator
        let (stiffness, stiffness_denominator) = self.cornering_stiffness_fraction(fz);
        let by = stiffness / (stiffness_denominator * (self.shape * dy + R::splat(EPSILON_Y) * sign_dy));
        // each through a barrier, a fresh start for the vectorizer: without, past its depth
        // limit it paired lanes of different polynomials and left scalar code in the lane paths
        // (a file-tire run 12–18 % slower on `avx2`)
        let x = barrier(by * alpha_y);
        let vertical_shift_per_load = (self.pvy1 + self.pvy2 * dfz) * self.shift_scale;
        let inner = barrier(atan(x));
        let outer = barrier(atan(x - ey * (x - inner)));
        mu * sin(self.shape * outer) + vertical_shift_per_load
    }

    /// Fy0 at α* = `alpha` (tan α) and load `fz`, ISO-W, N.
    #[inline(always)]
    pub(crate) fn force(&self, alpha: R, fz: R) -> R {
        self.force_per_load(alpha, fz) * fz
    }
}

/// A file's tire on some wheels: its coefficients and each wheel's ±1 into the model's axes
/// (SAE-like: y to the right, the force along +y for a positive slip tan α): −1 on the side the
/// file was measured on (the ISO-W force negated), +1 on the other, whose tire is the mirrored
/// F(−α) (MF-Tyre's mirroring, −F_file(−α) in ISO-W). The ±1 factors are exact: each wheel's bits
/// are its own.
#[derive(Clone, Copy, Debug)]
pub(crate) struct MfWheels<R> {
    tires: MfLateral<R>,
    sign: R,
}

impl<R: Real> MfWheels<Pair<R>> {
    /// An axle's two wheels, on sides `wheels`, of a file measured on side `measured`.
    pub(crate) fn axle(tires: MfLateral<Pair<R>>, measured: TireSide, wheels: [TireSide; 2]) -> Self {
        let sign = |wheel: TireSide| R::splat(if wheel == measured { -1.0 } else { 1.0 });
        MfWheels { tires, sign: Pair([sign(wheels[0]), sign(wheels[1])]) }
    }
}

/// The pairs of each field of two [`MfLateral`]s.
macro_rules! joined {
    ($a:expr, $b:expr, $($field:ident),*) => {
        MfLateral { $($field: Pair([$a.$field, $b.$field]),)* pky4_is_two: $a.pky4_is_two }
    };
}

impl<R: Real> MfWheels<Pair<Pair<R>>> {
    /// Both axles' wheels as one evaluation, the front axle's pair beside the rear's, so that
    /// the eight chains of divisions and transcendentals overlap; `None` where one file takes
    /// PKY4 = 2's identity and the other not (each wheel keeps the bits its own axle gives).
    pub(crate) fn car(front: &MfWheels<Pair<R>>, rear: &MfWheels<Pair<R>>) -> Option<Self> {
        let (f, r) = (&front.tires, &rear.tires);
        if f.pky4_is_two != r.pky4_is_two {
            return None;
        }
        let tires = joined!(
            f,
            r,
            fz0_prime,
            fz0_prime_recip,
            shape,
            pdy1,
            pdy2,
            friction_scale,
            pey1,
            pey2,
            pey3,
            ley,
            stiffness_peak,
            stiffness_load_recip,
            pky4,
            phy1,
            phy2,
            lhy,
            pvy1,
            pvy2,
            shift_scale
        );
        Some(MfWheels { tires, sign: Pair([front.sign, rear.sign]) })
    }
}

impl<R: Real> MfWheels<R> {
    /// Fy/Fz of every wheel at slip tangents `tan_alpha` and loads `fz`, in the model's axes.
    #[inline(always)]
    pub(crate) fn force_per_load(&self, tan_alpha: R, fz: R) -> R {
        self.sign * self.tires.force_per_load(-self.sign * tan_alpha, fz)
    }
}

/// `x` through memory the optimizer cannot see into ([`std::hint::black_box`]): the same value.
#[inline(always)]
fn barrier<R>(x: R) -> R {
    std::hint::black_box(x)
}

impl TireFile {
    /// Fy0 (N, ISO-W) at α* = `alpha_star` (tan α) and load `fz` N, the file scaled by `scaling`
    /// at inflation pressure `pressure_pa` (0: NOMPRES).
    pub fn lateral_force(&self, scaling: &TireScaling, pressure_pa: f64, alpha_star: f64, fz: f64) -> f64 {
        MfLateral::<f64>::new(|_| (self, *scaling, pressure_pa)).force(alpha_star, fz)
    }

    /// Kyα(Fz), N/rad (ISO-W: negative for the usual sign of PKY1).
    pub fn cornering_stiffness(&self, scaling: &TireScaling, pressure_pa: f64, fz: f64) -> f64 {
        MfLateral::<f64>::new(|_| (self, *scaling, pressure_pa)).cornering_stiffness(fz)
    }

    /// µy(Fz) = |PDY1 + PDY2·dfz|·λµy (with the pressure terms).
    pub fn friction(&self, scaling: &TireScaling, pressure_pa: f64, fz: f64) -> f64 {
        MfLateral::<f64>::new(|_| (self, *scaling, pressure_pa)).friction(fz).abs()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn sedan() -> &'static TireFile {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../data/tires/chrono-sedan-pac2002.tir");
        TireFile::load(&path).unwrap()
    }

    #[test]
    fn the_slope_at_zero_slip_is_kya_and_the_peak_is_near_mu_fz() {
        let t = sedan();
        let s = TireScaling::ONE;
        for fz in [1000.0, 3000.0, 4850.0, 8000.0] {
            let shift = -(t.lateral_force(&s, 0.0, 0.0, fz));
            // the slope through the point of zero force, by central differences about it
            let k = t.cornering_stiffness(&s, 0.0, fz);
            let h = 1e-6;
            let a0 = {
                // α where Fy0 = 0, by Newton on the nearly linear curve
                let mut a = 0.0;
                for _ in 0..20 {
                    a -= t.lateral_force(&s, 0.0, a, fz) / k;
                }
                a
            };
            let slope = (t.lateral_force(&s, 0.0, a0 + h, fz) - t.lateral_force(&s, 0.0, a0 - h, fz)) / (2.0 * h);
            assert!((slope - k).abs() < 2e-3 * k.abs(), "Fz {fz}: slope {slope} vs Kya {k} (shift {shift})");
            let peak = (1..300).map(|i| t.lateral_force(&s, 0.0, -(i as f64) * 1e-3, fz).abs()).fold(0.0, f64::max);
            let mu = t.friction(&s, 0.0, fz);
            assert!((peak / (mu * fz) - 1.0).abs() < 0.06, "Fz {fz}: peak {peak} vs µFz {}", mu * fz);
        }
    }

    #[test]
    fn the_mirrored_side_is_the_point_reflection_and_lanes_equal_the_scalar() {
        use crate::lanes::Lanes;
        let t = sedan();
        let one = MfLateral::<f64>::new(|_| (t, TireScaling::ONE, 0.0));
        let (measured, mirrored) = (t.side, if t.side == TireSide::Left { TireSide::Right } else { TireSide::Left });
        let pair =
            MfWheels::axle(MfLateral::<Pair<f64>>::new(|_| (t, TireScaling::ONE, 0.0)), t.side, [measured, mirrored]);
        let lanes_on =
            |wheels| MfWheels::axle(MfLateral::<Pair<Lanes<4>>>::new(|_| (t, TireScaling::ONE, 0.0)), t.side, wheels);
        let lanes = lanes_on([mirrored, measured]);
        // both axles as one: the lanes' axle beside the measured-first one
        let car = MfWheels::car(&lanes, &lanes_on([measured, mirrored])).unwrap();
        for &(a, fz) in &[(0.03, 4000.0), (-0.1, 2500.0), (0.0, 5000.0), (0.4, 9000.0)] {
            let Pair([on_measured, on_mirrored]) = pair.force_per_load(Pair([a, -a]), Pair([fz; 2]));
            assert_eq!(on_measured.to_bits(), (-one.force_per_load(a, fz)).to_bits());
            assert_eq!(on_mirrored.to_bits(), (-on_measured).to_bits());
            let l = lanes.force_per_load(Pair([Lanes([-a; 4]), Lanes([a; 4])]), Pair([Lanes([fz; 4]); 2])).0;
            assert_eq!((l[0].0[2].to_bits(), l[1].0[1].to_bits()), (on_mirrored.to_bits(), on_measured.to_bits()));
            let tan = Pair([Pair([Lanes([-a; 4]), Lanes([a; 4])]), Pair([Lanes([a; 4]), Lanes([-a; 4])])]);
            let c = car.force_per_load(tan, Pair([Pair([Lanes([fz; 4]); 2]); 2])).0;
            assert_eq!(
                (c[0].0[0].0[3].to_bits(), c[0].0[1].0[0].to_bits()),
                (on_mirrored.to_bits(), on_measured.to_bits())
            );
            assert_eq!(
                (c[1].0[0].0[1].to_bits(), c[1].0[1].0[2].to_bits()),
                (on_measured.to_bits(), on_mirrored.to_bits())
            );
        }
        assert_eq!(one.force(0.2, 0.0), 0.0, "no force without load");
    }

    #[test]
    fn axles_go_together_only_where_both_take_pky4_s_identity_or_neither() {
        let t = sedan();
        let general = TireFile {
            version: MfVersion::Mf61,
            coefficients: LateralCoefficients { pky4: 1.9, ..t.coefficients },
            ..t.clone()
        };
        let axle = |f: &TireFile| {
            MfWheels::axle(MfLateral::<Pair<f64>>::new(|_| (f, TireScaling::ONE, 0.0)), f.side, [TireSide::Left; 2])
        };
        assert!(MfWheels::car(&axle(t), &axle(t)).is_some());
        assert!(MfWheels::car(&axle(&general), &axle(&general)).is_some());
        assert!(MfWheels::car(&axle(t), &axle(&general)).is_none());
        assert!(MfWheels::car(&axle(&general), &axle(t)).is_none());
    }
}
