use super::*;

/// The sections of a course as (start, end, right, left), rounded to the millimetre.
fn gates_mm(c: &Course) -> Vec<[i64; 4]> {
    let mm = |x: f64| (x * 1000.0).round() as i64;
    c.gates.iter().map(|g| [mm(g.start_m), mm(g.end_m), mm(g.right_m), mm(g.left_m)]).collect()
}

#[test]
fn iso3888_courses_have_the_standards_sections_for_body_widths_from_1_5_to_2_2_m() {
    for w in [1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1, 2.2] {
        for kind in [CourseKind::Iso3888_1, CourseKind::Iso3888_2] {
            let c = Course::new(kind, w);
            eprintln!("{kind:?} W = {w} m: sections (x from, x to, right cone line y, left cone line y):");
            for g in &c.gates {
                eprintln!("  {:7.2} {:7.2} {:7.3} {:7.3}", g.start_m, g.end_m, g.right_m, g.left_m);
            }
            let cones: Vec<String> =
                c.cone_pairs().iter().map(|(x, r, l)| format!("({x:.2}: {r:.3}, {l:.3})")).collect();
            eprintln!("  cone pairs: {}", cones.join(" "));
            // widths written out from the standards' tables
            let (first, second, third) = match kind {
                CourseKind::Iso3888_1 => (1.1 * w + 0.25, 1.2 * w + 0.25, 1.3 * w + 0.25),
                CourseKind::Iso3888_2 => (1.1 * w + 0.25, w + 1.0, f64::min(1.3 * w + 0.25, 3.0)),
            };
            for (g, width) in c.gates.iter().zip([first, second, third]) {
                assert!((g.width_m() - width).abs() < 1e-12, "{kind:?} {w}: {g:?}");
            }
            // the first section centred on the start, the last's right cone line in line with it
            assert!((c.gates[0].centre_m()).abs() < 1e-12);
            assert!((c.gates[2].right_m - c.gates[0].right_m).abs() < 1e-12);
            let offset = c.gates[1].right_m - c.gates[0].right_m;
            match kind {
                CourseKind::Iso3888_1 => assert!((offset - 3.5).abs() < 1e-12, "{offset}"),
                CourseKind::Iso3888_2 => assert!((c.gates[1].right_m - c.gates[0].left_m - 1.0).abs() < 1e-12),
            }
            assert!(c.narrowest_m() > w);
        }
    }
    // the medium body, by hand: ISO 3888-1 at 15, 30, 25, 25, 15 m; ISO 3888-2 at 12, 13.5, 11, 12.5, 12 m
    assert_eq!(
        gates_mm(&Course::new(CourseKind::Iso3888_1, 1.8)),
        [[0, 15_000, -1115, 1115], [45_000, 70_000, 2385, 4795], [95_000, 110_000, -1115, 1475]]
    );
    assert_eq!(
        gates_mm(&Course::new(CourseKind::Iso3888_2, 1.8)),
        [[0, 12_000, -1115, 1115], [25_500, 36_500, 2115, 4915], [49_000, 61_000, -1115, 1475]]
    );
    // 1.3W + 0.25 > 3 m: the last section is 3 m wide
    assert_eq!(gates_mm(&Course::new(CourseKind::Iso3888_2, 2.2))[2], [49_000, 61_000, -1335, 1665]);
}

#[test]
fn the_reference_path_runs_along_each_section_and_changes_lane_smoothly() {
    let c = Course::new(CourseKind::Iso3888_1, 1.8);
    for g in &c.gates {
        for k in 0..=20 {
            let x = g.start_m + (g.end_m - g.start_m) * k as f64 / 20.0;
            assert!((c.reference_y(x) - g.centre_m()).abs() < 1e-12, "x = {x}");
        }
    }
    // between sections y rises monotonically and its slope never exceeds the quintic's 15/8 Δy/L
    let (a, b) = (c.gates[0], c.gates[1]);
    let rise = b.centre_m() - a.centre_m();
    let steepest = 15.0 / 8.0 * rise / (b.start_m - a.end_m);
    let mut prev = c.reference_y(a.end_m);
    for k in 1..=300 {
        let x = a.end_m + (b.start_m - a.end_m) * k as f64 / 300.0;
        let y = c.reference_y(x);
        assert!(y >= prev && (y - prev) / ((b.start_m - a.end_m) / 300.0) <= steepest * 1.0001, "x = {x}");
        prev = y;
    }
    // beyond the last section the path runs straight on
    assert!((c.reference_y(c.end_m() + 50.0) - c.gates[2].centre_m()).abs() < 1e-12);
}

#[test]
fn a_path_table_needs_two_rows_finite_values_and_increasing_x() {
    assert!(PathTable::new(vec![0.0], vec![0.0]).unwrap_err().contains("at least two rows"));
    assert!(PathTable::new(vec![0.0, 1.0, 1.0], vec![0.0; 3])
        .unwrap_err()
        .starts_with("row 3: x_m = 1 does not increase"));
    assert!(PathTable::new(vec![0.0, 2.0, 1.0], vec![0.0; 3]).unwrap_err().starts_with("row 3"));
    assert!(PathTable::new(vec![0.0, f64::NAN], vec![0.0; 2]).unwrap_err().starts_with("row 2"));
    let t = PathTable::new(vec![0.0, 10.0, 20.0], vec![0.0, 2.0, 2.0]).unwrap();
    assert_eq!((t.y_at(-5.0), t.y_at(5.0), t.y_at(15.0), t.y_at(99.0)), (0.0, 1.0, 2.0, 2.0));
}

#[test]
fn the_body_extent_along_a_cone_line_is_the_rotated_rectangle_cut_there() {
    // 4 m by 2 m, centred on the origin, heading along x: its full width wherever it reaches
    let straight = body_corners((0.0, 0.0, 0.0), 2.0, 4.0, 0.0);
    assert_eq!(extent_at(&straight, 1.0), Some((-1.0, 1.0)));
    assert_eq!(extent_at(&straight, 2.0), Some((-1.0, 1.0)));
    assert_eq!(extent_at(&straight, 2.5), None);
    // turned 90° left: along x it is 2 m long and 4 m wide
    let turned = body_corners((0.0, 0.0, std::f64::consts::FRAC_PI_2), 2.0, 4.0, 0.0);
    let (lo, hi) = extent_at(&turned, 0.5).unwrap();
    assert!((lo + 2.0).abs() < 1e-12 && (hi - 2.0).abs() < 1e-12, "{lo} {hi}");
    // a 2 m square turned 45°: through its centre the cut is its diagonal, 2√2
    let diag = body_corners((0.0, 0.0, std::f64::consts::FRAC_PI_4), 2.0, 2.0, 0.0);
    let (lo, hi) = extent_at(&diag, 0.0).unwrap();
    assert!((hi - 2f64.sqrt()).abs() < 1e-12 && (lo + 2f64.sqrt()).abs() < 1e-12, "{lo} {hi}");
    // the mass centre 0.5 m behind the rectangle's centre moves the body forward
    let ahead = body_corners((0.0, 0.0, 0.0), 2.0, 4.0, 0.5);
    assert!(extent_at(&ahead, 2.4).is_some() && extent_at(&ahead, -1.6).is_none());
}

#[test]
fn a_lookup_from_any_segment_gives_the_bisected_value_bit_for_bit() {
    let path = Course::new(CourseKind::Iso3888_2, 1.9).reference_path();
    let n = path.x_m.len();
    for k in 0..=2000 {
        let x = -3.0 + 0.0917 * k as f64;
        for from in [0, 7, n / 2, n - 2, n + 5] {
            let (y, at) = path.y_from(x, from);
            assert_eq!(y.to_bits(), path.y_at(x).to_bits(), "x = {x} from {from}");
            assert!(at < n);
        }
    }
}

#[test]
fn courses_in_lanes_give_each_lanes_own_reference_path_bit_for_bit() {
    use crate::lanes::{Lanes, Real};
    let widths = [1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1, 2.2];
    for kind in [CourseKind::Iso3888_1, CourseKind::Iso3888_2] {
        let courses = widths.map(|w| Course::new(kind, w));
        let curve = CourseCurve::<Lanes<8>>::new(&courses.each_ref());
        for i in 0..=1500 {
            let x = -5.0 + 0.1 * i as f64 + 0.003 * (i % 7) as f64;
            let y = curve.y_at(Lanes::<8>::splat(x));
            for (k, c) in courses.iter().enumerate() {
                assert_eq!(y.lane(k).to_bits(), c.reference_y(x).to_bits(), "{kind:?} W = {} x = {x}", widths[k]);
            }
        }
        // the drawn points lie on the curve, and reach 100 m past the last section
        let drawn = courses[3].reference_path();
        assert!(drawn.x_m.iter().zip(&drawn.y_m).all(|(&x, &y)| y == courses[3].reference_y(x)));
        assert_eq!(drawn.end_m(), courses[3].end_m() + 100.0);
    }
}
