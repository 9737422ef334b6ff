//! Response-surface designs in coded units (factorial corners ±1, axial points ±α, centre 0):
//! central composite and Box–Behnken, row for row as pyDOE3's `ccdesign` and `bbdesign`.

use crate::DesignError;

/// Where a central composite design puts its axial points.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Alpha {
    /// α = (2^k)^(1/4): prediction variance depends only on the distance from the centre.
    Rotatable,
    /// α = 1, axial points on the faces of the cube (pyDOE3's face='faced'): 3 levels per factor.
    FaceCentered,
    /// α making the quadratic terms' estimates uncorrelated, pyDOE3's formula (depends on the
    /// centre points).
    Orthogonal,
}

/// Coded points (±1 factorial corners, ±α axial points, centre points), same rows in the same
/// order as pyDOE3.ccdesign(factors, center=center_points, alpha=…, face=…) with
/// face='circumscribed' for Rotatable/Orthogonal and face='faced' for FaceCentered: the 2^k
/// corners (last factor alternating fastest), `center_points.0` centres, for each factor its −α
/// and +α axial points, then `center_points.1` centres. factors ≥ 2.
pub fn central_composite(
    factors: usize,
    alpha: Alpha,
    center_points: (usize, usize),
) -> Result<Vec<Vec<f64>>, DesignError> {
    if factors < 2 {
        return Err(DesignError::TooFewFactors { min: 2, got: factors });
    }
    let corners = u32::try_from(factors).ok().and_then(|k| 1usize.checked_shl(k)).filter(|&c| c.leading_zeros() > 0);
    let rows =
        corners.and_then(|c| c.checked_add(center_points.0)?.checked_add(2 * factors)?.checked_add(center_points.1));
    let mut design = allocate(rows, factors, "factors")?;
    let corners = corners.unwrap_or(0);
    design.extend((0..corners).map(|r| corner(r, factors)));
    design.extend((0..center_points.0).map(|_| vec![0.0; factors]));
    let a = ccd_alpha(factors, alpha, center_points);
    for i in 0..factors {
        for sign in [-1.0, 1.0] {
            let mut row = vec![0.0; factors];
            row[i] = sign * a;
            design.push(row);
        }
    }
    design.extend((0..center_points.1).map(|_| vec![0.0; factors]));
    Ok(design)
}

/// The α this design uses: 1 for face-centred; (2^k)^(1/4) rotatable; pyDOE3's orthogonal
/// formula √(k (1 + n_a0/(2k)) / (1 + n_c0/2^k)), n_c0 and n_a0 the centre points of the
/// factorial and axial blocks. Evaluated in pyDOE3's order so the values agree to the bit.
pub fn ccd_alpha(factors: usize, alpha: Alpha, center_points: (usize, usize)) -> f64 {
    let k = factors as f64;
    let corners = 2f64.powi(i32::try_from(factors).unwrap_or(i32::MAX));
    match alpha {
        Alpha::FaceCentered => 1.0,
        Alpha::Rotatable => corners.powf(0.25),
        Alpha::Orthogonal => {
            let (nco, nao) = (center_points.0 as f64, center_points.1 as f64);
            (k * (1.0 + nao / (2.0 * k)) / (1.0 + nco / corners)).powf(0.5)
        }
    }
}

/// Coded points, same rows in the same order as pyDOE3.bbdesign(factors, center=center_points):
/// for each pair of factors i < j the 2² corners (−−, −+, +−, ++) with the others at 0, then the
/// centre points. factors ≥ 3 (TooFewFactors). If center_points is None use pyDOE3's default
/// centre count ([`box_behnken_default_center_points`]).
pub fn box_behnken(factors: usize, center_points: Option<usize>) -> Result<Vec<Vec<f64>>, DesignError> {
    if factors < 3 {
        return Err(DesignError::TooFewFactors { min: 3, got: factors });
    }
    let centers = center_points.unwrap_or_else(|| box_behnken_default_center_points(factors));
    let rows = factors.checked_mul(factors - 1).and_then(|p| p.checked_mul(2)).and_then(|e| e.checked_add(centers));
    let mut design = allocate(rows, factors, "factors")?;
    for i in 0..factors - 1 {
        for j in i + 1..factors {
            for r in 0..4 {
                let mut row = vec![0.0; factors];
                let c = corner(r, 2);
                (row[i], row[j]) = (c[0], c[1]);
                design.push(row);
            }
        }
    }
    design.extend((0..centers).map(|_| vec![0.0; factors]));
    Ok(design)
}

/// pyDOE3's default number of Box–Behnken centre points: its table for 3..=16 factors (3, 3, 6,
/// 6, 6, 8, 9, 10, 12, 12, 13, 14, 15, 16), else the number of factors.
pub fn box_behnken_default_center_points(factors: usize) -> usize {
    const TABLE: [usize; 17] = [0, 0, 0, 3, 3, 6, 6, 6, 8, 9, 10, 12, 12, 13, 14, 15, 16];
    TABLE.get(factors).copied().unwrap_or(factors)
}

/// Row `r` of the two-level full factorial in pyDOE3's `ff2n` order (itertools.product of
/// [−1, 1]: the last factor alternates fastest).
fn corner(r: usize, factors: usize) -> Vec<f64> {
    (0..factors).map(|j| if (r >> (factors - 1 - j)) & 1 == 1 { 1.0 } else { -1.0 }).collect()
}

/// An empty design with room for `rows` rows, or OutOfRange when that count overflowed (None) or
/// cannot be allocated.
fn allocate(rows: Option<usize>, factors: usize, what: &'static str) -> Result<Vec<Vec<f64>>, DesignError> {
    let err = DesignError::OutOfRange { what, value: factors as f64, reason: "the design does not fit in memory" };
    let rows = rows.ok_or(err.clone())?;
    Vec::<f64>::new().try_reserve_exact(rows.checked_mul(factors).ok_or(err.clone())?).map_err(|_| err.clone())?;
    let mut design = Vec::new();
    design.try_reserve_exact(rows).map_err(|_| err)?;
    Ok(design)
}
