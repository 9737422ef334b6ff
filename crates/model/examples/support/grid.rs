//! The dissertation's 2,401-run factorial grid, shared by the examples that time it.

use latdyn_model::{Param, Params};

/// m, Iz, S.F. and krs of `nominal` in 7 steps each from −50 % to +50 %: run i takes factor d
/// at level (i / 7^d) mod 7.
pub(crate) fn factorial_2401(nominal: Params) -> Vec<Params> {
    let params: Vec<Param> = ["m", "iz", "sf", "krs"].iter().map(|n| Param::parse(n).expect("a parameter")).collect();
    (0..7usize.pow(4))
        .map(|i| {
            let mut q = nominal;
            for (d, &p) in params.iter().enumerate() {
                q.set(p, nominal.get(p) * (0.5 + (i / 7usize.pow(d as u32) % 7) as f64 / 6.0));
            }
            q
        })
        .collect()
}
