//! Sampled designs: Saltelli (Sobol'), Morris, Latin hypercube, central composite and Box–Behnken.
//! The unit-cube or coded points come from `latdyn-sensitivity`; this module maps them onto each
//! vehicle's factor ranges and tags every run with where it sits in the design.

use latdyn_model::{Param, Params};
use latdyn_sensitivity::morris::{MorrisDesign, MorrisSelection};
use latdyn_sensitivity::rsm::{self, Alpha};
use latdyn_sensitivity::saltelli::{Block, SaltelliDesign};
use latdyn_sensitivity::DesignError;

/// The range a factor is sampled over.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FactorRange {
    /// nominal·(1 − span/100) to nominal·(1 + span/100), per vehicle.
    SpanPct(f64),
    /// Absolute bounds, the same for every vehicle.
    MinMax { min: f64, max: f64 },
}

/// One sampled parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Factor {
    pub param: Param,
    pub range: FactorRange,
}

impl Factor {
    /// Lower and upper bound around `nominal` (coded −1 and +1 of a response-surface design).
    pub fn bounds(&self, nominal: f64) -> (f64, f64) {
        match self.range {
            FactorRange::SpanPct(s) => (nominal * (1.0 - s / 100.0), nominal * (1.0 + s / 100.0)),
            FactorRange::MinMax { min, max } => (min, max),
        }
    }

    /// A unit-cube coordinate in physical units, as SALib's `scale_samples` computes it: u·(hi − lo) + lo.
    pub fn from_unit(&self, u: f64, nominal: f64) -> f64 {
        let (lo, hi) = self.bounds(nominal);
        u * (hi - lo) + lo
    }

    /// A coded coordinate (−1 → lo, +1 → hi) in physical units.
    pub fn from_coded(&self, c: f64, nominal: f64) -> f64 {
        let (lo, hi) = self.bounds(nominal);
        (lo + hi) / 2.0 + c * ((hi - lo) / 2.0)
    }
}

/// How a sampled design draws its points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// Saltelli's scheme on `n` base samples of a Sobol' sequence of dimension 2D.
    Sobol { n: u64, second_order: bool, scramble: bool, seed: u64 },
    /// `trajectories` Morris trajectories on a `levels`-level grid, optionally the most spread of
    /// `optimised_from` candidates (Campolongo 2007).
    Morris { trajectories: usize, levels: usize, optimised_from: Option<usize>, seed: u64 },
    /// `n` points, one per stratum in every factor.
    LatinHypercube { n: usize, maximin: bool, seed: u64 },
    /// Factorial corners, axial points at ±α and centre points (in the factorial and axial blocks).
    CentralComposite { alpha: Alpha, center_points: (usize, usize) },
    /// Mid-edge points of the cube and centre points (pyDOE3's default count when `None`).
    BoxBehnken { center_points: Option<usize> },
}

/// The sampled designs, by their key in a study file.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display
)]
#[strum(serialize_all = "snake_case")]
pub enum SampledKind {
    Sobol,
    Morris,
    LatinHypercube,
    CentralComposite,
    BoxBehnken,
}
latdyn_core::named_by_strum!(SampledKind);

impl SampledKind {
    /// The settings its block accepts besides `factors`, in the order messages list them.
    pub fn settings(self) -> &'static [&'static str] {
        match self {
            SampledKind::Sobol => &["n", "second_order", "scramble", "seed"],
            SampledKind::Morris => &["trajectories", "levels", "optimised_from", "seed"],
            SampledKind::LatinHypercube => &["n", "maximin", "seed"],
            SampledKind::CentralComposite => &["alpha", "center_points"],
            SampledKind::BoxBehnken => &["center_points"],
        }
    }

    /// The fewest factors it samples, and why (for the message; empty where it goes without saying).
    pub fn min_factors(self) -> (usize, &'static str) {
        match self {
            SampledKind::BoxBehnken => (3, " (Box–Behnken's mid-edge points need three)"),
            SampledKind::Sobol | SampledKind::Morris => {
                (2, " (with one factor there is nothing to apportion: run it one at a time)")
            }
            SampledKind::LatinHypercube | SampledKind::CentralComposite => (2, ""),
        }
    }

    /// Response-surface designs carry coded coordinates.
    pub fn is_coded(self) -> bool {
        matches!(self, SampledKind::CentralComposite | SampledKind::BoxBehnken)
    }
}

impl Method {
    /// The design's kind (its key in a study file).
    pub fn kind(&self) -> SampledKind {
        match self {
            Method::Sobol { .. } => SampledKind::Sobol,
            Method::Morris { .. } => SampledKind::Morris,
            Method::LatinHypercube { .. } => SampledKind::LatinHypercube,
            Method::CentralComposite { .. } => SampledKind::CentralComposite,
            Method::BoxBehnken { .. } => SampledKind::BoxBehnken,
        }
    }
}

/// The `alpha` choices of a central composite design, by their names in a study file.
const ALPHAS: [(Alpha, &str); 3] =
    [(Alpha::Rotatable, "rotatable"), (Alpha::FaceCentered, "face_centered"), (Alpha::Orthogonal, "orthogonal")];

/// The name of an `alpha` choice in a study file.
pub(crate) fn alpha_name(a: Alpha) -> &'static str {
    ALPHAS.iter().find(|(x, _)| *x == a).map(|(_, name)| *name).expect("every alpha has a name")
}

/// The `alpha` choice of that name.
pub(crate) fn alpha_from_name(name: &str) -> Option<Alpha> {
    ALPHAS.iter().find(|(_, n)| *n == name).map(|(a, _)| *a)
}

/// The names of the `alpha` choices, in the order messages list them.
pub(crate) fn alpha_names() -> impl Iterator<Item = &'static str> {
    ALPHAS.iter().map(|(_, name)| *name)
}

/// A sampled design: its method and factors, in the order given.
#[derive(Debug, Clone, PartialEq)]
pub struct Sampled {
    pub method: Method,
    pub factors: Vec<Factor>,
}

/// Where a run sits in a sampled design (the runs table's `sample_*`, `trajectory*`, `coded_*`).
#[derive(Debug, Clone, PartialEq)]
pub struct SampleTag {
    /// Base sample (sobol), trajectory (morris) or point (others).
    pub index: u64,
    pub block: Option<Block>,
    /// The column taken from the other matrix, for AB and BA rows.
    pub factor: Option<Param>,
    /// Morris: the trajectory and the step within it (0..=D).
    pub trajectory: Option<(u64, u64)>,
    /// Coded coordinates of a response-surface point, one per factor.
    pub coded: Vec<f64>,
}

/// A sampled design's points, built once per grid.
#[derive(Debug)]
pub enum Built {
    Saltelli(SaltelliDesign),
    Morris(MorrisDesign),
    /// Unit-cube points (Latin hypercube).
    Unit(Vec<Vec<f64>>),
    /// Coded points (central composite, Box–Behnken).
    Coded(Vec<Vec<f64>>),
}

impl Sampled {
    /// Builds the generator; fails only on settings the study file validation refuses.
    pub fn build(&self) -> Result<Built, DesignError> {
        let d = self.factors.len();
        Ok(match self.method {
            Method::Sobol { n, second_order, scramble, seed } => {
                Built::Saltelli(SaltelliDesign::new(d, n, second_order, scramble.then_some(seed))?)
            }
            Method::Morris { trajectories, levels, optimised_from, seed } => {
                let selection = optimised_from
                    .map_or(MorrisSelection::Random, |candidates| MorrisSelection::Optimised { candidates });
                Built::Morris(MorrisDesign::new(d, trajectories, levels, seed, selection)?)
            }
            Method::LatinHypercube { n, maximin, seed } => {
                Built::Unit(latdyn_sensitivity::lhs::latin_hypercube(n, d, seed, maximin)?)
            }
            Method::CentralComposite { alpha, center_points } => {
                Built::Coded(rsm::central_composite(d, alpha, center_points)?)
            }
            Method::BoxBehnken { center_points } => Built::Coded(rsm::box_behnken(d, center_points)?),
        })
    }
}

impl Built {
    /// Runs per vehicle.
    pub fn len(&self) -> u64 {
        match self {
            Built::Saltelli(s) => s.len(),
            Built::Morris(m) => m.len(),
            Built::Unit(p) | Built::Coded(p) => p.len() as u64,
        }
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Sets design run `r`'s factor values on `params` (around `nominal`) and says where it sits.
    pub fn apply(&self, design: &Sampled, r: u64, params: &mut Params, nominal: &Params) -> SampleTag {
        let set_unit = |params: &mut Params, u: &[f64]| {
            for (f, &x) in design.factors.iter().zip(u) {
                params.set(f.param, f.from_unit(x, nominal.get(f.param)));
            }
        };
        let mut tag = SampleTag { index: r, block: None, factor: None, trajectory: None, coded: Vec::new() };
        match self {
            Built::Saltelli(s) => {
                let mut u = vec![0.0; design.factors.len()];
                let run = s.run(r, &mut u);
                set_unit(params, &u);
                tag.index = run.sample_index;
                tag.block = Some(run.block);
                tag.factor = run.factor.map(|j| design.factors[j].param);
            }
            Built::Morris(m) => {
                let (u, run) = m.run(r);
                set_unit(params, u);
                tag.index = run.trajectory;
                tag.trajectory = Some((run.trajectory, run.step));
            }
            Built::Unit(points) => set_unit(params, &points[r as usize]),
            Built::Coded(points) => {
                let c = &points[r as usize];
                for (f, &x) in design.factors.iter().zip(c) {
                    params.set(f.param, f.from_coded(x, nominal.get(f.param)));
                }
                tag.coded = c.clone();
            }
        }
        tag
    }

    /// The values factor `f` takes at the two ends of its reach, around `nominal` (for range checks).
    pub(crate) fn reach(&self, design: &Sampled, f: &Factor, nominal: &Params) -> [f64; 2] {
        let (lo, hi) = self.extremes(design);
        let n = nominal.get(f.param);
        [lo, hi].map(|c| if design.method.kind().is_coded() { f.from_coded(c, n) } else { f.from_unit(c, n) })
    }

    /// The smallest and largest unit or coded coordinate any run takes (for range checks).
    pub fn extremes(&self, design: &Sampled) -> (f64, f64) {
        match (self, design.method) {
            (Built::Coded(points), _) => {
                points.iter().flatten().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| (lo.min(x), hi.max(x)))
            }
            _ => (0.0, 1.0),
        }
    }
}
