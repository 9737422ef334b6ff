//! The variable steering ratio of §6.4: a table of the overall ratio i(δ_sw) = δ_sw/δ over the
//! steering-wheel angle δ_sw, read from a CSV file (`steering_wheel_deg, ratio`), and the
//! road-wheel angle it gives, δ = δ_sw/i(δ_sw), in any [`Real`].

use crate::lanes::Real;
use latdyn_core::{Error, Result};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};

/// A steering-ratio table: the overall ratio at steering-wheel angles from 0° (the on-centre
/// ratio, which `steering_ratio` equals), linear between rows, the last row's ratio beyond it,
/// the same for either direction of turn.
#[derive(Clone, Debug, PartialEq)]
pub struct SteeringRatioTable {
    /// The file (absolute once loaded), for the canonical study.
    pub path: PathBuf,
    /// δ_sw of each row, deg: from 0, strictly increasing.
    pub steering_wheel_deg: Vec<f64>,
    /// i at each row, > 0.
    pub ratio: Vec<f64>,
    /// (i_{j+1} − i_j)/(δ_sw,{j+1} − δ_sw,j) of each segment, per deg (0 exactly for equal ratios).
    slope: Vec<f64>,
}

/// The CSV's header, one column per key.
const COLUMNS: [&str; 2] = ["steering_wheel_deg", "ratio"];

impl SteeringRatioTable {
    /// Reads `path` once per process: a study's runs share one copy (`&'static`, so a run's
    /// parameters stay `Copy`).
    pub fn load(path: &Path) -> Result<&'static SteeringRatioTable> {
        static CACHE: OnceLock<Mutex<HashMap<PathBuf, &'static SteeringRatioTable>>> = OnceLock::new();
        let absolute = std::path::absolute(path).map_err(|e| Error::io(path, e))?;
        let mut cache = CACHE.get_or_init(Default::default).lock().unwrap_or_else(|p| p.into_inner());
        if let Some(t) = cache.get(&absolute) {
            return Ok(t);
        }
        let text = std::fs::read_to_string(&absolute).map_err(|e| Error::Spec {
            file: path.to_path_buf(),
            line: None,
            column: None,
            key: "steering_ratio_table".into(),
            message: format!("cannot read the steering-ratio table: {e}"),
        })?;
        let table = SteeringRatioTable { path: absolute.clone(), ..SteeringRatioTable::parse(path, &text)? };
        let table: &'static SteeringRatioTable = Box::leak(Box::new(table));
        cache.insert(absolute, table);
        Ok(table)
    }

    /// Parses the CSV text of `path`: a header `steering_wheel_deg, ratio`, then rows; refused
    /// with the file, the line and the column's key where a row is not a table.
    pub fn parse(path: &Path, text: &str) -> Result<SteeringRatioTable> {
        let fail = |line: usize, key: &str, message: String| Error::Spec {
            file: path.to_path_buf(),
            line: Some(line as u64),
            column: None,
            key: key.to_string(),
            message,
        };
        let mut rows = text.lines().enumerate().filter(|(_, l)| !l.trim().is_empty() && !l.trim().starts_with('#'));
        let Some((at, header)) = rows.next() else {
            return Err(fail(
                1,
                "steering_ratio_table",
                format!("empty: expected the header `{}`", COLUMNS.join(", ")),
            ));
        };
        let names: Vec<&str> = header.split(',').map(str::trim).collect();
        if names != COLUMNS {
            return Err(fail(
                at + 1,
                "steering_ratio_table",
                format!("expected the header `{}`, found `{header}`", COLUMNS.join(", ")),
            ));
        }
        let (mut sw, mut ratio) = (Vec::new(), Vec::new());
        for (i, line) in rows {
            let line_no = i + 1;
            let cells: Vec<&str> = line.split(',').map(str::trim).collect();
            if cells.len() != 2 {
                return Err(fail(
                    line_no,
                    "steering_ratio_table",
                    format!("expected two values `steering_wheel_deg, ratio`, found `{line}`"),
                ));
            }
            let mut values = [0.0; 2];
            for (k, key) in COLUMNS.iter().enumerate() {
                values[k] = match cells[k].parse::<f64>() {
                    Ok(v) if v.is_finite() => v,
                    _ => return Err(fail(line_no, key, format!("`{}` is not a finite number", cells[k]))),
                };
            }
            let [x, r] = values;
            if sw.is_empty() && x != 0.0 {
                return Err(fail(
                    line_no,
                    COLUMNS[0],
                    format!("the first row is the on-centre ratio, at 0 deg (found {x})"),
                ));
            }
            if let Some(&before) = sw.last() {
                if x <= before {
                    return Err(fail(line_no, COLUMNS[0], format!("{x} does not increase (previous row {before})")));
                }
            }
            if r <= 0.0 {
                return Err(fail(line_no, COLUMNS[1], format!("{r} must be > 0")));
            }
            // δ = δ_sw/i is monotone on each segment, so it increases where it does from row to row
            if let (Some(&x0), Some(&r0)) = (sw.last(), ratio.last()) {
                if x0 > 0.0 && x / r <= x0 / r0 {
                    return Err(fail(
                        line_no,
                        COLUMNS[1],
                        format!("the road-wheel angle steering_wheel_deg/ratio must increase with the steering-wheel angle: {x}/{r} is not above {x0}/{r0}"),
                    ));
                }
            }
            sw.push(x);
            ratio.push(r);
        }
        if sw.len() < 2 {
            return Err(fail(at + 1, "steering_ratio_table", "needs at least two rows (0 deg and one more)".into()));
        }
        let slope = (0..sw.len() - 1).map(|j| (ratio[j + 1] - ratio[j]) / (sw[j + 1] - sw[j])).collect();
        Ok(SteeringRatioTable { path: path.to_path_buf(), steering_wheel_deg: sw, ratio, slope })
    }

    /// The on-centre ratio i(0).
    pub fn on_centre(&self) -> f64 {
        self.ratio[0]
    }

    /// The file's name, for messages and labels.
    pub fn label(&self) -> String {
        self.path.file_name().map_or_else(|| self.path.display().to_string(), |n| n.to_string_lossy().into_owned())
    }

    /// i at steering-wheel angle |`steering_wheel_deg`|: linear between rows, the last row's beyond.
    #[inline(always)]
    pub fn ratio_at<R: Real>(&self, steering_wheel_deg: R) -> R {
        let x = steering_wheel_deg.abs();
        let n = self.ratio.len();
        let mut out = R::splat(self.ratio[n - 1]);
        // from the last segment down, so each lane keeps the first segment whose end lies above it
        for j in (0..n - 1).rev() {
            let on_segment =
                R::splat(self.ratio[j]) + R::splat(self.slope[j]) * (x - R::splat(self.steering_wheel_deg[j]));
            out = R::select(x.lt(R::splat(self.steering_wheel_deg[j + 1])), on_segment, out);
        }
        out
    }

    /// The road-wheel angle of a commanded one, rad: the command `commanded` (rad) is a
    /// steering-wheel angle δ_sw = i0·commanded at the on-centre ratio `on_centre` = i0, turned
    /// into δ = δ_sw/i(δ_sw) = commanded·(i0/i(δ_sw)), which is `commanded` to the bit where i = i0.
    #[inline(always)]
    pub(crate) fn road_wheel<R: Real>(&self, commanded: R, on_centre: R) -> R {
        let sw_deg = commanded * on_centre * R::splat(180.0 / std::f64::consts::PI);
        commanded * (on_centre / self.ratio_at(sw_deg))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<SteeringRatioTable> {
        SteeringRatioTable::parse(Path::new("ratio.csv"), text)
    }

    #[test]
    fn the_ratio_is_linear_between_rows_symmetric_and_held_beyond_the_last() {
        let t = parse("steering_wheel_deg, ratio\n0, 16\n90, 18\n360, 12\n").unwrap();
        assert_eq!(t.ratio_at(0.0), 16.0);
        assert_eq!(t.ratio_at(45.0), 17.0);
        assert_eq!(t.ratio_at(-45.0), 17.0);
        assert_eq!(t.ratio_at(90.0), 18.0);
        assert!((t.ratio_at(225.0) - 15.0).abs() < 1e-14);
        assert_eq!(t.ratio_at(720.0), 12.0);
        // δ = δ_sw/i: 90° of steering wheel at i = 18 is 5° of road wheel
        let commanded = (90.0f64 / 16.0).to_radians();
        assert!((t.road_wheel(commanded, 16.0).to_degrees() - 5.0).abs() < 1e-13);
    }

    #[test]
    fn a_constant_table_leaves_the_commanded_angle_to_the_bit() {
        let t = parse("steering_wheel_deg,ratio\n0,15.3\n100,15.3\n").unwrap();
        for d in [1e-9, 0.0035, -0.02, 0.3, 1.2] {
            assert_eq!(t.road_wheel(d, 15.3).to_bits(), f64::to_bits(d));
        }
    }

    #[test]
    fn bad_tables_are_refused_with_their_line_and_key() {
        let cases = [
            ("sw, ratio\n0, 16\n", 1, "steering_ratio_table", "header"),
            ("steering_wheel_deg, ratio\n0, 16\n", 1, "steering_ratio_table", "two rows"),
            ("steering_wheel_deg, ratio\n5, 16\n90, 17\n", 2, "steering_wheel_deg", "0 deg"),
            ("steering_wheel_deg, ratio\n0, 16\n90, x\n", 3, "ratio", "finite"),
            ("steering_wheel_deg, ratio\n0, 16\nNaN, 17\n", 3, "steering_wheel_deg", "finite"),
            ("steering_wheel_deg, ratio\n0, 16\n90, 17\n90, 18\n", 4, "steering_wheel_deg", "increase"),
            ("steering_wheel_deg, ratio\n0, 16\n90, -1\n", 3, "ratio", "> 0"),
            ("steering_wheel_deg, ratio\n0, 16\n10, 16\n20, 40\n", 4, "ratio", "must increase"),
            ("steering_wheel_deg, ratio\n0, 16, 3\n", 2, "steering_ratio_table", "two values"),
        ];
        for (text, line, key, says) in cases {
            match parse(text) {
                Err(Error::Spec { line: l, key: k, message, .. }) => {
                    assert_eq!((l, k.as_str()), (Some(line), key), "{text:?}: {message}");
                    assert!(message.contains(says), "{text:?}: {message}");
                }
                other => panic!("{text:?} was not refused: {other:?}"),
            }
        }
    }
}
