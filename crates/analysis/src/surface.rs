//! The stationary point of a fitted quadratic surface y = β0 + bᵀx + xᵀBx and its kind, read off
//! the eigenvalues of B (all positive: a minimum, all negative: a maximum, mixed: a saddle).

use crate::models::{ModelKind, ModelResult};
use faer::{Mat, Side};
use latdyn_model::Param;

/// What the stationary point of a quadratic surface is; its name is the `stationary_kind` column.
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
pub enum StationaryKind {
    Minimum,
    Maximum,
    Saddle,
    /// B is singular (a ridge or a plane): no single stationary point.
    None,
}
latdyn_core::named_by_strum!(StationaryKind);

/// The stationary point in physical units, with B's eigenvalues (ascending).
#[derive(Debug, Clone, PartialEq)]
pub struct Stationary {
    pub kind: StationaryKind,
    /// x_s = −½ B⁻¹ b per parameter (empty for `None`).
    pub point: Vec<(Param, f64)>,
    /// The surface's value there.
    pub response: Option<f64>,
    pub eigenvalues: Vec<f64>,
    /// Whether the point lies within the range the design covers in every parameter (None
    /// until [`Stationary::locate`] is told that range).
    pub inside: Option<bool>,
}

impl Stationary {
    /// Notes whether the point is inside `region` (the smallest and largest value the design
    /// gives each parameter): outside it the surface is an extrapolation.
    pub fn locate(&mut self, region: &[(Param, f64, f64)]) {
        if self.point.is_empty() {
            return;
        }
        self.inside = Some(
            self.point
                .iter()
                .all(|(p, v)| region.iter().find(|r| r.0 == *p).is_some_and(|&(_, lo, hi)| lo <= *v && *v <= hi)),
        );
    }
}

/// The smallest and largest value the design of `study` gives each of `params` for `vehicle`.
pub fn region(study: &latdyn_study::Study, vehicle: &str, params: &[Param]) -> Vec<(Param, f64, f64)> {
    let grid = latdyn_study::Grid::new(study);
    let Some(v) = study.vehicles.iter().position(|x| x.name == vehicle) else { return Vec::new() };
    let mut out: Vec<(Param, f64, f64)> = params.iter().map(|p| (*p, f64::INFINITY, f64::NEG_INFINITY)).collect();
    for point in grid.points(0..grid.len()).filter(|pt| pt.vehicle == v) {
        for r in out.iter_mut() {
            let x = point.params.get(r.0);
            r.1 = r.1.min(x);
            r.2 = r.2.max(x);
        }
    }
    out
}

/// The stationary point of a quadratic model over `params` (its terms in the order
/// [`crate::models::multiple_terms`] gives them), or None if it was not fitted in full.
pub(crate) fn stationary(model: &ModelResult, params: &[Param]) -> Option<Stationary> {
    if model.kind != ModelKind::Quadratic {
        return None;
    }
    let fit = model.fit.as_ref()?;
    let d = params.len();
    let est: Vec<f64> = fit.terms.iter().map(|t| t.estimate).collect::<Option<_>>()?;
    if est.len() != 1 + d + d * (d - 1) / 2 + d {
        return None;
    }
    let b: Vec<f64> = est[1..=d].to_vec();
    let mut big_b = Mat::<f64>::zeros(d, d);
    let mut k = 1 + d;
    for i in 0..d {
        for j in i + 1..d {
            big_b[(i, j)] = est[k] / 2.0;
            big_b[(j, i)] = est[k] / 2.0;
            k += 1;
        }
    }
    for i in 0..d {
        big_b[(i, i)] = est[k + i];
    }
    let eig = big_b.self_adjoint_eigen(Side::Lower).ok()?;
    let values: Vec<f64> = (0..d).map(|i| eig.S()[i]).collect();
    let scale = values.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    // an eigenvalue below round-off of the largest: B is singular
    if scale == 0.0 || values.iter().any(|v| v.abs() <= scale * 1e-12) {
        return Some(Stationary {
            kind: StationaryKind::None,
            point: Vec::new(),
            response: None,
            eigenvalues: values,
            inside: None,
        });
    }
    let u = eig.U();
    // x_s = −½ Σ_i (u_iᵀ b / λ_i) u_i
    let mut x = vec![0.0; d];
    for (i, &lambda) in values.iter().enumerate() {
        let proj: f64 = (0..d).map(|r| u[(r, i)] * b[r]).sum();
        for (r, xr) in x.iter_mut().enumerate() {
            *xr -= 0.5 * proj / lambda * u[(r, i)];
        }
    }
    let quad: f64 = (0..d).map(|i| (0..d).map(|j| x[i] * big_b[(i, j)] * x[j]).sum::<f64>()).sum();
    let response = est[0] + b.iter().zip(&x).map(|(bi, xi)| bi * xi).sum::<f64>() + quad;
    let kind = if values.iter().all(|v| *v > 0.0) {
        StationaryKind::Minimum
    } else if values.iter().all(|v| *v < 0.0) {
        StationaryKind::Maximum
    } else {
        StationaryKind::Saddle
    };
    Some(Stationary {
        kind,
        point: params.iter().copied().zip(x).collect(),
        response: Some(response),
        eigenvalues: values,
        inside: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ols;

    fn model(terms: &[(&str, f64)]) -> ModelResult {
        let names: Vec<String> = terms.iter().map(|t| t.0.to_string()).collect();
        // an exact fit through enough points gives back the coefficients
        let mut cols = vec![Vec::new(); names.len()];
        let mut y = Vec::new();
        for i in 0..5 {
            for j in 0..5 {
                let (a, b) = (i as f64 - 2.0, j as f64 * 0.5 - 1.0);
                let row = [1.0, a, b, a * b, a * a, b * b];
                for (c, v) in cols.iter_mut().zip(row) {
                    c.push(v);
                }
                y.push(terms.iter().zip(row).map(|(t, v)| t.1 * v).sum());
            }
        }
        let fit = ols::fit(&names, &cols, &y, true).unwrap();
        ModelResult {
            analysis: "q".into(),
            kind: ModelKind::Quadratic,
            response: latdyn_model::Response::SteadyYawRate,
            vehicle: "medium".into(),
            parameter: None,
            n_excluded: 0,
            n_excluded_status: 0,
            nominal_response: None,
            fit: Some(fit),
            skipped: None,
        }
    }

    const P: [Param; 2] = [Param::MassKg, Param::YawInertiaKgm2];

    #[test]
    fn a_bowl_has_its_minimum_where_the_gradient_vanishes() {
        // y = 3 + (a − 1)² + 2(b + 0.5)² = 3 + 1 + 0.5 − 2a + 2b + a² + 2b²
        let m = model(&[("i", 4.5), ("a", -2.0), ("b", 2.0), ("a:b", 0.0), ("a2", 1.0), ("b2", 2.0)]);
        let s = stationary(&m, &P).unwrap();
        assert_eq!(s.kind, StationaryKind::Minimum);
        assert!((s.point[0].1 - 1.0).abs() < 1e-9 && (s.point[1].1 + 0.5).abs() < 1e-9, "{s:?}");
        assert!((s.response.unwrap() - 3.0).abs() < 1e-9);
    }

    #[test]
    fn a_product_term_alone_is_a_saddle_at_the_origin_and_a_ridge_has_no_point() {
        let s = stationary(&model(&[("i", 1.0), ("a", 0.0), ("b", 0.0), ("a:b", 1.0), ("a2", 0.0), ("b2", 0.0)]), &P);
        let s = s.unwrap();
        assert_eq!(s.kind, StationaryKind::Saddle);
        assert!(s.point.iter().all(|p| p.1.abs() < 1e-9));
        let ridge =
            stationary(&model(&[("i", 1.0), ("a", 1.0), ("b", 0.0), ("a:b", 0.0), ("a2", -1.0), ("b2", 0.0)]), &P);
        assert_eq!(ridge.unwrap().kind, StationaryKind::None);
    }

    #[test]
    fn a_cap_is_a_maximum() {
        let m = model(&[("i", 0.0), ("a", 1.0), ("b", 1.0), ("a:b", 0.5), ("a2", -1.0), ("b2", -1.0)]);
        let s = stationary(&m, &P).unwrap();
        assert_eq!(s.kind, StationaryKind::Maximum);
        // gradient: 1 − 2a + 0.5b = 0, 1 + 0.5a − 2b = 0 → a = b = 2/3
        assert!((s.point[0].1 - 2.0 / 3.0).abs() < 1e-9 && (s.point[1].1 - 2.0 / 3.0).abs() < 1e-9, "{s:?}");
    }
}
