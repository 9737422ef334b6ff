//! Vehicle and manoeuvre parameters: one point's values ([`Params`]), their defaults and checks,
//! and the three nominal parameter sets of §4.3; the names, symbols and units are [`Param`]'s.

use crate::steering::SteeringRatioTable;
use crate::tire::{TireFile, TireScaling};
use latdyn_core::Named;

/// Gravitational acceleration used by the printed code (`g=9.81`), m/s².
pub const GRAVITY_MPS2: f64 = 9.81;

mod param;

pub use param::Param;
use param::Range;

/// One complete parameter point: everything a run needs, by name.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Params {
    /// l, m.
    pub wheelbase_m: f64,
    /// b, m.
    pub cg_to_rear_axle_m: f64,
    /// m, kg.
    pub mass_kg: f64,
    /// Iz, kg·m².
    pub yaw_inertia_kgm2: f64,
    /// S.F. = c/(2h).
    pub stability_factor: f64,
    /// krs.
    pub rear_roll_stiffness_coeff: f64,
    /// h (`hh`), m.
    pub cg_height_m: f64,
    /// Cα, N/rad.
    pub cornering_stiffness_n_per_rad: f64,
    /// µ0.
    pub friction_mu0: f64,
    /// su.
    pub friction_load_slope: f64,
    /// V, m/s.
    pub speed_mps: f64,
    /// δ, deg.
    pub steer_deg: f64,
    /// t, s.
    pub duration_s: f64,
    /// h, s.
    pub step_s: f64,
    /// krf (1: the front load transfer as eqs. 4.3–4.4 print it).
    pub front_roll_stiffness_coeff: f64,
    /// i_s, steering-wheel over road-wheel angle.
    pub steering_ratio: f64,
    /// Ackermann share, % (0: parallel steer, as the dissertation).
    pub ackermann_pct: f64,
    /// f, Hz.
    pub frequency_hz: f64,
    /// δ̇ (road wheel), deg/s; 0 = instantaneous.
    pub steer_rate_degps: f64,
    /// Dwell, s.
    pub dwell_s: f64,
    /// Sine-with-dwell amplitude over A.
    pub amplitude_scale: f64,
    /// GVWR, kg; 0 = the mass (see [`Params::gross_vehicle_weight_rating`]).
    pub gross_vehicle_weight_rating_kg: f64,
    /// Cα,f, N/rad; 0 = Cα (see [`Params::front_cornering_stiffness`]).
    pub front_cornering_stiffness_n_per_rad: f64,
    /// Cα,r, N/rad; 0 = Cα (see [`Params::rear_cornering_stiffness`]).
    pub rear_cornering_stiffness_n_per_rad: f64,
    /// c_s, deg of road-wheel angle per kN of front-axle lateral force; 0 = rigid.
    pub steering_compliance_deg_per_kn: f64,
    /// Scaling of the front and rear file tires (factors on each file's λ; 1 = as written).
    pub front_tire_scaling: TireScaling,
    pub rear_tire_scaling: TireScaling,
    /// Inflation pressure of the file tires, Pa; 0 = each file's NOMPRES.
    pub tire_pressure_pa: f64,
    /// R of a `steady_state` maneuver, m (0: none given).
    pub radius_m: f64,
    /// a_y of a `steady_state` maneuver, m/s².
    pub lateral_accel_mps2: f64,
    /// The property files of the front and rear tires (none: the normalized tire of the model).
    pub tires: AxleTires,
    /// The variable steering ratio i(δ_sw) (none: the constant `steering_ratio`, §6.4).
    pub steering_ratio_table: Option<&'static SteeringRatioTable>,
    /// σ, m (see [`Param::RelaxationLengthM`]; 0: no lag).
    pub relaxation_length_m: f64,
    /// σ of each wheel from its property file's PTY1, PTY2 at the wheel's load (instead of
    /// `relaxation_length_m`; both axles need a file).
    pub relaxation_from_file: bool,
    /// W, m.
    pub vehicle_width_m: f64,
    /// Body length, m.
    pub vehicle_length_m: f64,
    /// T_p, s.
    pub driver_preview_s: f64,
    /// τ, s.
    pub driver_lag_s: f64,
    /// Factor on the pure-pursuit steer.
    pub driver_gain: f64,
    /// Steering-wheel rate limit, deg/s; 0 = none.
    pub steer_rate_limit_degps: f64,
}

/// The property-file tires of a vehicle, per axle; `None` keeps the model's normalized tire there.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct AxleTires {
    pub front: Option<&'static TireFile>,
    pub rear: Option<&'static TireFile>,
}

impl AxleTires {
    /// Whether some axle has a file tire.
    pub fn any(&self) -> bool {
        self.front.is_some() || self.rear.is_some()
    }

    /// "front.tir/rear.tir" (an axle without a file: `-`), the runs table's `tire` value.
    pub fn label(&self) -> String {
        let name = |t: Option<&TireFile>| t.map_or_else(|| "-".to_string(), |t| t.label());
        format!("{}/{}", name(self.front), name(self.rear))
    }

    /// A key that is equal for the same files (the batch engines group runs by it).
    pub(crate) fn key(&self) -> (usize, usize) {
        let addr = |t: Option<&'static TireFile>| t.map_or(0, |t| t as *const TireFile as usize);
        (addr(self.front), addr(self.rear))
    }
}

impl Params {
    pub fn get(&self, p: Param) -> f64 {
        match p {
            Param::WheelbaseM => self.wheelbase_m,
            Param::CgToRearAxleM => self.cg_to_rear_axle_m,
            Param::MassKg => self.mass_kg,
            Param::YawInertiaKgm2 => self.yaw_inertia_kgm2,
            Param::StabilityFactor => self.stability_factor,
            Param::RearRollStiffnessCoeff => self.rear_roll_stiffness_coeff,
            Param::CgHeightM => self.cg_height_m,
            Param::CorneringStiffnessNPerRad => self.cornering_stiffness_n_per_rad,
            Param::FrictionMu0 => self.friction_mu0,
            Param::FrictionLoadSlope => self.friction_load_slope,
            Param::SpeedMps => self.speed_mps,
            Param::SteerDeg => self.steer_deg,
            Param::DurationS => self.duration_s,
            Param::StepS => self.step_s,
            Param::FrontRollStiffnessCoeff => self.front_roll_stiffness_coeff,
            Param::SteeringRatio => self.steering_ratio,
            Param::AckermannPct => self.ackermann_pct,
            Param::FrequencyHz => self.frequency_hz,
            Param::SteerRateDegps => self.steer_rate_degps,
            Param::DwellS => self.dwell_s,
            Param::AmplitudeScale => self.amplitude_scale,
            Param::GrossVehicleWeightRatingKg => self.gross_vehicle_weight_rating_kg,
            Param::FrontCorneringStiffnessNPerRad => self.front_cornering_stiffness_n_per_rad,
            Param::RearCorneringStiffnessNPerRad => self.rear_cornering_stiffness_n_per_rad,
            Param::SteeringComplianceDegPerKn => self.steering_compliance_deg_per_kn,
            Param::FrontTireLfzo => self.front_tire_scaling.lfzo,
            Param::FrontTireLmuy => self.front_tire_scaling.lmuy,
            Param::FrontTireLky => self.front_tire_scaling.lky,
            Param::FrontTireLcy => self.front_tire_scaling.lcy,
            Param::FrontTireLey => self.front_tire_scaling.ley,
            Param::RearTireLfzo => self.rear_tire_scaling.lfzo,
            Param::RearTireLmuy => self.rear_tire_scaling.lmuy,
            Param::RearTireLky => self.rear_tire_scaling.lky,
            Param::RearTireLcy => self.rear_tire_scaling.lcy,
            Param::RearTireLey => self.rear_tire_scaling.ley,
            Param::TirePressurePa => self.tire_pressure_pa,
            Param::RadiusM => self.radius_m,
            Param::LateralAccelMps2 => self.lateral_accel_mps2,
            Param::RelaxationLengthM => self.relaxation_length_m,
            Param::VehicleWidthM => self.vehicle_width_m,
            Param::VehicleLengthM => self.vehicle_length_m,
            Param::DriverPreviewS => self.driver_preview_s,
            Param::DriverLagS => self.driver_lag_s,
            Param::DriverGain => self.driver_gain,
            Param::SteerRateLimitDegps => self.steer_rate_limit_degps,
        }
    }

    pub fn set(&mut self, p: Param, v: f64) {
        let slot = match p {
            Param::WheelbaseM => &mut self.wheelbase_m,
            Param::CgToRearAxleM => &mut self.cg_to_rear_axle_m,
            Param::MassKg => &mut self.mass_kg,
            Param::YawInertiaKgm2 => &mut self.yaw_inertia_kgm2,
            Param::StabilityFactor => &mut self.stability_factor,
            Param::RearRollStiffnessCoeff => &mut self.rear_roll_stiffness_coeff,
            Param::CgHeightM => &mut self.cg_height_m,
            Param::CorneringStiffnessNPerRad => &mut self.cornering_stiffness_n_per_rad,
            Param::FrictionMu0 => &mut self.friction_mu0,
            Param::FrictionLoadSlope => &mut self.friction_load_slope,
            Param::SpeedMps => &mut self.speed_mps,
            Param::SteerDeg => &mut self.steer_deg,
            Param::DurationS => &mut self.duration_s,
            Param::StepS => &mut self.step_s,
            Param::FrontRollStiffnessCoeff => &mut self.front_roll_stiffness_coeff,
            Param::SteeringRatio => &mut self.steering_ratio,
            Param::AckermannPct => &mut self.ackermann_pct,
            Param::FrequencyHz => &mut self.frequency_hz,
            Param::SteerRateDegps => &mut self.steer_rate_degps,
            Param::DwellS => &mut self.dwell_s,
            Param::AmplitudeScale => &mut self.amplitude_scale,
            Param::GrossVehicleWeightRatingKg => &mut self.gross_vehicle_weight_rating_kg,
            Param::FrontCorneringStiffnessNPerRad => &mut self.front_cornering_stiffness_n_per_rad,
            Param::RearCorneringStiffnessNPerRad => &mut self.rear_cornering_stiffness_n_per_rad,
            Param::SteeringComplianceDegPerKn => &mut self.steering_compliance_deg_per_kn,
            Param::FrontTireLfzo => &mut self.front_tire_scaling.lfzo,
            Param::FrontTireLmuy => &mut self.front_tire_scaling.lmuy,
            Param::FrontTireLky => &mut self.front_tire_scaling.lky,
            Param::FrontTireLcy => &mut self.front_tire_scaling.lcy,
            Param::FrontTireLey => &mut self.front_tire_scaling.ley,
            Param::RearTireLfzo => &mut self.rear_tire_scaling.lfzo,
            Param::RearTireLmuy => &mut self.rear_tire_scaling.lmuy,
            Param::RearTireLky => &mut self.rear_tire_scaling.lky,
            Param::RearTireLcy => &mut self.rear_tire_scaling.lcy,
            Param::RearTireLey => &mut self.rear_tire_scaling.ley,
            Param::TirePressurePa => &mut self.tire_pressure_pa,
            Param::RadiusM => &mut self.radius_m,
            Param::LateralAccelMps2 => &mut self.lateral_accel_mps2,
            Param::RelaxationLengthM => &mut self.relaxation_length_m,
            Param::VehicleWidthM => &mut self.vehicle_width_m,
            Param::VehicleLengthM => &mut self.vehicle_length_m,
            Param::DriverPreviewS => &mut self.driver_preview_s,
            Param::DriverLagS => &mut self.driver_lag_s,
            Param::DriverGain => &mut self.driver_gain,
            Param::SteerRateLimitDegps => &mut self.steer_rate_limit_degps,
        };
        *slot = v;
    }

    /// The gross vehicle weight rating in effect, kg: the one given, or the mass where none is (0).
    pub fn gross_vehicle_weight_rating(&self) -> f64 {
        if self.gross_vehicle_weight_rating_kg > 0.0 {
            self.gross_vehicle_weight_rating_kg
        } else {
            self.mass_kg
        }
    }

    /// Cα,f in effect, N/rad: the one given, or Cα where none is (0), so `cornering_stiffness_n_per_rad`
    /// alone sets both axles as before.
    pub fn front_cornering_stiffness(&self) -> f64 {
        or_common(self.front_cornering_stiffness_n_per_rad, self.cornering_stiffness_n_per_rad)
    }

    /// Cα,r in effect, N/rad: the one given, or Cα where none is (0).
    pub fn rear_cornering_stiffness(&self) -> f64 {
        or_common(self.rear_cornering_stiffness_n_per_rad, self.cornering_stiffness_n_per_rad)
    }

    /// The steering compliance in rad of road-wheel angle per N of front-axle lateral force.
    pub fn steering_compliance_rad_per_n(&self) -> f64 {
        self.steering_compliance_deg_per_kn.to_radians() / 1000.0
    }

    /// What the batch engines group runs by besides their step: the tire files, the
    /// steering-ratio table and whether the tires lag (lanes of a batch share them).
    pub(crate) fn batch_key(&self) -> BatchKey {
        let table = self.steering_ratio_table.map_or(0, |t| t as *const SteeringRatioTable as usize);
        (self.tires.key(), table, self.relaxation_state())
    }

    /// Whether the tires' slip lags (a relaxation length given or taken from the files): 0 none,
    /// 1 a length in metres, 2 from the files.
    pub(crate) fn relaxation_state(&self) -> u8 {
        if self.relaxation_from_file {
            2
        } else {
            u8::from(self.relaxation_length_m != 0.0)
        }
    }

    /// Whether the tires' lateral slip lags behind the kinematic slip (σ given, or from the files).
    pub fn relaxed(&self) -> bool {
        self.relaxation_state() != 0
    }

    /// Whether the steering system is more than a constant ratio to rigid wheels: compliant, or
    /// with a variable ratio (solved in each `rk4` stage; the printed code has neither).
    pub fn has_steering_system(&self) -> bool {
        self.steering_compliance_deg_per_kn != 0.0 || self.steering_ratio_table.is_some()
    }

    /// The driver's road-wheel rate limit, rad/s: the steering-wheel limit over the ratio (+∞: none).
    pub fn road_wheel_rate_limit_radps(&self) -> f64 {
        if self.steer_rate_limit_degps > 0.0 {
            self.steer_rate_limit_degps.to_radians() / self.steering_ratio
        } else {
            f64::INFINITY
        }
    }

    /// Track width c = 2·S.F.·h, m.
    pub fn track_m(&self) -> f64 {
        2.0 * self.stability_factor * self.cg_height_m
    }

    /// Number of integration steps N = t/h, when t is a whole number of steps.
    pub fn steps(&self) -> Option<usize> {
        let n = (self.duration_s / self.step_s).round();
        let whole =
            n >= 1.0 && n <= MAX_STEPS as f64 && (n * self.step_s - self.duration_s).abs() <= 1e-9 * self.duration_s;
        whole.then_some(n as usize)
    }

    /// Problems that make a run meaningless, each naming the parameter and the allowed range.
    pub fn problems(&self) -> Vec<(Param, String)> {
        let mut out = Vec::new();
        for &p in Param::ALL {
            let v = self.get(p);
            let bad = match p.range() {
                Range::Positive => !(v.is_finite() && v > 0.0),
                Range::NonNegative => !(v.is_finite() && v >= 0.0),
                Range::Finite => !v.is_finite(),
            };
            if bad {
                let allowed = match p.range() {
                    Range::Positive => "a finite value > 0",
                    Range::NonNegative => "a finite value >= 0",
                    Range::Finite => "a finite value",
                };
                let unit = if p.unit() == "-" { String::new() } else { format!(" {}", p.unit()) };
                out.push((p, format!("{} = {} is outside the allowed range: {allowed}{unit}", p.name(), v)));
            }
        }
        let (b, l) = (self.cg_to_rear_axle_m, self.wheelbase_m);
        if b.is_finite() && l.is_finite() && b > 0.0 && b >= l {
            out.push((
                Param::CgToRearAxleM,
                format!("cg_to_rear_axle_m = {b} must lie strictly between 0 and wheelbase_m = {l} m"),
            ));
        }
        if self.steer_deg.is_finite() && self.steer_deg.abs() >= 90.0 {
            out.push((
                Param::SteerDeg,
                format!("steer_deg = {} must lie strictly between -90 and 90 deg", self.steer_deg),
            ));
        }
        if self.ackermann_pct.is_finite() && self.ackermann_pct > 100.0 {
            out.push((
                Param::AckermannPct,
                format!("ackermann_pct = {} must lie between 0 and 100 %", self.ackermann_pct),
            ));
        }
        if let Some(t) = self.steering_ratio_table {
            if self.steering_ratio != t.on_centre() {
                out.push((
                    Param::SteeringRatio,
                    format!(
                        "steering_ratio = {} differs from the on-centre ratio {} of the steering-ratio table {}: with a table, the table sets the ratio",
                        self.steering_ratio,
                        t.on_centre(),
                        t.label()
                    ),
                ));
            }
        }
        if let Some(why) = self.relaxation_problem() {
            out.push((Param::RelaxationLengthM, why));
        }
        if self.duration_s.is_finite()
            && self.step_s.is_finite()
            && self.step_s > 0.0
            && self.duration_s > 0.0
            && self.steps().is_none()
        {
            out.push((
                Param::StepS,
                format!(
                    "duration_s = {} must be a whole number (1 to {MAX_STEPS}) of step_s = {}",
                    self.duration_s, self.step_s
                ),
            ));
        }
        out
    }
}

impl Params {
    /// Why σ cannot come from the files where it is asked from them: an axle without a property
    /// file, a file without a usable PTY1, PTY2 or UNLOADED_RADIUS, or a length given as well.
    pub fn relaxation_problem(&self) -> Option<String> {
        if !self.relaxation_from_file {
            return None;
        }
        if self.relaxation_length_m != 0.0 {
            return Some(format!(
                "relaxation_length_m = {} and the relaxation length from the tire files: give one",
                self.relaxation_length_m
            ));
        }
        for (axle, file) in [("front", self.tires.front), ("rear", self.tires.rear)] {
            let Some(file) = file else {
                return Some(format!(
                    "the relaxation length from the tire files needs a property file on the {axle} axle; give relaxation_length_m instead"
                ));
            };
            if let Some(key) = file.relaxation_missing() {
                return Some(format!(
                    "the relaxation length from the tire files needs {key} > 0 in {} ({axle} axle), which it does not give",
                    file.label()
                ));
            }
        }
        None
    }
}

/// What runs must share to share a lock-step batch besides their step: see [`Params::batch_key`].
pub(crate) type BatchKey = ((usize, usize), usize, u8);

/// A per-axle value where one is given (> 0), else the common one.
fn or_common(axle: f64, common: f64) -> f64 {
    if axle > 0.0 {
        axle
    } else {
        common
    }
}

/// Steering ratio of the presets (the dissertation gives none; a typical passenger car's).
pub(crate) const DEFAULT_STEERING_RATIO: f64 = 16.0;
/// FMVSS 126 S5.2's sine-with-dwell frequency, the default of every sinusoidal maneuver, Hz.
pub(crate) const DEFAULT_FREQUENCY_HZ: f64 = 0.7;
/// FMVSS 126 S5.2's dwell at the second peak, s.
pub(crate) const DEFAULT_DWELL_S: f64 = 0.5;
/// The presets' body (the dissertation gives none; a mid-size car's), m.
pub(crate) const DEFAULT_VEHICLE_WIDTH_M: f64 = 1.8;
pub(crate) const DEFAULT_VEHICLE_LENGTH_M: f64 = 4.6;
/// The driver's default preview time and lag, s: an attentive driver's 0.1 s lag, and the preview of
/// 0.2–0.6 s with which the presets pass both ISO 3888 courses fastest at that lag (within 1.2 %).
pub(crate) const DEFAULT_DRIVER_PREVIEW_S: f64 = 0.6;
pub(crate) const DEFAULT_DRIVER_LAG_S: f64 = 0.1;

/// Upper bound on steps per run, so that one run's memory stays bounded (10^8 steps).
pub(crate) const MAX_STEPS: usize = 100_000_000;

/// The three nominal parameter sets of §4.3 (p. 35–36).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[derive(strum::VariantArray, strum::IntoStaticStr, strum::EnumString, strum::Display)]
#[strum(serialize_all = "snake_case")]
pub enum Preset {
    /// Parameter set 1: light car.
    Small,
    /// Parameter set 2: mid-size sedan.
    Medium,
    /// Parameter set 3: large SUV.
    Suv,
}

impl Preset {
    /// Label used in the dissertation's figure legends.
    pub fn label(self) -> &'static str {
        match self {
            Preset::Small => "Small car",
            Preset::Medium => "Medium car",
            Preset::Suv => "SUV",
        }
    }

    /// The preset's nominal parameters with the study-wide constants of §4.3.
    pub fn params(self) -> Params {
        let (l, b, m, iz, sf) = match self {
            Preset::Small => (2.6, 1.6, 1000.0, 1400.0, 1.5),
            Preset::Medium => (2.75, 1.65, 1500.0, 2200.0, 1.41),
            Preset::Suv => (3.0, 1.8, 2000.0, 2800.0, 1.125),
        };
        Params {
            wheelbase_m: l,
            cg_to_rear_axle_m: b,
            mass_kg: m,
            yaw_inertia_kgm2: iz,
            stability_factor: sf,
            rear_roll_stiffness_coeff: 1.0,
            cg_height_m: 0.5,
            cornering_stiffness_n_per_rad: 50_000.0,
            friction_mu0: 0.95,
            friction_load_slope: 0.2,
            speed_mps: 20.0,
            steer_deg: 2.0,
            duration_s: 10.0,
            step_s: 1.25e-3,
            front_roll_stiffness_coeff: 1.0,
            steering_ratio: DEFAULT_STEERING_RATIO,
            ackermann_pct: 0.0,
            frequency_hz: DEFAULT_FREQUENCY_HZ,
            steer_rate_degps: 0.0,
            dwell_s: DEFAULT_DWELL_S,
            amplitude_scale: 1.0,
            gross_vehicle_weight_rating_kg: 0.0,
            front_cornering_stiffness_n_per_rad: 0.0,
            rear_cornering_stiffness_n_per_rad: 0.0,
            steering_compliance_deg_per_kn: 0.0,
            front_tire_scaling: TireScaling::ONE,
            rear_tire_scaling: TireScaling::ONE,
            tire_pressure_pa: 0.0,
            radius_m: 0.0,
            lateral_accel_mps2: 0.0,
            tires: AxleTires::default(),
            steering_ratio_table: None,
            relaxation_length_m: 0.0,
            relaxation_from_file: false,
            vehicle_width_m: DEFAULT_VEHICLE_WIDTH_M,
            vehicle_length_m: DEFAULT_VEHICLE_LENGTH_M,
            driver_preview_s: DEFAULT_DRIVER_PREVIEW_S,
            driver_lag_s: DEFAULT_DRIVER_LAG_S,
            driver_gain: 1.0,
            steer_rate_limit_degps: 0.0,
        }
    }
}

latdyn_core::named_by_strum!(Preset);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_alias_and_name_resolves_to_its_parameter() {
        for &p in Param::ALL {
            assert_eq!(Param::parse(p.name()), Some(p));
            assert_eq!(p.name().parse(), Ok(p));
            assert_eq!(Param::parse(p.alias()), Some(p));
            assert_eq!(Param::parse(&p.alias().to_uppercase()), Some(p));
        }
        assert_eq!(Param::parse("mass"), None);
        assert!("mass".parse::<Param>().unwrap_err().contains("did you mean `mass_kg`"));
    }

    #[test]
    fn nearest_name_suggests_the_intended_parameter() {
        assert_eq!(Param::nearest("mass_kgg"), Param::MassKg);
        assert_eq!(Param::nearest("stabilty_factor"), Param::StabilityFactor);
        assert_eq!(Param::nearest("kr"), Param::RearRollStiffnessCoeff);
    }

    #[test]
    fn presets_carry_section_4_3_values_and_a_track_of_two_sf_h() {
        let m = Preset::Medium.params();
        assert_eq!((m.wheelbase_m, m.cg_to_rear_axle_m, m.mass_kg), (2.75, 1.65, 1500.0));
        assert_eq!(m.track_m(), 1.41);
        assert_eq!(Preset::Small.params().track_m(), 1.5);
        assert_eq!(m.steps(), Some(8000));
        assert!(m.problems().is_empty());
    }

    #[test]
    fn problems_name_the_parameter_and_the_allowed_range() {
        let mut p = Preset::Medium.params();
        p.mass_kg = -1.0;
        p.cg_to_rear_axle_m = 3.0;
        p.step_s = 0.003;
        let probs = p.problems();
        let names: Vec<_> = probs.iter().map(|(p, _)| *p).collect();
        assert_eq!(names, vec![Param::MassKg, Param::CgToRearAxleM, Param::StepS]);
        assert!(probs[0].1.contains("> 0"), "{}", probs[0].1);
    }

    #[test]
    fn the_common_cornering_stiffness_sets_both_axles_unless_one_is_given() {
        let mut p = Preset::Medium.params();
        assert_eq!((p.front_cornering_stiffness(), p.rear_cornering_stiffness()), (50_000.0, 50_000.0));
        p.rear_cornering_stiffness_n_per_rad = 62_000.0;
        p.cornering_stiffness_n_per_rad = 40_000.0;
        assert_eq!((p.front_cornering_stiffness(), p.rear_cornering_stiffness()), (40_000.0, 62_000.0));
        p.front_cornering_stiffness_n_per_rad = -1.0;
        assert_eq!(p.problems()[0].0, Param::FrontCorneringStiffnessNPerRad);
    }
}
