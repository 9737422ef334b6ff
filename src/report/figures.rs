//! Figures as PNG (800×600) and SVG with plotters: the variation plots of Figures 5.1–5.40 and the
//! tire, friction and response figures of Appendix A and Figure 4.2, computed from the model code.
//! Text uses an embedded DejaVu Sans, and nothing depends on time or chance, so reruns are identical.

use crate::error::{Error, Result};
use crate::model::params::{Params, GRAVITY_MPS2};
use crate::model::simulate::TraceSample;
use crate::model::tire::{magic_formula, piecewise};
use crate::model::{simulate_traced, ModelConfig, Preset, ResponseData, TireModel};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontStyle;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// One curve of a variation plot: a vehicle's normalized response against the variation.
pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
}

/// Figures 5.1–5.40: normalized response (response / nominal response) against the parameter's
/// variation in %, one line with markers per series, legend, title and axes as the dissertation
/// writes them. Writes `<stem>.png` and `<stem>.svg`.
pub fn variation_figure(stem: &Path, title: &str, x_label: &str, y_label: &str, series: &[Series]) -> Result<()> {
    let mut chart = Chart::new(title, x_label, y_label);
    for (i, s) in series.iter().enumerate() {
        let mut points = s.points.clone();
        points.sort_by(|a, b| a.0.total_cmp(&b.0));
        chart.curves.push(Curve::line(&s.label, points, i).with_marker(MARKERS[i % MARKERS.len()]));
    }
    if let Some(parent) = stem.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
    }
    write_chart(stem, &chart)
}

/// Figures A.1–A.8 and 4.2 into `dir`, named fig_A1.png/.svg … fig_A8, fig_4_2 (returns the stems written).
pub fn appendix_figures(dir: &Path) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let car = Preset::Medium.params();
    let runs = TireRuns::new(dir)?;
    let charts = [
        ("fig_A1", fig_a1()),
        ("fig_A2", fig_a2(&car)),
        ("fig_A3", fig_a3(&car)),
        ("fig_A4", fig_a4(&car)),
        ("fig_A5", fig_a5()),
        ("fig_A6", fig_a6(&runs)),
        ("fig_A7", fig_a7(&runs)),
        ("fig_A8", fig_a8(&car)),
        ("fig_4_2", fig_4_2(&runs)),
    ];
    charts
        .into_iter()
        .map(|(name, chart)| {
            let stem = dir.join(name);
            write_chart(&stem, &chart)?;
            Ok(stem)
        })
        .collect()
}

// ---------------------------------------------------------------------------------------------
// Chart description: what a figure shows, independent of the backend that draws it.

/// Pixel size of every figure.
const SIZE: (u32, u32) = (800, 600);
/// The family name the embedded font is registered under.
const FONT: &str = "sans-serif";

/// Line colours, in series order (MATLAB-like: blue, red, green, magenta, black).
const PALETTE: [RGBColor; 5] =
    [RGBColor(0, 0, 230), RGBColor(220, 0, 0), RGBColor(0, 150, 0), RGBColor(190, 0, 190), RGBColor(0, 0, 0)];

/// Marker shapes, in series order, so that curves stay distinguishable in grey-scale prints.
const MARKERS: [Marker; 4] = [Marker::Circle, Marker::Square, Marker::Triangle, Marker::Diamond];

/// Length of a curve's sample line in the legend, pixels.
const LEGEND_LINE_PX: i32 = 30;

/// Colour of guide lines and their notes (Figure 4.2's construction lines).
const GUIDE: RGBColor = RGBColor(90, 90, 90);

/// Marker shapes of the variation plots.
#[derive(Clone, Copy)]
enum Marker {
    Circle,
    Square,
    Triangle,
    Diamond,
}

/// One polyline, with its legend label when it has one.
struct Curve {
    label: Option<String>,
    points: Vec<(f64, f64)>,
    color: RGBColor,
    width: u32,
    dashed: bool,
    marker: Option<Marker>,
}

impl Curve {
    /// A labelled data curve in the `i`-th palette colour.
    fn line(label: &str, points: Vec<(f64, f64)>, i: usize) -> Self {
        let color = PALETTE[i % PALETTE.len()];
        Curve { label: Some(label.to_string()), points, color, width: 2, dashed: false, marker: None }
    }

    /// An unlabelled thin construction line.
    fn guide(points: Vec<(f64, f64)>) -> Self {
        Curve { label: None, points, color: GUIDE, width: 1, dashed: false, marker: None }
    }

    /// Drawn dashed, to tell apart curves that nearly coincide (A.5–A.7) or guide levels.
    fn dashed(mut self) -> Self {
        self.dashed = true;
        self
    }

    /// A marker on every point, as the variation plots show their eleven steps.
    fn with_marker(mut self, marker: Marker) -> Self {
        self.marker = Some(marker);
        self
    }

    /// Another colour and stroke width (Figure 4.2's overshoot bar).
    fn with_color(mut self, color: RGBColor, width: u32) -> Self {
        self.color = color;
        self.width = width;
        self
    }

    fn style(&self) -> ShapeStyle {
        self.color.stroke_width(self.width)
    }

    /// The points that can be drawn (a non-finite value would break the axis ranges).
    fn finite_points(&self) -> impl Iterator<Item = (f64, f64)> + Clone + '_ {
        self.points.iter().copied().filter(|(x, y)| x.is_finite() && y.is_finite())
    }
}

/// A text placed at a data point, anchored by its `pos` corner and nudged a few pixels off it.
struct Note {
    at: (f64, f64),
    text: String,
    pos: Pos,
}

impl Note {
    fn new(at: (f64, f64), text: impl Into<String>, h: HPos, v: VPos) -> Self {
        Note { at, text: text.into(), pos: Pos::new(h, v) }
    }

    /// Pixels between the anchor point and the text, away from the side the text is anchored on.
    fn offset(&self) -> (i32, i32) {
        let dx = match self.pos.h_pos {
            HPos::Left => 5,
            HPos::Right => -5,
            HPos::Center => 0,
        };
        let dy = match self.pos.v_pos {
            VPos::Top => 4,
            VPos::Bottom => -4,
            VPos::Center => 0,
        };
        (dx, dy)
    }
}

/// Everything one figure shows.
struct Chart {
    title: String,
    subtitle: Option<String>,
    x_label: String,
    y_label: String,
    x_range: Option<(f64, f64)>,
    curves: Vec<Curve>,
    notes: Vec<Note>,
}

impl Chart {
    fn new(title: &str, x_label: &str, y_label: &str) -> Self {
        Chart {
            title: title.to_string(),
            subtitle: None,
            x_label: x_label.to_string(),
            y_label: y_label.to_string(),
            x_range: None,
            curves: Vec::new(),
            notes: Vec::new(),
        }
    }

    fn with_subtitle(mut self, subtitle: impl Into<String>) -> Self {
        self.subtitle = Some(subtitle.into());
        self
    }

    fn with_x_range(mut self, lo: f64, hi: f64) -> Self {
        self.x_range = Some((lo, hi));
        self
    }

    fn with_curves(mut self, curves: impl IntoIterator<Item = Curve>) -> Self {
        self.curves.extend(curves);
        self
    }

    /// Axis ranges: x tight to the data (or as set), y padded by 5 % so curves clear the frame.
    fn ranges(&self) -> ((f64, f64), (f64, f64)) {
        let points = || self.curves.iter().flat_map(Curve::finite_points);
        let x = self.x_range.unwrap_or_else(|| pad(extent(points().map(|p| p.0)), 0.0));
        (x, pad(extent(points().map(|p| p.1)), 0.05))
    }
}

/// Smallest and largest value, or None when there are none.
fn extent(values: impl Iterator<Item = f64>) -> Option<(f64, f64)> {
    values.fold(None, |acc, v| Some(acc.map_or((v, v), |(lo, hi): (f64, f64)| (lo.min(v), hi.max(v)))))
}

/// Widens a range by `frac` of its span on each side; an empty or single-valued range gets a
/// sensible width so that plotters always has an axis to draw.
fn pad(range: Option<(f64, f64)>, frac: f64) -> (f64, f64) {
    match range {
        None => (0.0, 1.0),
        Some((lo, hi)) if hi - lo <= 1e-12 * lo.abs().max(hi.abs()).max(1e-300) => {
            let half = if lo == 0.0 { 1.0 } else { 0.05 * lo.abs() };
            (lo - half, hi + half)
        }
        Some((lo, hi)) => (lo - frac * (hi - lo), hi + frac * (hi - lo)),
    }
}

// ---------------------------------------------------------------------------------------------
// Drawing: one function generic over the backend, written out as PNG and as SVG.

/// A point in backend pixels (plotters' `BackendCoord`).
type BackendCoord = (i32, i32);

/// Any plotters failure, kept as its message for [`Error::data`].
type DrawResult<T = ()> = std::result::Result<T, Box<dyn std::error::Error + Send + Sync>>;

/// Registers the embedded DejaVu Sans as plotters' "sans-serif" once per process.
fn ensure_font() -> std::result::Result<(), String> {
    static REGISTERED: OnceLock<std::result::Result<(), String>> = OnceLock::new();
    REGISTERED
        .get_or_init(|| {
            plotters::style::register_font(FONT, FontStyle::Normal, dejavu::sans::regular())
                .map_err(|_| "the embedded DejaVu Sans font could not be loaded".to_string())
        })
        .clone()
}

/// `<stem>.<ext>`, keeping any dots already in the stem.
fn with_ext(stem: &Path, ext: &str) -> PathBuf {
    let mut name = stem.as_os_str().to_owned();
    name.push(".");
    name.push(ext);
    PathBuf::from(name)
}

/// Writes `<stem>.png` and `<stem>.svg` of one chart.
fn write_chart(stem: &Path, chart: &Chart) -> Result<()> {
    let png = with_ext(stem, "png");
    ensure_font().map_err(|e| Error::data(&png, e))?;
    {
        let root = BitMapBackend::new(&png, SIZE).into_drawing_area();
        draw_chart(&root, chart).map_err(|e| Error::data(&png, e))?;
        root.present().map_err(|e| Error::data(&png, e))?;
    }
    let svg = with_ext(stem, "svg");
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, SIZE).into_drawing_area();
        draw_chart(&root, chart).map_err(|e| Error::data(&svg, e))?;
        root.present().map_err(|e| Error::data(&svg, e))?;
    }
    std::fs::write(&svg, text).map_err(|e| Error::io(&svg, e))
}

/// Title (shrunk to fit the width), optional subtitle, axes, curves, notes and legend.
fn draw_chart<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, chart: &Chart) -> DrawResult
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE)?;
    let root = root.margin(6, 0, 0, 0);
    let mut area = root.titled(&chart.title, fitted_font(&root, &chart.title, 22)?)?;
    if let Some(sub) = &chart.subtitle {
        area = area.titled(sub, fitted_font(&root, sub, 14)?)?;
    }
    let ((x0, x1), (y0, y1)) = chart.ranges();
    let mut ctx = ChartBuilder::on(&area)
        .margin_top(8)
        .margin_right(35)
        .margin_left(10)
        .margin_bottom(10)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    ctx.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .x_label_formatter(&|v| tick_label(*v))
        .y_label_formatter(&|v| tick_label(*v))
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .bold_line_style(BLACK.mix(0.12))
        .light_line_style(TRANSPARENT)
        .draw()?;
    for curve in &chart.curves {
        draw_curve(&mut ctx, curve)?;
    }
    for note in &chart.notes {
        let style = TextStyle::from((FONT, 15).into_font()).color(&GUIDE).pos(note.pos);
        ctx.draw_series(std::iter::once(
            EmptyElement::at(note.at) + Text::new(note.text.clone(), note.offset(), style),
        ))?;
    }
    draw_legend(&mut ctx, chart)
}

/// A tick value as MATLAB prints it: no trailing zeros ("-50", "0.95", "10000").
fn tick_label(v: f64) -> String {
    let text = format!("{v:.6}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".to_string()
    } else {
        text.to_string()
    }
}

/// The largest font, `max` pixels at most and 10 at least, at which `text` fits the figure's width.
fn fitted_font<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    text: &str,
    max: u32,
) -> DrawResult<TextStyle<'static>>
where
    DB::ErrorType: 'static,
{
    let width = root.dim_in_pixel().0.saturating_sub(30);
    let mut size = max;
    while size > 10 && root.estimate_text_size(text, &(FONT, size).into_font().into_text_style(root))?.0 > width {
        size -= 1;
    }
    Ok((FONT, size).into_font().into_text_style(root))
}

/// The chart context every figure draws on: f64 × f64 Cartesian axes.
type Ctx<'a, DB> =
    ChartContext<'a, DB, Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>>;

/// One curve: its line (solid or dashed), its markers, and its legend entry.
fn draw_curve<'a, DB: DrawingBackend + 'a>(ctx: &mut Ctx<'a, DB>, curve: &Curve) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let style = curve.style();
    let anno = if curve.dashed {
        ctx.draw_series(DashedLineSeries::new(curve.finite_points(), 8, 5, style))?
    } else {
        ctx.draw_series(LineSeries::new(curve.finite_points(), style))?
    };
    if let Some(label) = &curve.label {
        let (dashed, marker) = (curve.dashed, curve.marker);
        anno.label(label.as_str()).legend(move |c| {
            let (line, mark) = legend_parts(style, dashed, marker);
            EmptyElement::at(c) + line + mark
        });
    }
    if let Some(marker) = curve.marker {
        let fill = style.filled();
        ctx.draw_series(
            curve.finite_points().map(|p| EmptyElement::at(p) + Polygon::new(marker_outline(marker), fill)),
        )?;
    }
    Ok(())
}

/// A marker's outline in pixels around its centre (the circle as a 12-gon, so every marker is
/// one element type).
fn marker_outline(marker: Marker) -> Vec<BackendCoord> {
    match marker {
        Marker::Circle => (0..12)
            .map(|k| {
                let (s, c) = (k as f64 * std::f64::consts::PI / 6.0).sin_cos();
                ((4.5 * c).round() as i32, (4.5 * s).round() as i32)
            })
            .collect(),
        Marker::Square => vec![(-4, -4), (4, -4), (4, 4), (-4, 4)],
        Marker::Triangle => vec![(0, -5), (5, 4), (-5, 4)],
        Marker::Diamond => vec![(0, -6), (5, 0), (0, 6), (-5, 0)],
    }
}

/// The legend's sample of a curve: a short line (dashed like the curve, or one unbroken dash)
/// and the curve's marker on its middle (an invisible empty outline when it has none), always of
/// the same element types because plotters' legend wants one concrete type.
fn legend_parts(
    style: ShapeStyle,
    dashed: bool,
    marker: Option<Marker>,
) -> (DashedPathElement<std::vec::IntoIter<BackendCoord>, u32>, Polygon<BackendCoord>) {
    let (dash, gap) = if dashed { (6, 4) } else { (1000, 0) };
    let line = DashedPathElement::new(vec![(0, 0), (LEGEND_LINE_PX, 0)], dash, gap, style);
    let mark = match marker {
        Some(m) => {
            let centred = marker_outline(m).into_iter().map(|(x, y)| (x + LEGEND_LINE_PX / 2, y));
            Polygon::new(centred.collect::<Vec<_>>(), style.filled())
        }
        None => Polygon::new(Vec::new(), TRANSPARENT.filled()),
    };
    (line, mark)
}

/// The legend, in the plot corner that the curves and notes crowd least.
fn draw_legend<'a, DB: DrawingBackend + 'a>(ctx: &mut Ctx<'a, DB>, chart: &Chart) -> DrawResult
where
    DB::ErrorType: 'static,
{
    if chart.curves.iter().all(|c| c.label.is_none()) {
        return Ok(());
    }
    ctx.configure_series_labels()
        .position(legend_corner(chart))
        .margin(10)
        .legend_area_size(LEGEND_LINE_PX + 10)
        .label_font((FONT, 15))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK.mix(0.6))
        .draw()?;
    Ok(())
}

/// The corner whose legend-sized box holds the fewest curve samples and notes (ties: upper
/// right, upper left, lower right, lower left), so the legend rarely hides data.
fn legend_corner(chart: &Chart) -> SeriesLabelPosition {
    let ((x0, x1), (y0, y1)) = chart.ranges();
    let labels: Vec<&String> = chart.curves.iter().filter_map(|c| c.label.as_ref()).collect();
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as f64;
    // plot area ≈ 680 × 450 px; a legend line is ≈ 22 px high, a character ≈ 8.5 px wide
    let w = ((60.0 + 8.5 * longest) / 680.0).min(1.0);
    let h = ((14.0 + 22.0 * labels.len() as f64) / 450.0).min(1.0);
    let samples = sample_points(chart);
    let crowd = |left: bool, top: bool| {
        let inside = |&(x, y): &(f64, f64)| {
            let u = (x - x0) / (x1 - x0);
            let v = (y - y0) / (y1 - y0);
            (if left { u <= w } else { u >= 1.0 - w }) && (if top { v >= 1.0 - h } else { v <= h })
        };
        samples.iter().filter(|p| inside(p)).count()
    };
    let corners = [
        (SeriesLabelPosition::UpperRight, false, true),
        (SeriesLabelPosition::UpperLeft, true, true),
        (SeriesLabelPosition::LowerRight, false, false),
        (SeriesLabelPosition::LowerLeft, true, false),
    ];
    let mut best = (usize::MAX, SeriesLabelPosition::UpperRight);
    for (pos, left, top) in corners {
        let n = crowd(left, top);
        if n < best.0 {
            best = (n, pos);
        }
    }
    best.1
}

/// Points along every curve (ten per segment, so sparse series count their lines) and notes.
fn sample_points(chart: &Chart) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = chart.notes.iter().map(|n| n.at).collect();
    for curve in &chart.curves {
        let pts: Vec<(f64, f64)> = curve.finite_points().collect();
        out.extend(pts.first().copied());
        for pair in pts.windows(2) {
            let ((xa, ya), (xb, yb)) = (pair[0], pair[1]);
            out.extend((1..=10).map(|k| {
                let t = k as f64 / 10.0;
                (xa + t * (xb - xa), ya + t * (yb - ya))
            }));
        }
    }
    out
}

// ---------------------------------------------------------------------------------------------
// Appendix A and Figure 4.2, from the model code.

/// `n + 1` evenly spaced values from `lo` to `hi` (computed from the index, so no drift).
fn grid(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> + Clone {
    (0..=n).map(move |i| lo + (hi - lo) * i as f64 / n as f64)
}

/// Friction by the printed code's law µ = µ0 − su·Fz/(m·g).
fn code_friction(car: &Params, fz: f64) -> f64 {
    car.friction_mu0 - car.friction_load_slope * fz / (car.mass_kg * GRAVITY_MPS2)
}

/// Friction by eq. A.28, µ = µ0 − su·Fz/W, with W the static wheel load m·g/4.
fn eq_a28_friction(car: &Params, fz: f64) -> f64 {
    car.friction_mu0 - car.friction_load_slope * fz / (car.mass_kg * GRAVITY_MPS2 / 4.0)
}

/// Piece-wise tire lateral force Fy = f(Cα·tanα/(µFz))·µ·Fz at slip angle α (deg) and load Fz (N).
fn lateral_force(car: &Params, slip_deg: f64, fz: f64) -> f64 {
    let mu = code_friction(car, fz);
    let slip = car.cornering_stiffness_n_per_rad * slip_deg.to_radians().tan() / (mu * fz);
    piecewise(slip) * mu * fz
}

/// The tire-model conditions shared by Figures A.2–A.4.
fn tire_conditions(car: &Params) -> String {
    format!(
        "Cα = {} N/rad, µ = {} − {}·Fz/(m·g), m = {} kg (medium car)",
        car.cornering_stiffness_n_per_rad, car.friction_mu0, car.friction_load_slope, car.mass_kg
    )
}

/// The axes of Figures A.1 and A.5.
fn normalized_chart(title: &str) -> Chart {
    Chart::new(title, "Normalized slip angle", "Normalized lateral force")
}

/// A.1: the piece-wise curve f(ᾱ) over normalized slip −10…10.
fn fig_a1() -> Chart {
    let points = grid(-10.0, 10.0, 4000).map(|x| (x, piecewise(x))).collect();
    normalized_chart("Piece-wise Tire Model").with_curves([Curve::line("Piece-wise Model", points, 0)])
}

/// A.2: the piece-wise tire in newtons and degrees at one normal load, conditions in the subtitle.
fn fig_a2(car: &Params) -> Chart {
    const FZ_N: f64 = 6500.0;
    let points = grid(-80.0, 80.0, 3200).map(|a| (a, lateral_force(car, a, FZ_N))).collect();
    let sub = format!("{}; Fz = {FZ_N} N, µ = {:.3}", tire_conditions(car), code_friction(car, FZ_N));
    Chart::new("The Piece-wise Tire Model", "Slip angle, deg", "Lateral force, N")
        .with_subtitle(sub)
        .with_curves([Curve::line(&format!("Fz = {FZ_N} N"), points, 0)])
}

/// A.3: lateral force against slip angle at four normal loads (the load sensitivity).
fn fig_a3(car: &Params) -> Chart {
    let curves = [2000.0, 4000.0, 6000.0, 8000.0].into_iter().enumerate().map(|(i, fz)| {
        let points = grid(-50.0, 50.0, 2000).map(|a| (a, lateral_force(car, a, fz))).collect();
        Curve::line(&format!("Fz = {fz} N"), points, i)
    });
    Chart::new(
        "Lateral Force vs. Slip Angle for Several Normal Loads. Piece-wise Tire Model",
        "Slip angle, deg",
        "Lateral force, N",
    )
    .with_subtitle(tire_conditions(car))
    .with_curves(curves)
}

/// A.4: lateral force against normal load at four slip angles.
fn fig_a4(car: &Params) -> Chart {
    let curves = [2.0, 4.0, 6.0, 8.0].into_iter().enumerate().map(|(i, slip)| {
        let points = grid(0.0, 10_000.0, 2000).map(|fz| (fz, lateral_force(car, slip, fz))).collect();
        Curve::line(&format!("{slip} deg"), points, i)
    });
    Chart::new(
        "Lateral Force vs. Normal Force for several slip angles. Piece-wise Tire Model",
        "Normal force, N",
        "Lateral force, N",
    )
    .with_subtitle(tire_conditions(car))
    .with_curves(curves)
}

/// A.5: the Magic Formula and the piece-wise curve over normalized slip 0…10.
fn fig_a5() -> Chart {
    let xs = grid(0.0, 10.0, 2000);
    let magic = xs.clone().map(|x| (x, magic_formula(x))).collect();
    let piece = xs.map(|x| (x, piecewise(x))).collect();
    normalized_chart("Comparison Between Magic Formula and Piece-wise Tire models")
        .with_curves([Curve::line("Magic Formula", magic, 1), Curve::line("Piece-wise Model", piece, 0).dashed()])
}

/// The medium car's 5 s step-steer runs with each tire model (default thesis model otherwise),
/// shared by Figures A.6, A.7 and 4.2, with the manoeuvre written out for their subtitles.
struct TireRuns {
    piecewise: (ResponseData, Vec<TraceSample>),
    magic_formula: (ResponseData, Vec<TraceSample>),
    conditions: String,
}

impl TireRuns {
    fn new(dir: &Path) -> Result<Self> {
        let mut params = Preset::Medium.params();
        params.duration_s = 5.0;
        let conditions = format!(
            "Medium car, V = {} m/s, {} deg step steer, thesis model, RK4 with h = {} ms",
            params.speed_mps,
            params.steer_deg,
            params.step_s * 1e3
        );
        let run = |tire: TireModel| {
            let model = ModelConfig { tire, ..ModelConfig::default() };
            simulate_traced(&params, &model)
                .map(|(outcome, trace)| (outcome.response, trace))
                .map_err(|e| Error::data(dir, format!("medium-car run for the appendix figures: {e}")))
        };
        Ok(TireRuns { piecewise: run(TireModel::Piecewise)?, magic_formula: run(TireModel::MagicFormula)?, conditions })
    }

    /// One curve per tire model of `value` against time.
    fn curves(&self, value: impl Fn(&TraceSample) -> f64) -> [Curve; 2] {
        let series = |trace: &[TraceSample]| trace.iter().map(|s| (s.t_s, value(s))).collect();
        [
            Curve::line("Piece-wise Model", series(&self.piecewise.1), 0),
            Curve::line("Magic Formula", series(&self.magic_formula.1), 1).dashed(),
        ]
    }
}

/// A.6: lateral velocity of the two tire models' runs.
fn fig_a6(runs: &TireRuns) -> Chart {
    Chart::new("Lateral Velocity. Piece-wise Model and Magic Formula", "Time, s", "Lateral velocity, m/s")
        .with_subtitle(runs.conditions.as_str())
        .with_curves(runs.curves(|s| s.vy_mps))
}

/// A.7: yaw rate (deg/s) of the two tire models' runs.
fn fig_a7(runs: &TireRuns) -> Chart {
    Chart::new("Angular Velocity. Piece-wise Model and Magic Formula", "Time, s", "Angular velocity, deg/s")
        .with_subtitle(runs.conditions.as_str())
        .with_curves(runs.curves(|s| s.yaw_rate_radps.to_degrees()))
}

/// A.8: friction against normal load by the printed code's law and by eq. A.28, which differ
/// because the code divides by the vehicle's weight and A.28 by the wheel's static load.
fn fig_a8(car: &Params) -> Chart {
    let loads = grid(0.0, 5000.0, 10);
    let code = loads.clone().map(|fz| (fz, code_friction(car, fz))).collect();
    let a28 = loads.map(|fz| (fz, eq_a28_friction(car, fz))).collect();
    let w = car.mass_kg * GRAVITY_MPS2 / 4.0;
    Chart::new("Tire/Road Coefficient of Friction", "Normal load on tire, N", "Coefficient of friction")
        .with_subtitle(format!("Medium car, m = {} kg, static wheel load W = m·g/4 = {w:.0} N", car.mass_kg))
        .with_curves([
            Curve::line("Printed code: µ = 0.95 − 0.2·Fz/(m·g)", code, 0),
            Curve::line("Eq. A.28: µ = 0.95 − 0.2·Fz/W", a28, 1).dashed(),
        ])
}

/// 4.2: the medium car's yaw rate with the response data of §4.3 marked on it.
fn fig_4_2(runs: &TireRuns) -> Chart {
    let (response, trace) = &runs.piecewise;
    let points: Vec<(f64, f64)> = trace.iter().map(|s| (s.t_s, s.yaw_rate_radps)).collect();
    let t_end = points.last().map_or(5.0, |p| p.0);
    let mut chart = Chart::new("Response Data", "Time, s", "Angular velocity Omega, rad/s")
        .with_subtitle(format!("{}; response data as the printed code computes them", runs.conditions))
        .with_x_range(0.0, t_end);
    if let Some(steady) = response.steady_yaw_rate_radps {
        steady_marks(&mut chart, response, steady, t_end);
        if let (Some(peak_t), Some(ratio)) = (response.peak_time_yaw_rate_s, response.peak_to_steady_yaw_rate) {
            peak_marks(&mut chart, &points, peak_t, ratio, steady);
        }
    }
    chart.curves.push(Curve::line("Angular velocity Omega", points, 0));
    chart
}

/// Figure 4.2's steady value, 90 % of it and the rise time.
fn steady_marks(chart: &mut Chart, r: &ResponseData, steady: f64, t_end: f64) {
    let rise_level = 0.9 * steady;
    chart.curves.push(Curve::guide(vec![(0.0, steady), (t_end, steady)]));
    chart.curves.push(Curve::guide(vec![(0.0, rise_level), (t_end, rise_level)]).dashed());
    chart.notes.push(Note::new((0.62 * t_end, steady), "Steady-state value", HPos::Left, VPos::Bottom));
    chart.notes.push(Note::new((0.62 * t_end, rise_level), "90% of steady state response", HPos::Left, VPos::Top));
    if let Some(rise) = r.rise_time_yaw_rate_s {
        chart.curves.push(Curve::guide(vec![(rise, 0.0), (rise, rise_level)]).dashed());
        let text = format!("Rise time {rise:.3} s");
        chart.notes.push(Note::new((rise, 0.25 * steady), text, HPos::Left, VPos::Center));
    }
}

/// Figure 4.2's peak response time and overshoot: a bar from the steady value up to the peak,
/// labelled just right of where the decaying response falls back below the bar's middle.
fn peak_marks(chart: &mut Chart, points: &[(f64, f64)], peak_t: f64, ratio: f64, steady: f64) {
    let peak = ratio * steady;
    let mid = 0.5 * (peak + steady);
    chart.curves.push(Curve::guide(vec![(peak_t, 0.0), (peak_t, peak)]).dashed());
    chart.curves.push(Curve::guide(vec![(peak_t, steady), (peak_t, peak)]).with_color(PALETTE[1], 3));
    let text = format!("Peak response time {peak_t:.3} s");
    chart.notes.push(Note::new((peak_t, peak), text, HPos::Left, VPos::Bottom));
    let below = |&&(t, y): &&(f64, f64)| t > peak_t && (y - mid) * (peak - steady).signum() < 0.0;
    let label_t = points.iter().find(below).map_or(peak_t, |p| p.0);
    chart.curves.push(Curve::guide(vec![(peak_t, mid), (label_t, mid)]));
    let overshoot = format!("Overshoot {:.1} %", 100.0 * (ratio - 1.0));
    chart.notes.push(Note::new((label_t, mid), overshoot, HPos::Left, VPos::Center));
}
