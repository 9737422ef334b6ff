//! Figures: PNG and SVG are reproducible byte for byte, PNGs are 800×600, SVGs carry their titles,
//! and a series without points is drawn rather than refused.

use latdyn::grau2002::appendix_figures;
use latdyn::report::{variation_figure, Series};
use std::path::{Path, PathBuf};

const VARIATION_TITLE: &str = "Variation of Steady State Lateral Velocity";

/// The appendix stems in the order `appendix_figures` returns them, with each figure's title.
const APPENDIX: [(&str, &str); 9] = [
    ("fig_A1", "Piece-wise Tire Model"),
    ("fig_A2", "The Piece-wise Tire Model"),
    ("fig_A3", "Lateral Force vs. Slip Angle for Several Normal Loads. Piece-wise Tire Model"),
    ("fig_A4", "Lateral Force vs. Normal Force for several slip angles. Piece-wise Tire Model"),
    ("fig_A5", "Comparison Between Magic Formula and Piece-wise Tire models"),
    ("fig_A6", "Lateral Velocity. Piece-wise Model and Magic Formula"),
    ("fig_A7", "Angular Velocity. Piece-wise Model and Magic Formula"),
    ("fig_A8", "Tire/Road Coefficient of Friction"),
    ("fig_4_2", "Response Data"),
];

/// Eleven steps of −50…50 % with a gentle curve, one per vehicle; the SUV misses one point.
fn vehicles() -> Vec<Series> {
    let curve = |label: &str, slope: f64, skip: Option<usize>| Series {
        label: label.to_string(),
        points: (0..11)
            .filter(|i| Some(*i) != skip)
            .map(|i| {
                let x = -50.0 + 10.0 * i as f64;
                (x, 1.0 + slope * x / 50.0 + 0.1 * (x / 50.0).powi(2))
            })
            .collect(),
    };
    vec![curve("Small car", 0.50, None), curve("SUV", 0.55, Some(3)), curve("Medium car", 0.52, None)]
}

/// Writes the variation figure and the appendix figures into `dir`; returns every stem with its title.
fn write_all(dir: &Path) -> Vec<(PathBuf, String)> {
    let stem = dir.join("fig_5_2");
    variation_figure(
        &stem,
        VARIATION_TITLE,
        "Variation of m, %",
        "Normalized Steady State Lateral Velocity",
        &vehicles(),
    )
    .unwrap();
    let appendix = appendix_figures(dir).unwrap();
    let expected: Vec<PathBuf> = APPENDIX.iter().map(|(name, _)| dir.join(name)).collect();
    assert_eq!(appendix, expected);
    let mut out = vec![(stem, VARIATION_TITLE.to_string())];
    out.extend(appendix.into_iter().zip(APPENDIX.iter().map(|(_, title)| title.to_string())));
    out
}

fn with_ext(stem: &Path, ext: &str) -> PathBuf {
    PathBuf::from(format!("{}.{ext}", stem.display()))
}

/// Width and height from a PNG's IHDR chunk (big-endian u32s at bytes 16 and 20).
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR", "first chunk is IHDR");
    let be = |at: usize| u32::from_be_bytes(bytes[at..at + 4].try_into().unwrap());
    (be(16), be(20))
}

#[test]
fn figures_are_identical_across_runs_and_well_formed() {
    let (first, second) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let runs = [write_all(first.path()), write_all(second.path())];
    for ((a, title), (b, _)) in runs[0].iter().zip(&runs[1]) {
        for ext in ["png", "svg"] {
            let (bytes_a, bytes_b) =
                (std::fs::read(with_ext(a, ext)).unwrap(), std::fs::read(with_ext(b, ext)).unwrap());
            assert!(bytes_a == bytes_b, "{} differs between runs", with_ext(a, ext).display());
        }
        let png = std::fs::read(with_ext(a, "png")).unwrap();
        assert_eq!(png_size(&png), (800, 600), "{}", a.display());
        let svg = std::fs::read_to_string(with_ext(a, "svg")).unwrap();
        assert!(svg.starts_with("<svg"), "{} is not an SVG", a.display());
        assert!(svg.contains(title.as_str()), "{} lacks its title {title:?}", a.display());
    }
}

#[test]
fn a_series_without_points_is_drawn_without_failing() {
    let dir = tempfile::tempdir().unwrap();
    let mut series = vehicles();
    series[1].points.clear();
    let partly = dir.path().join("fig_with_empty_series");
    variation_figure(&partly, VARIATION_TITLE, "Variation of b, %", "Normalized response", &series).unwrap();
    let svg = std::fs::read_to_string(with_ext(&partly, "svg")).unwrap();
    assert!(svg.contains("SUV"), "the empty series keeps its legend entry");

    let none = [Series { label: "Small car".to_string(), points: Vec::new() }];
    let nothing = dir.path().join("fig_without_points");
    variation_figure(&nothing, VARIATION_TITLE, "Variation of b, %", "Normalized response", &none).unwrap();
    for stem in [partly, nothing] {
        assert_eq!(png_size(&std::fs::read(with_ext(&stem, "png")).unwrap()), (800, 600));
    }
}
