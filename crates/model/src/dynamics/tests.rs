use super::*;
use crate::params::Preset;

fn medium() -> Vehicle<f64> {
    Vehicle::new(|_| Preset::Medium.params())
}

#[test]
fn static_loads_sum_to_the_weight_and_split_by_b_over_l() {
    let v = medium();
    let t = v.tires(TireModel::Piecewise, 0.0, 0.0, 20.0, 0.0);
    let total: f64 = t.normal_load_n.iter().sum();
    assert!((total - 1500.0 * GRAVITY_MPS2).abs() < 1e-9);
    assert!((t.normal_load_n[0] - 1500.0 * 9.81 * 1.65 / 2.75 / 2.0).abs() < 1e-9);
    assert!(!t.wheel_lift);
}

#[test]
fn lateral_acceleration_moves_load_outward_by_m_h_ay_over_c() {
    let v = medium();
    let ay = 3.0;
    let t = v.tires(TireModel::Piecewise, 0.0, 0.0, 20.0, ay);
    let transfer = (t.normal_load_n[0] - t.normal_load_n[1]) / 2.0 + (t.normal_load_n[3] - t.normal_load_n[2]) / 2.0;
    assert!((transfer - 1500.0 * 0.5 * ay / 1.41).abs() < 1e-9, "{transfer}");
}

#[test]
fn an_unloaded_wheel_hands_the_axle_load_to_its_partner_and_has_zero_slip() {
    // with krs = 1 both axles lift at ay = g·S.F.; krs = 1.5 lifts the rear first (≈ 9.2 m/s²)
    let mut p = Preset::Medium.params();
    p.rear_roll_stiffness_coeff = 1.5;
    let v = Vehicle::<f64>::new(|_| p);
    let t = v.tires(TireModel::Piecewise, 0.0, 0.1, 20.0, 10.0);
    assert!(t.wheel_lift && !t.two_wheel_lift);
    assert_eq!(t.normal_load_n[2], 0.0);
    assert_eq!(t.normal_load_n[3], v.axle_load_rear_n);
    assert_eq!(t.normalized_slip[2], 0.0);
    assert!(t.normal_load_n[1] > 0.0);
    let v = medium();
    let t = v.tires(TireModel::Piecewise, 0.0, 0.1, 20.0, 15.0);
    assert!(t.two_wheel_lift, "wheels 2 and 3 (right side) both lift");
    assert_eq!((t.normal_load_n[1], t.normal_load_n[2]), (0.0, 0.0));
    assert_eq!((t.normal_load_n[0], t.normal_load_n[3]), (v.axle_load_front_n, v.axle_load_rear_n));
    let t = v.tires(TireModel::Piecewise, 0.0, 0.1, 20.0, -15.0);
    assert!(t.two_wheel_lift, "wheels 1 and 4 (left side) both lift");
}

#[test]
fn corrected_quadratic_solves_eq_4_1_with_the_chapter_4_loads() {
    // For fixed normalized forces, the corrected root X must satisfy X = ΣFy(X)/m exactly.
    let v = medium();
    let f = [0.62, 0.48, 0.41, 0.55];
    for &(vx, w) in &[(19.99, 0.12), (20.0, -0.05), (19.5, 0.3)] {
        let q = v.quadratic(Formulation::Corrected, &f);
        let vy_dot = v.lateral_accel(Formulation::Corrected, &q, vx, w);
        let x = vy_dot + vx * w;
        let mut t = v.tires(TireModel::Piecewise, 0.0, w, vx, x);
        t.normalized_force = f;
        let (lat, _) = v.direct_forces(&t, 2200.0);
        assert!((lat - x).abs() < 1e-12 * x.abs().max(1.0), "residual {} at X = {x}", lat - x);
    }
}

#[test]
fn b_with_its_rear_sign_flipped_breaks_eq_4_1_and_the_printed_parentheses_do_not() {
    // Regression test for the B sign question: only the rear difference as eqs. 4.5–4.6 give
    // it (the printed listing's parentheses) reproduces ΣFy; the flipped rear term does not.
    let v = medium();
    let f = [0.62, 0.48, 0.41, 0.55];
    let residual = |form: Formulation| {
        let q = v.quadratic(form, &f);
        // solve with the corrected CN so only B differs
        let vy_dot = v.lateral_accel(Formulation::Corrected, &q, 20.0, 0.0);
        let mut t = v.tires(TireModel::Piecewise, 0.0, 0.0, 20.0, vy_dot);
        t.normalized_force = f;
        (v.direct_forces(&t, 2200.0).0 - vy_dot).abs()
    };
    assert!(residual(Formulation::Thesis) < 1e-12);
    assert!(residual(Formulation::ThesisBRearSignFlipped) > 1e-3);
}

#[test]
fn yaw_equation_matches_the_direct_moment_of_the_tire_forces() {
    let v = medium();
    let f = [0.62, 0.48, 0.41, 0.55];
    for &x in &[0.0, 2.5, -4.0] {
        let mut t = v.tires(TireModel::Piecewise, 0.0, 0.0, 20.0, x);
        t.normalized_force = f;
        let (_, yaw) = v.direct_forces(&t, 2200.0);
        let w_dot = v.yaw_accel(&f, x);
        assert!((yaw - w_dot).abs() < 1e-10, "{yaw} vs {w_dot}");
    }
}

#[test]
fn small_a_takes_the_linear_branch_in_the_printed_code() {
    let v = medium();
    let q = Quadratic { a: 1e-6, b: 0.9, c: -2.0 };
    let x = v.lateral_accel(Formulation::Thesis, &q, 20.0, 0.0);
    assert_eq!(x, 2.0 / 0.9);
    let q = Quadratic { a: 1e-3, b: 0.9, c: -2.0 };
    let x = v.lateral_accel(Formulation::Thesis, &q, 20.0, 0.0);
    assert!((1e-3 * x * x + 0.9 * x - 2.0).abs() < 1e-12);
}

#[test]
fn corrected_root_keeps_full_precision_as_a_goes_to_zero() {
    // the printed −BN + √D cancels: at A = 1e-4 its root misses the quadratic by ~1e-13
    let v = medium();
    for a in [1e-3, 1e-4, 1e-6, 1e-9, 1e-12, 0.0] {
        let q = Quadratic { a, b: 0.9, c: -2.0 };
        let x = v.lateral_accel(Formulation::Corrected, &q, 20.0, 0.0);
        let residual = a * x * x + 0.9 * x - 2.0;
        assert!(residual.abs() <= 4.0 * f64::EPSILON * 2.0, "A = {a}: residual {residual:e}");
    }
    let q = Quadratic { a: 1e-4, b: 0.9, c: -2.0 };
    let printed = v.lateral_accel(Formulation::Thesis, &q, 20.0, 0.0);
    assert!((1e-4 * printed * printed + 0.9 * printed - 2.0).abs() > 8.0 * f64::EPSILON * 2.0);
}

#[test]
fn loads_and_yaw_with_shared_reciprocals_equal_plain_division_in_and_out_of_the_vouched_range() {
    // X = ±0, the edges of ACCEL_RANGE and beyond, ordinary values, ±∞ and NaN: vouched
    // (Markstein without per-dividend checks) or not (true division), the bits are the same
    let plain = medium();
    let fused = medium().with_fma_division(true);
    let (lo, hi) = ACCEL_RANGE;
    let f = [0.62, 0.48, 0.41, 0.55];
    for x in
        [0.0, -0.0, lo, -lo, lo.next_down(), hi, hi.next_up(), -hi, 3.0, -7.5, 1e-200, 1e60, f64::INFINITY, f64::NAN]
    {
        for x in [x, -x] {
            let (a, b) = (
                plain.tires(TireModel::Piecewise, 0.1, 0.2, 20.0, x),
                fused.tires(TireModel::Piecewise, 0.1, 0.2, 20.0, x),
            );
            for k in 0..4 {
                assert_eq!(a.normal_load_n[k].to_bits(), b.normal_load_n[k].to_bits(), "Fz{} at X = {x:e}", k + 1);
            }
            assert_eq!(plain.yaw_accel(&f, x).to_bits(), fused.yaw_accel(&f, x).to_bits(), "Ω̇ at X = {x:e}");
        }
    }
    assert!(fused.accel_vouches(3.0) && fused.accel_vouches(-0.0) && fused.accel_vouches(hi));
    assert!(!fused.accel_vouches(1e-200) && !fused.accel_vouches(f64::NAN) && !fused.accel_vouches(hi.next_up()));
}

#[test]
fn every_product_of_a_vouched_constant_and_x_or_x_squared_is_a_shared_dividend() {
    // the claim behind accel_vouches: c·X and c·X² stay ±0 or within SHARED_DIVIDEND_RANGE
    use crate::lanes::SHARED_DIVIDEND_RANGE;
    let (clo, chi) = ACCEL_PRODUCT_RANGE;
    let (xlo, xhi) = ACCEL_RANGE;
    let (dlo, dhi) = SHARED_DIVIDEND_RANGE;
    let ok = |d: f64| d == 0.0 || (dlo..=dhi).contains(&d.abs());
    let cs = [0.0, -0.0, clo, chi, -clo, -chi, clo.next_up(), chi.next_down(), 1.0, 1234.5];
    let xs = [0.0, -0.0, xlo, xhi, -xlo, -xhi, xlo.next_up(), xhi.next_down(), 1.0, 9.81];
    for c in cs {
        for x in xs {
            assert!(ok(c * x) && ok(c * (x * x)), "c = {c:e}, X = {x:e}");
        }
    }
}

#[test]
fn all_finite_is_exact_when_the_sum_it_tries_first_overflows_or_cancels() {
    use crate::lanes::Lanes;
    assert!(all_finite(&[f64::MAX, f64::MAX, 1.0]), "an overflowing sum of finite terms");
    assert!(!all_finite(&[f64::INFINITY, f64::NEG_INFINITY]));
    assert!(!all_finite(&[1.0, f64::NAN]) && !all_finite(&[f64::NEG_INFINITY, 2.0]));
    let mut a = Lanes([1.0; 16]);
    let mut b = Lanes([2.0; 16]);
    (a.0[1], b.0[1]) = (f64::MAX, f64::MAX);
    (a.0[2], b.0[2]) = (f64::INFINITY, f64::NEG_INFINITY);
    b.0[3] = f64::NAN;
    let m = all_finite(&[a, b]);
    assert_eq!((m.get(0), m.get(1), m.get(2), m.get(3), m.get(15)), (true, true, false, false, true));
    assert!(all_finite(&[Lanes([1.0; 16]), Lanes([-3.0; 16])]).all());
}

#[test]
fn a_compliant_steer_settles_where_the_front_force_puts_it_and_a_rigid_one_keeps_its_steer() {
    let mut p = Preset::Medium.params();
    p.steering_compliance_deg_per_kn = 0.4;
    p.front_cornering_stiffness_n_per_rad = 45_000.0;
    let v = Vehicle::<f64>::new(|_| p);
    let c = p.steering_compliance_rad_per_n();
    let front_force =
        |t: &TireState<f64>| (0..2).map(|k| t.normalized_force[k] * t.friction[k] * t.normal_load_n[k]).sum::<f64>();
    for (steer_deg, vy, w, x) in [(2.0, -0.1, 0.15, 3.0), (6.0, -0.5, 0.3, 7.0), (-1.0, 0.05, -0.08, -1.5)] {
        let steer = f64::to_radians(steer_deg);
        let (t, delta, settled) = v.compliant_tires(TireModel::Piecewise, vy, w, 20.0, x, steer);
        assert!(settled, "{steer_deg}°");
        let residual = delta - (steer - c * front_force(&t));
        assert!(residual.abs() < 1e-15, "{steer_deg}°: δ misses steer − c_s·Fyf by {residual:e}");
        assert!(delta.abs() < steer.abs() && delta.signum() == steer.signum(), "{steer_deg}°: {delta}");
    }
    // in the linear range (f = ᾱ) Fyf = C_f·(δ − k), so δ = (steer + c_s·C_f·k)/(1 + c_s·C_f)
    let (vy, w, vx) = (-0.01, 0.02, 20.0);
    let steer = 0.2f64.to_radians();
    let kinematic = (vy + v.cg_to_front_axle_m * w) / vx;
    let axle = 2.0 * 45_000.0;
    let closed = (steer + c * axle * kinematic) / (1.0 + c * axle);
    let (_, delta, _) = v.compliant_tires(TireModel::Piecewise, vy, w, vx, 0.3, steer);
    assert!((delta - closed).abs() < 1e-15, "{delta} vs {closed}");
    let rigid = medium();
    let (t, delta, settled) = rigid.compliant_tires(TireModel::Piecewise, vy, w, vx, 0.3, steer);
    let direct = rigid.tires_at(TireModel::Piecewise, vy, w, vx, 0.3, steer);
    assert!(settled && delta == steer && t.normalized_force == direct.normalized_force);
}

#[test]
fn each_axle_takes_its_own_cornering_stiffness() {
    let mut p = Preset::Medium.params();
    p.rear_cornering_stiffness_n_per_rad = 70_000.0;
    let (stiff, common) = (Vehicle::<f64>::new(|_| p), medium());
    let (a, b) = (
        stiff.tires(TireModel::Piecewise, -0.1, 0.1, 20.0, 1.0),
        common.tires(TireModel::Piecewise, -0.1, 0.1, 20.0, 1.0),
    );
    assert_eq!(a.normalized_slip[..2], b.normalized_slip[..2]);
    for k in 2..4 {
        assert!((a.normalized_slip[k] / b.normalized_slip[k] - 70_000.0 / 50_000.0).abs() < 1e-14);
    }
}

#[test]
fn negative_discriminant_gives_nan_not_a_panic() {
    let v = medium();
    let q = Quadratic { a: 1.0, b: 0.1, c: 5.0 };
    assert!(v.lateral_accel(Formulation::Corrected, &q, 20.0, 0.0).is_nan());
}
