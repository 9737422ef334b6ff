//! The parameter names: canonical names (Parquet column names), the dissertation's symbols as
//! aliases, units, ranges and where each applies.

use latdyn_core::Named;
use strum::VariantArray;

/// Every parameter a run depends on, in the order they appear as columns ([`Param::CORE`], then
/// [`Param::EXTENDED`]); its name is the column's, its [`alias`](Param::alias) the dissertation's symbol.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[derive(strum::VariantArray, strum::IntoStaticStr, strum::Display)]
#[strum(serialize_all = "snake_case")]
pub enum Param {
    /// l: distance between the axles, m.
    WheelbaseM,
    /// b: distance from the mass centre to the rear axle, m (a = l − b).
    CgToRearAxleM,
    /// m: total vehicle mass, kg.
    MassKg,
    /// Iz: yaw moment of inertia, kg·m².
    YawInertiaKgm2,
    /// S.F. = c/(2h): stability factor (track over twice the mass-centre height).
    StabilityFactor,
    /// krs: rear roll-stiffness coefficient, scales the rear axle's load transfer.
    RearRollStiffnessCoeff,
    /// h (`hh` in the code): mass-centre height, m.
    CgHeightM,
    /// Cα: tire cornering stiffness, N/rad.
    CorneringStiffnessNPerRad,
    /// µ0: tire/road friction coefficient at zero normal load.
    FrictionMu0,
    /// su: slope of the friction coefficient with normal load.
    FrictionLoadSlope,
    /// V: total vehicle speed, held constant, m/s.
    SpeedMps,
    /// δ: front-wheel step-steer angle, degrees.
    SteerDeg,
    /// t: simulated time, s.
    DurationS,
    /// h (time step, `t/N` in the code), s.
    StepS,
    /// krf: front roll-stiffness coefficient, the front counterpart of krs in eqs. 4.3–4.6 (§6.4).
    FrontRollStiffnessCoeff,
    /// i_s: steering ratio, steering-wheel angle over road-wheel angle (§6.4).
    SteeringRatio,
    /// Ackermann share of the front steer geometry, % (0 = parallel steer, 100 = full Ackermann).
    AckermannPct,
    /// f: frequency of a sine steer or a sine with dwell, Hz.
    FrequencyHz,
    /// δ̇: road-wheel steer rate of a ramp (or of a finite-rate step; 0 = instantaneous), deg/s.
    SteerRateDegps,
    /// Dwell of a sine with dwell at its second peak, s.
    DwellS,
    /// Sine-with-dwell amplitude as a multiple of the slowly-increasing-steer angle A at 0.3 g
    /// (FMVSS 126 S7.9.4: no run above the series' final amplitude, 6.5A or 270°, at most 300°).
    AmplitudeScale,
    /// GVWR: gross vehicle weight rating, kg, FMVSS 126 S5.2.3's 3,500 kg threshold of the
    /// sine-with-dwell displacement limit; 0 (the default) = the run's mass m.
    GrossVehicleWeightRatingKg,
    /// Cα,f: cornering stiffness of each front tire, N/rad; 0 (the default) = Cα.
    FrontCorneringStiffnessNPerRad,
    /// Cα,r: cornering stiffness of each rear tire, N/rad; 0 (the default) = Cα.
    RearCorneringStiffnessNPerRad,
    /// c_s: steering compliance, road-wheel angle lost per kN of front-axle lateral force, deg/kN
    /// (CarSim's compliance steer; §6.4); 0 (the default) = a rigid steering system.
    SteeringComplianceDegPerKn,
    /// λFz0 of the front tires' property file, a factor on the file's LFZO (file tires only).
    FrontTireLfzo,
    /// λµy of the front tires: their peak lateral friction, a factor on the file's LMUY.
    FrontTireLmuy,
    /// λKyα of the front tires: their cornering stiffness, a factor on the file's LKY.
    FrontTireLky,
    /// λCy of the front tires: their shape factor, a factor on the file's LCY.
    FrontTireLcy,
    /// λEy of the front tires: their curvature factor, a factor on the file's LEY.
    FrontTireLey,
    /// λFz0 of the rear tires.
    RearTireLfzo,
    /// λµy of the rear tires.
    RearTireLmuy,
    /// λKyα of the rear tires.
    RearTireLky,
    /// λCy of the rear tires.
    RearTireLcy,
    /// λEy of the rear tires.
    RearTireLey,
    /// Inflation pressure of the file tires, Pa (MF 6.x pressure terms); 0 = each file's NOMPRES.
    TirePressurePa,
    /// R: path radius of the mass centre a `steady_state` maneuver holds, m (its sign is Ω's).
    RadiusM,
    /// a_y = VxΩ: lateral acceleration a `steady_state` maneuver holds, m/s².
    LateralAccelMps2,
    /// σ: relaxation length of every tire's lateral slip, m (Pacejka §7.2's first-order lag of
    /// the slip, dα′/dt = (|Vx|/σ)(α − α′)); 0 (the default) = the tires follow their slip at once.
    RelaxationLengthM,
    /// W: the body's overall width, m, which the ISO 3888 lane widths are built from.
    VehicleWidthM,
    /// The body's overall length, m, centred halfway between the axles (the cone check's rectangle).
    VehicleLengthM,
    /// T_p: the driver's preview time, s; the pure-pursuit look-ahead is L_d = V·T_p.
    DriverPreviewS,
    /// τ: the driver's neuromuscular lag, s (δ̇ = (δ_c − δ)/τ).
    DriverLagS,
    /// The factor on the pure-pursuit steer δ_c (1: Coulter's law as written).
    DriverGain,
    /// The driver's largest steering-wheel rate, deg/s; 0 (the default) = no limit.
    SteerRateLimitDegps,
}

/// Physical kind of a parameter's admissible range, used when validating input.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Range {
    /// Strictly positive.
    Positive,
    /// Zero or positive.
    NonNegative,
    /// Any finite value.
    Finite,
}

latdyn_core::named_by_strum!(Param);

// CORE and EXTENDED partition ALL
const _: () = assert!(Param::CORE.len() + Param::EXTENDED.len() == Param::VARIANTS.len());

impl Param {
    /// The parameters of the step-steer study: the columns every runs table carries.
    pub const CORE: [Param; 14] = Param::part(0);

    /// The §6.4 and maneuver parameters: columns only of studies that use them (so a study that
    /// does not keeps its runs table and canonical YAML byte for byte).
    pub const EXTENDED: [Param; 31] = Param::part(14);

    /// The parameters of property-file tires: columns only of studies with file tires.
    pub const FILE_TIRE: [Param; 11] = Param::part(25);

    /// `N` consecutive parameters of the declaration from `start`, so the two groups cannot drift from it.
    const fn part<const N: usize>(start: usize) -> [Param; N] {
        let mut out = [Param::WheelbaseM; N];
        let mut i = 0;
        while i < N {
            out[i] = Param::VARIANTS[start + i];
            i += 1;
        }
        out
    }

    /// The dissertation's symbol, accepted wherever a user types a parameter name.
    pub fn alias(self) -> &'static str {
        match self {
            Param::WheelbaseM => "l",
            Param::CgToRearAxleM => "b",
            Param::MassKg => "m",
            Param::YawInertiaKgm2 => "iz",
            Param::StabilityFactor => "sf",
            Param::RearRollStiffnessCoeff => "krs",
            Param::CgHeightM => "h",
            Param::CorneringStiffnessNPerRad => "c_alpha",
            Param::FrictionMu0 => "mu0",
            Param::FrictionLoadSlope => "su",
            Param::SpeedMps => "v",
            Param::SteerDeg => "delta",
            Param::DurationS => "t",
            Param::StepS => "dt",
            Param::FrontRollStiffnessCoeff => "krf",
            Param::SteeringRatio => "i_s",
            Param::AckermannPct => "ackermann",
            Param::FrequencyHz => "f",
            Param::SteerRateDegps => "delta_rate",
            Param::DwellS => "dwell",
            Param::AmplitudeScale => "amplitude",
            Param::GrossVehicleWeightRatingKg => "gvwr",
            Param::FrontCorneringStiffnessNPerRad => "c_alpha_f",
            Param::RearCorneringStiffnessNPerRad => "c_alpha_r",
            Param::SteeringComplianceDegPerKn => "c_s",
            Param::FrontTireLfzo => "lfzo_f",
            Param::FrontTireLmuy => "lmuy_f",
            Param::FrontTireLky => "lky_f",
            Param::FrontTireLcy => "lcy_f",
            Param::FrontTireLey => "ley_f",
            Param::RearTireLfzo => "lfzo_r",
            Param::RearTireLmuy => "lmuy_r",
            Param::RearTireLky => "lky_r",
            Param::RearTireLcy => "lcy_r",
            Param::RearTireLey => "ley_r",
            Param::TirePressurePa => "p_i",
            Param::RadiusM => "radius",
            Param::LateralAccelMps2 => "a_y",
            Param::RelaxationLengthM => "sigma",
            Param::VehicleWidthM => "width",
            Param::VehicleLengthM => "length",
            Param::DriverPreviewS => "t_p",
            Param::DriverLagS => "tau",
            Param::DriverGain => "k_driver",
            Param::SteerRateLimitDegps => "sw_rate_limit",
        }
    }

    /// Short label used in tables and figure axes, as the dissertation writes it.
    pub fn label(self) -> &'static str {
        match self {
            Param::WheelbaseM => "l",
            Param::CgToRearAxleM => "b",
            Param::MassKg => "m",
            Param::YawInertiaKgm2 => "Iz",
            Param::StabilityFactor => "S.F.",
            Param::RearRollStiffnessCoeff => "krs",
            Param::CgHeightM => "h",
            Param::CorneringStiffnessNPerRad => "Cα",
            Param::FrictionMu0 => "µ0",
            Param::FrictionLoadSlope => "su",
            Param::SpeedMps => "V",
            Param::SteerDeg => "δ",
            Param::DurationS => "t",
            Param::StepS => "h",
            Param::FrontRollStiffnessCoeff => "krf",
            Param::SteeringRatio => "i_s",
            Param::AckermannPct => "Ack.",
            Param::FrequencyHz => "f",
            Param::SteerRateDegps => "δ̇",
            Param::DwellS => "dwell",
            Param::AmplitudeScale => "A scale",
            Param::GrossVehicleWeightRatingKg => "GVWR",
            Param::FrontCorneringStiffnessNPerRad => "Cαf",
            Param::RearCorneringStiffnessNPerRad => "Cαr",
            Param::SteeringComplianceDegPerKn => "c_s",
            Param::FrontTireLfzo => "λFz0 front",
            Param::FrontTireLmuy => "λµy front",
            Param::FrontTireLky => "λKy front",
            Param::FrontTireLcy => "λCy front",
            Param::FrontTireLey => "λEy front",
            Param::RearTireLfzo => "λFz0 rear",
            Param::RearTireLmuy => "λµy rear",
            Param::RearTireLky => "λKy rear",
            Param::RearTireLcy => "λCy rear",
            Param::RearTireLey => "λEy rear",
            Param::TirePressurePa => "p_i",
            Param::RadiusM => "R",
            Param::LateralAccelMps2 => "a_y",
            Param::RelaxationLengthM => "σ",
            Param::VehicleWidthM => "W",
            Param::VehicleLengthM => "L_body",
            Param::DriverPreviewS => "T_p",
            Param::DriverLagS => "τ",
            Param::DriverGain => "K_driver",
            Param::SteerRateLimitDegps => "δ̇_sw,max",
        }
    }

    pub fn unit(self) -> &'static str {
        match self {
            Param::WheelbaseM | Param::CgToRearAxleM | Param::CgHeightM => "m",
            Param::MassKg | Param::GrossVehicleWeightRatingKg => "kg",
            Param::YawInertiaKgm2 => "kg·m²",
            Param::StabilityFactor | Param::RearRollStiffnessCoeff => "-",
            Param::CorneringStiffnessNPerRad
            | Param::FrontCorneringStiffnessNPerRad
            | Param::RearCorneringStiffnessNPerRad => "N/rad",
            Param::SteeringComplianceDegPerKn => "deg/kN",
            Param::FrictionMu0 | Param::FrictionLoadSlope => "-",
            Param::SpeedMps => "m/s",
            Param::SteerDeg => "deg",
            Param::DurationS | Param::StepS | Param::DwellS => "s",
            Param::FrontRollStiffnessCoeff | Param::SteeringRatio | Param::AmplitudeScale => "-",
            Param::AckermannPct => "%",
            Param::FrequencyHz => "Hz",
            Param::SteerRateDegps => "deg/s",
            Param::TirePressurePa => "Pa",
            Param::RadiusM | Param::RelaxationLengthM | Param::VehicleWidthM | Param::VehicleLengthM => "m",
            Param::DriverPreviewS | Param::DriverLagS => "s",
            Param::DriverGain => "-",
            Param::SteerRateLimitDegps => "deg/s",
            Param::LateralAccelMps2 => "m/s²",
            Param::FrontTireLfzo
            | Param::FrontTireLmuy
            | Param::FrontTireLky
            | Param::FrontTireLcy
            | Param::FrontTireLey
            | Param::RearTireLfzo
            | Param::RearTireLmuy
            | Param::RearTireLky
            | Param::RearTireLcy
            | Param::RearTireLey => "-",
        }
    }

    /// The admissible range checked at validation (b < l is checked separately).
    pub fn range(self) -> Range {
        match self {
            Param::RearRollStiffnessCoeff
            | Param::FrictionLoadSlope
            | Param::FrontRollStiffnessCoeff
            | Param::AckermannPct
            | Param::SteerRateDegps
            | Param::DwellS
            | Param::GrossVehicleWeightRatingKg
            | Param::FrontCorneringStiffnessNPerRad
            | Param::RearCorneringStiffnessNPerRad
            | Param::SteeringComplianceDegPerKn
            | Param::RelaxationLengthM
            | Param::SteerRateLimitDegps => Range::NonNegative,
            Param::TirePressurePa => Range::NonNegative,
            Param::SteerDeg | Param::RadiusM | Param::LateralAccelMps2 => Range::Finite,
            _ => Range::Positive,
        }
    }

    /// Whether the parameter describes the vehicle (true) or the manoeuvre and numerics (false).
    pub fn is_vehicle(self) -> bool {
        !matches!(
            self,
            Param::SpeedMps
                | Param::SteerDeg
                | Param::DurationS
                | Param::StepS
                | Param::FrequencyHz
                | Param::SteerRateDegps
                | Param::DwellS
                | Param::AmplitudeScale
                | Param::RadiusM
                | Param::LateralAccelMps2
                | Param::DriverPreviewS
                | Param::DriverLagS
                | Param::DriverGain
                | Param::SteerRateLimitDegps
        )
    }

    /// Whether the parameter describes property-file tires ([`Param::FILE_TIRE`]).
    pub fn is_file_tire(self) -> bool {
        Param::FILE_TIRE.contains(&self)
    }

    /// Resolves a typed name: canonical name or alias, case-insensitive.
    pub fn parse(name: &str) -> Option<Param> {
        let lower = name.trim().to_ascii_lowercase();
        Param::ALL.iter().copied().find(|p| p.name() == lower || p.alias() == lower)
    }

    /// The valid name closest to `name` (edit distance), for "did you mean" messages.
    pub fn nearest(name: &str) -> Param {
        let lower = name.trim().to_ascii_lowercase();
        let mut best = (usize::MAX, Param::WheelbaseM);
        for &p in Param::ALL {
            for cand in [p.name(), p.alias()] {
                let d = latdyn_core::edit_distance(&lower, cand);
                if d < best.0 {
                    best = (d, p);
                }
            }
        }
        best.1
    }
}

/// [`Param::parse`]: a canonical name or the dissertation's symbol, case-insensitive.
impl std::str::FromStr for Param {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Param::parse(s).ok_or_else(|| format!("`{s}` is not a parameter (did you mean `{}`?)", Param::nearest(s)))
    }
}

/// Serialized by name, as every column and key names it.
impl serde::Serialize for Param {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}
