//! Grouped bar charts with interval whiskers (sensitivity indices per factor), PNG and SVG,
//! drawn with the same font and size as the other figures.

use crate::figures::{plot_area, tick_label, titled, write_figure, DrawResult, Figure, FONT, PALETTE};
use latdyn_core::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// One bar: its height and, where known, its interval.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Bar {
    pub value: Option<f64>,
    pub interval: Option<(f64, f64)>,
}

/// Bars grouped by category (a factor), one series per index (S1, ST, …).
pub(crate) struct BarChart {
    pub title: String,
    pub subtitle: Option<String>,
    pub y_label: String,
    pub categories: Vec<String>,
    /// (series label, one bar per category).
    pub series: Vec<(String, Vec<Bar>)>,
}

impl BarChart {
    fn y_range(&self) -> (f64, f64) {
        let values = self.series.iter().flat_map(|(_, bars)| {
            bars.iter().flat_map(|b| b.value.into_iter().chain(b.interval.into_iter().flat_map(|(l, h)| [l, h])))
        });
        let (lo, hi) = values.filter(|v| v.is_finite()).fold((0.0f64, 0.0f64), |(l, h), v| (l.min(v), h.max(v)));
        let hi = if hi <= lo { lo + 1.0 } else { hi };
        let pad = 0.05 * (hi - lo);
        (lo - if lo < 0.0 { pad } else { 0.0 }, hi + pad)
    }
}

/// Writes `<stem>.png` and `<stem>.svg`.
pub(crate) fn write_bar_chart(stem: &Path, chart: &BarChart) -> Result<()> {
    write_figure(stem, chart)
}

impl Figure for BarChart {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> DrawResult
    where
        DB::ErrorType: 'static,
    {
        draw(root, self)
    }
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, chart: &BarChart) -> DrawResult
where
    DB::ErrorType: 'static,
{
    let n = chart.categories.len().max(1);
    let (y0, y1) = chart.y_range();
    let area = titled(root, &chart.title, chart.subtitle.as_deref())?;
    let mut ctx = plot_area(&area, -0.5..(n as f64 - 0.5), y0..y1)?;
    let labels = chart.categories.clone();
    let category = move |v: &f64| {
        let k = v.round();
        if (v - k).abs() < 1e-9 && k >= 0.0 {
            labels.get(k as usize).cloned().unwrap_or_default()
        } else {
            String::new()
        }
    };
    ctx.configure_mesh()
        .disable_x_mesh()
        .x_labels(n)
        .x_label_formatter(&category)
        .y_desc(&chart.y_label)
        .y_label_formatter(&|v| tick_label(*v))
        .label_style((FONT, 15))
        .axis_desc_style((FONT, 17))
        .bold_line_style(BLACK.mix(0.12))
        .light_line_style(TRANSPARENT)
        .draw()?;
    let groups = chart.series.len().max(1) as f64;
    let width = 0.8 / groups;
    for (s, (label, bars)) in chart.series.iter().enumerate() {
        let color = PALETTE[s % PALETTE.len()];
        let left = |k: usize| k as f64 - 0.4 + s as f64 * width;
        let rects = bars.iter().enumerate().filter_map(|(k, b)| {
            let v = b.value.filter(|v| v.is_finite())?;
            Some(Rectangle::new([(left(k) + 0.1 * width, 0.0), (left(k) + 0.9 * width, v)], color.mix(0.75).filled()))
        });
        ctx.draw_series(rects)?
            .label(label.as_str())
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 20, y + 5)], color.mix(0.75).filled()));
        let whiskers = bars.iter().enumerate().filter_map(|(k, b)| {
            let (lo, hi) = b.interval.filter(|(l, h)| l.is_finite() && h.is_finite())?;
            let mid = left(k) + 0.5 * width;
            Some(PathElement::new(vec![(mid, lo), (mid, hi)], BLACK.stroke_width(2)))
        });
        ctx.draw_series(whiskers)?;
    }
    ctx.draw_series(std::iter::once(PathElement::new(vec![(-0.5, 0.0), (n as f64 - 0.5, 0.0)], BLACK.mix(0.6))))?;
    ctx.configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .label_font((FONT, 15))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.3))
        .draw()?;
    Ok(())
}
