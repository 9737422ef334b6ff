//! The response vocabulary: what a run reports (the step-response data of §4.3, the handling
//! metrics of the maneuvers) and the names of their columns. A leaf: it imports no other module
//! of the crate, so the metrics and the maneuvers both build on it without importing each other.

use serde::{Deserialize, Serialize};
use strum::VariantArray;

/// The ten response data of one run; `None` where a datum does not exist.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ResponseData {
    pub steady_vy_mps: Option<f64>,
    pub steady_yaw_rate_radps: Option<f64>,
    pub rise_time_vy_s: Option<f64>,
    pub rise_time_yaw_rate_s: Option<f64>,
    pub peak_time_vy_s: Option<f64>,
    pub peak_time_yaw_rate_s: Option<f64>,
    pub peak_to_steady_vy: Option<f64>,
    pub peak_to_steady_yaw_rate: Option<f64>,
    pub overshoot_vy_pct: Option<f64>,
    pub overshoot_yaw_rate_pct: Option<f64>,
}

impl ResponseData {
    /// The values in [`RESPONSE_NAMES`] order.
    pub fn values(&self) -> [Option<f64>; 10] {
        [
            self.steady_vy_mps,
            self.steady_yaw_rate_radps,
            self.rise_time_vy_s,
            self.rise_time_yaw_rate_s,
            self.peak_time_vy_s,
            self.peak_time_yaw_rate_s,
            self.peak_to_steady_vy,
            self.peak_to_steady_yaw_rate,
            self.overshoot_vy_pct,
            self.overshoot_yaw_rate_pct,
        ]
    }

    /// The value named `name` (one of [`RESPONSE_NAMES`]).
    pub fn get(&self, name: &str) -> Option<f64> {
        RESPONSE_NAMES.iter().position(|n| *n == name).and_then(|i| self.values()[i])
    }

    /// Data with every value missing, for runs whose series is not finite.
    pub fn missing() -> Self {
        Self::default()
    }
}

/// One response datum: a column of the runs table. Its name (`Display`, [`Response::name`]) is
/// the column's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[derive(strum::IntoStaticStr, strum::Display, strum::VariantNames)]
#[strum(serialize_all = "snake_case")]
pub enum Response {
    /// y1: steady-state lateral velocity Vy, m/s.
    #[strum(serialize = "steady_vy_mps")]
    SteadyVy,
    /// y2: steady-state yaw rate Ω, rad/s.
    #[strum(serialize = "steady_yaw_rate_radps")]
    SteadyYawRate,
    /// y3: lateral-velocity rise time, s.
    #[strum(serialize = "rise_time_vy_s")]
    RiseTimeVy,
    /// y4: yaw-rate rise time, s.
    #[strum(serialize = "rise_time_yaw_rate_s")]
    RiseTimeYawRate,
    /// y5: lateral-velocity peak-response time, s.
    #[strum(serialize = "peak_time_vy_s")]
    PeakTimeVy,
    /// y6: yaw-rate peak-response time, s.
    #[strum(serialize = "peak_time_yaw_rate_s")]
    PeakTimeYawRate,
    /// y7: lateral-velocity peak over steady value.
    PeakToSteadyVy,
    /// y8: yaw-rate peak over steady value.
    PeakToSteadyYawRate,
    /// Lateral-velocity overshoot, % of the steady value.
    OvershootVyPct,
    /// Yaw-rate overshoot, % of the steady value.
    OvershootYawRatePct,
    /// A handling metric of the study's maneuver (ISO 7401, ISO 4138, FMVSS 126): its column.
    /// Stays the last variant: [`RESPONSE_NAMES`] are the names before it.
    #[strum(transparent)]
    Handling(HandlingMetric),
}

/// Names of the step-response data, in column order: the names [`Response`] declares, but for
/// its last variant's (`Handling`, a metric's own name).
pub const RESPONSE_NAMES: [&str; 10] = leading(<Response as strum::VariantNames>::VARIANTS);

/// The first `N` of `names`, which must have exactly one more (the `Handling` variant's).
const fn leading<const N: usize>(names: &[&'static str]) -> [&'static str; N] {
    assert!(names.len() == N + 1, "Handling is the one variant after the step responses");
    let mut out = [""; N];
    let mut i = 0;
    while i < N {
        out[i] = names[i];
        i += 1;
    }
    out
}

impl Response {
    /// The step-response data, in column order: the runs table's (the declaration's, which
    /// [`RESPONSE_NAMES`] is taken from; a test holds the two together). Explicit because
    /// `Handling` carries a metric, so the enum has no list of its own.
    pub const ALL: [Response; 10] = [
        Response::SteadyVy,
        Response::SteadyYawRate,
        Response::RiseTimeVy,
        Response::RiseTimeYawRate,
        Response::PeakTimeVy,
        Response::PeakTimeYawRate,
        Response::PeakToSteadyVy,
        Response::PeakToSteadyYawRate,
        Response::OvershootVyPct,
        Response::OvershootYawRatePct,
    ];

    /// Position among the step-response data ([`RESPONSE_NAMES`]); None for a handling metric.
    fn step_index(self) -> Option<usize> {
        Response::ALL.iter().position(|r| *r == self)
    }

    /// Canonical name: the Parquet column.
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// The dissertation's symbol (Tables 5.2–5.4), accepted as an alias; overshoot there is
    /// the peak-to-steady ratio (its intercepts are ≈ 1.06).
    pub fn symbol(self) -> Option<&'static str> {
        ["y1", "y2", "y3", "y4", "y5", "y6", "y7", "y8"].get(self.step_index()?).copied()
    }

    /// Title used in tables, in the dissertation's capitals.
    pub fn title(self) -> &'static str {
        match self {
            Response::SteadyVy => "STEADY STATE LATERAL VELOCITY",
            Response::SteadyYawRate => "STEADY STATE ANGULAR VELOCITY",
            Response::RiseTimeVy => "LATERAL VELOCITY RISE TIME",
            Response::RiseTimeYawRate => "ANGULAR VELOCITY RISE TIME",
            Response::PeakTimeVy => "LATERAL VELOCITY PEAK-RESPONSE TIME",
            Response::PeakTimeYawRate => "ANGULAR VELOCITY PEAK-RESPONSE TIME",
            Response::PeakToSteadyVy => "LATERAL VELOCITY OVERSHOOT (PEAK/STEADY)",
            Response::PeakToSteadyYawRate => "ANGULAR VELOCITY OVERSHOOT (PEAK/STEADY)",
            Response::OvershootVyPct => "LATERAL VELOCITY OVERSHOOT (%)",
            Response::OvershootYawRatePct => "ANGULAR VELOCITY OVERSHOOT (%)",
            Response::Handling(m) => m.into(),
        }
    }

    /// Resolves a canonical name or symbol (or a handling metric's name), case-insensitive.
    pub fn parse(name: &str) -> Option<Response> {
        let n = name.trim().to_ascii_lowercase();
        Response::ALL
            .into_iter()
            .find(|r| r.name() == n || r.symbol() == Some(n.as_str()))
            .or_else(|| n.parse().ok().map(Response::Handling))
    }

    /// The response's value in `data` (the step-response data; None for a handling metric).
    pub fn of(self, data: &ResponseData) -> Option<f64> {
        data.values()[self.step_index()?]
    }
}

/// [`Response::parse`]: a name, a symbol or a handling metric's name.
impl std::str::FromStr for Response {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Response::parse(s).ok_or_else(|| format!("`{s}` is not a response"))
    }
}

/// One handling metric: a column of a maneuver study's runs table, its name the column's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[derive(strum::VariantArray, strum::IntoStaticStr, strum::EnumString, strum::Display)]
#[strum(serialize_all = "snake_case")]
pub enum HandlingMetric {
    /// ISO 7401: time from 50 % of the steer to 90 % of the steady a_y, s.
    #[strum(serialize = "lateral_accel_response_time_s")]
    LateralAccelResponseTime,
    /// ISO 7401: time from 50 % of the steer to the yaw-rate peak, s.
    #[strum(serialize = "yaw_rate_peak_response_time_s")]
    YawRatePeakResponseTime,
    /// Ω_ss/δ, (rad/s)/rad.
    SteadyYawRateGain,
    /// a_y,ss/δ, (m/s²)/rad.
    SteadyLateralAccelGain,
    /// TB = yaw-rate peak response time × steady sideslip angle β_ss taken along the steer's
    /// sign (sgn δ·atan(Vy_ss/Vx)), s·deg: a left and a right step give the same TB.
    #[strum(serialize = "tb_factor_s_deg")]
    TbFactor,
    /// |Ω̂/δ̂| at the excitation frequency, (rad/s)/rad.
    YawRateGain,
    /// arg(Ω̂/δ̂), deg in (−180, 180].
    #[strum(serialize = "yaw_rate_phase_deg")]
    YawRatePhase,
    /// |â_y/δ̂|, (m/s²)/rad.
    LateralAccelGain,
    /// arg(â_y/δ̂), deg.
    #[strum(serialize = "lateral_accel_phase_deg")]
    LateralAccelPhase,
    /// K = dδ/da_y − l/V² (road wheel): a ramp's over its linear range, a steady state's exact
    /// at its point, rad/(m/s²).
    UndersteerGradientRadPerMps2,
    /// K in deg/g.
    UndersteerGradientDegPerG,
    /// √(l/K) for K > 0, m/s.
    #[strum(serialize = "characteristic_speed_mps")]
    CharacteristicSpeed,
    /// √(−l/K) for K < 0, m/s.
    #[strum(serialize = "critical_speed_mps")]
    CriticalSpeed,
    /// Largest |a_y| of the run, m/s².
    #[strum(serialize = "max_lateral_accel_mps2")]
    MaxLateralAccel,
    /// A: steering-wheel angle at 0.3 g of the slowly increasing steer, deg.
    #[strum(serialize = "sis_steer_at_0_3g_deg")]
    SisSteerAt03g,
    /// The sine with dwell's road-wheel amplitude, deg.
    #[strum(serialize = "sine_with_dwell_amplitude_deg")]
    SineWithDwellAmplitude,
    /// Ω(T0 + 1 s)/ψ̇Peak.
    #[strum(serialize = "yaw_rate_ratio_1s")]
    YawRateRatio1s,
    /// Ω(T0 + 1.75 s)/ψ̇Peak.
    #[strum(serialize = "yaw_rate_ratio_1_75s")]
    YawRateRatio175s,
    /// Lateral displacement of the mass centre 1.07 s after the beginning of steer, toward the
    /// initial steer, m.
    #[strum(serialize = "lateral_displacement_m")]
    LateralDisplacement,
    /// 1 when both yaw-rate ratios and the displacement meet FMVSS 126's limits, else 0.
    SineWithDwellPass,
    /// δ of a steady state (road wheel), deg.
    #[strum(serialize = "steady_steer_deg")]
    SteadySteer,
    /// a_y = VxΩ of a steady state, m/s².
    #[strum(serialize = "steady_lateral_accel_mps2")]
    SteadyLateralAccel,
    /// β = atan(Vy/Vx) of a steady state, deg.
    #[strum(serialize = "sideslip_deg")]
    Sideslip,
    /// R = V/Ω of a steady state, m (null in straight running).
    #[strum(serialize = "steady_radius_m")]
    SteadyRadius,
    /// Slip angle α1 of the front-left wheel at a steady state, deg.
    #[strum(serialize = "slip_angle_fl_deg")]
    SlipAngleFl,
    /// α2, front right, deg.
    #[strum(serialize = "slip_angle_fr_deg")]
    SlipAngleFr,
    /// α3, rear right, deg.
    #[strum(serialize = "slip_angle_rr_deg")]
    SlipAngleRr,
    /// α4, rear left, deg.
    #[strum(serialize = "slip_angle_rl_deg")]
    SlipAngleRl,
    /// Fz1, front-left normal load at a steady state, N.
    #[strum(serialize = "normal_load_fl_n")]
    NormalLoadFl,
    /// Fz2, N.
    #[strum(serialize = "normal_load_fr_n")]
    NormalLoadFr,
    /// Fz3, N.
    #[strum(serialize = "normal_load_rr_n")]
    NormalLoadRr,
    /// Fz4, N.
    #[strum(serialize = "normal_load_rl_n")]
    NormalLoadRl,
    /// Fy1 = f·µ·Fz, front-left lateral force at a steady state, N.
    #[strum(serialize = "lateral_force_fl_n")]
    LateralForceFl,
    /// Fy2, N.
    #[strum(serialize = "lateral_force_fr_n")]
    LateralForceFr,
    /// Fy3, N.
    #[strum(serialize = "lateral_force_rr_n")]
    LateralForceRr,
    /// Fy4, N.
    #[strum(serialize = "lateral_force_rl_n")]
    LateralForceRl,
    /// ωn = √det A of the model linearized at a steady state, rad/s (null when det A ≤ 0).
    #[strum(serialize = "natural_frequency_radps")]
    NaturalFrequency,
    /// ζ = −tr A/(2√det A) of that linearization.
    DampingRatio,
    /// 1 when both eigenvalues of that linearization lie in the open left half-plane, else 0.
    Stable,
    /// Largest |Y − y_path(X)| of a closed-loop run: the mass centre's distance from the path, m.
    #[strum(serialize = "max_path_deviation_m")]
    MaxPathDeviation,
    /// Largest |Ω| of the run, rad/s.
    #[strum(serialize = "max_yaw_rate_radps")]
    MaxYawRate,
    /// Largest |β| = |atan(Vy/Vx)| of the run, deg.
    #[strum(serialize = "max_sideslip_deg")]
    MaxSideslip,
    /// Largest |δ|·i_s, the steering-wheel angle, deg.
    #[strum(serialize = "max_steering_wheel_angle_deg")]
    MaxSteeringWheelAngle,
    /// Largest steering-wheel rate between samples, |Δδ|·i_s/h, deg/s.
    #[strum(serialize = "max_steering_wheel_rate_degps")]
    MaxSteeringWheelRate,
    /// Cone pairs of an ISO 3888 course the body reached past either cone.
    ConesHit,
    /// 1 when an ISO 3888 run hit no cone and kept two wheels on each side down, else 0.
    Passed,
    /// The highest speed an ISO 3888 run passes at, bisected over the maneuver's bracket, m/s.
    #[strum(serialize = "max_passing_speed_mps")]
    MaxPassingSpeed,
}

/// Number of handling metrics; a metric's index among them is its discriminant.
pub(crate) const HANDLING_METRICS: usize = HandlingMetric::VARIANTS.len();

latdyn_core::named_by_strum!(HandlingMetric);

#[cfg(test)]
mod tests {
    use super::*;
    use latdyn_core::Named;

    #[test]
    fn the_step_responses_are_the_declared_variants_in_column_order() {
        assert_eq!(Response::ALL.map(Response::name), RESPONSE_NAMES);
        assert_eq!(RESPONSE_NAMES[0], "steady_vy_mps");
        for (i, m) in HandlingMetric::ALL.iter().enumerate() {
            assert_eq!(*m as usize, i, "a metric's discriminant indexes HandlingMetrics");
            assert_eq!(Response::Handling(*m).name(), m.name());
            assert_eq!(Response::Handling(*m).to_string(), m.name());
        }
    }

    #[test]
    fn responses_parse_by_name_symbol_or_metric_in_any_case() {
        for r in Response::ALL {
            assert_eq!(Response::parse(r.name()), Some(r));
            assert_eq!(r.to_string().parse::<Response>(), Ok(r));
        }
        assert_eq!(Response::parse(" Y2 "), Some(Response::SteadyYawRate));
        assert_eq!(Response::parse("TB_FACTOR_S_DEG"), Some(Response::Handling(HandlingMetric::TbFactor)));
        assert_eq!(Response::parse("y9"), None);
        assert!("steady".parse::<Response>().unwrap_err().contains("`steady`"));
    }
}
