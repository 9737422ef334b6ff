//! `latdyn tire FILE`: a Magic Formula property file's pure lateral force, printed and plotted,
//! or exact values as JSON in the file's own (ISO-W) convention.

use clap::Args;
use latdyn_core::{Error, Result};
use latdyn_model::{TireFile, TireScaling};
use latdyn_report::{write_chart, Chart, Curve};
use std::path::PathBuf;

#[derive(Debug, Args)]
pub struct TireArgs {
    /// The property file (.tir: PAC2002/MF 5.2, MF 6.1, MF 6.2).
    pub file: PathBuf,
    /// Wheel loads, N, comma-separated (default: 0.25, 0.5, 1, 1.5 and 2 × FNOMIN).
    #[arg(long, value_name = "N,...", value_delimiter = ',')]
    pub load: Vec<f64>,
    /// Slip angles α, degrees, comma-separated (the JSON's points; default −30 to 30 by 1).
    #[arg(long = "slip-deg", value_name = "A,...", value_delimiter = ',', allow_hyphen_values = true)]
    pub slip_deg: Vec<f64>,
    /// Inflation pressure, Pa (default: the file's NOMPRES; MF 6.x only).
    #[arg(long, value_name = "PA", default_value_t = 0.0)]
    pub pressure: f64,
    /// Print the values as one JSON object (ISO-W: Fy, Kyα with the file's signs) instead of plotting.
    #[arg(long)]
    pub json: bool,
    /// Folder for the plots (`<file stem>-fy`, `-kya`, `-mu`, each .png and .svg).
    #[arg(long, value_name = "DIR", default_value = ".")]
    pub out: PathBuf,
}

pub(super) fn run(args: TireArgs) -> Result<()> {
    let tire = TireFile::load(&args.file)?;
    let c = tire.coefficients;
    let fnomin = c.fnomin;
    let bad = |what: &str, v: f64| Error::Usage(format!("--{what} {v}: expected a finite value"));
    if let Some(&v) = args.load.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
        return Err(bad("load", v));
    }
    if let Some(&v) = args.slip_deg.iter().find(|v| !(v.is_finite() && v.abs() < 90.0)) {
        return Err(Error::Usage(format!("--slip-deg {v}: expected an angle strictly between -90 and 90")));
    }
    if !(args.pressure.is_finite() && args.pressure >= 0.0) {
        return Err(bad("pressure", args.pressure));
    }
    let loads =
        if args.load.is_empty() { [0.25, 0.5, 1.0, 1.5, 2.0].map(|k| k * fnomin).to_vec() } else { args.load.clone() };
    let slips: Vec<f64> =
        if args.slip_deg.is_empty() { (-30..=30).map(f64::from).collect() } else { args.slip_deg.clone() };
    let s = TireScaling::ONE;
    let p = args.pressure;
    let fy = |deg: f64, fz: f64| tire.lateral_force(&s, p, deg.to_radians().tan(), fz);
    if args.json {
        let points: Vec<serde_json::Value> = loads
            .iter()
            .flat_map(|&fz| {
                slips.iter().map(move |&a| {
                    serde_json::json!({"load_n": fz, "slip_deg": a, "alpha_star": a.to_radians().tan(), "fy_n": fy(a, fz)})
                })
            })
            .collect();
        let by_load: Vec<serde_json::Value> = loads
            .iter()
            .map(|&fz| {
                serde_json::json!({
                    "load_n": fz,
                    "cornering_stiffness_n_per_rad": tire.cornering_stiffness(&s, p, fz),
                    "friction": tire.friction(&s, p, fz),
                })
            })
            .collect();
        let doc = serde_json::json!({
            "file": tire.path.display().to_string(),
            "version": tire.version.to_string(),
            "side": format!("{:?}", tire.side).to_lowercase(),
            "fnomin_n": fnomin,
            "nompres_pa": c.nompres,
            "pressure_pa": p,
            "convention": "ISO-W: alpha_star = tan(slip angle); Fy and Kya with the file's signs",
            "points": points,
            "loads": by_load,
        });
        println!("{}", serde_json::to_string_pretty(&doc).expect("JSON of numbers"));
        return Ok(());
    }
    std::fs::create_dir_all(&args.out).map_err(|e| Error::io(&args.out, e))?;
    let stem = args.out.join(args.file.file_stem().map_or_else(|| "tire".into(), |s| s.to_string_lossy().into_owned()));
    let name = tire.label();
    let fine: Vec<f64> = (-300..=300).map(|i| f64::from(i) * 0.1).collect();
    let curves = loads
        .iter()
        .enumerate()
        .map(|(i, &fz)| Curve::line(&format!("Fz = {fz:.0} N"), fine.iter().map(|&a| (a, fy(a, fz))).collect(), i));
    let chart = Chart::new(&format!("{name}: lateral force Fy0 (ISO-W)"), "slip angle α (deg)", "Fy (N)")
        .with_subtitle(format!("{}, zero camber, side {:?}", tire.version, tire.side))
        .with_curves(curves);
    write_chart(&stem.with_file_name(format!("{}-fy", stem_name(&stem))), &chart)?;
    let fz_axis: Vec<f64> = (1..=100).map(|i| f64::from(i) * 0.025 * fnomin).collect();
    let kya = Chart::new(&format!("{name}: cornering stiffness |Kyα|(Fz)"), "Fz (N)", "|Kyα| (N/rad)").with_curves([
        Curve::line("|Kyα|", fz_axis.iter().map(|&fz| (fz, tire.cornering_stiffness(&s, p, fz).abs())).collect(), 0),
    ]);
    write_chart(&stem.with_file_name(format!("{}-kya", stem_name(&stem))), &kya)?;
    let mu = Chart::new(&format!("{name}: lateral friction µy(Fz)"), "Fz (N)", "µy").with_curves([Curve::line(
        "µy",
        fz_axis.iter().map(|&fz| (fz, tire.friction(&s, p, fz))).collect(),
        0,
    )]);
    write_chart(&stem.with_file_name(format!("{}-mu", stem_name(&stem))), &mu)?;
    println!("{name}: {} (TYRESIDE {:?}), FNOMIN {fnomin} N, NOMPRES {} Pa", tire.version, tire.side, c.nompres);
    println!("{:>10}  {:>14}  {:>8}  {:>12}", "Fz (N)", "Kyα (N/rad)", "µy", "Fy(5°) (N)");
    for &fz in &loads {
        println!(
            "{fz:>10.1}  {:>14.1}  {:>8.4}  {:>12.1}",
            tire.cornering_stiffness(&s, p, fz),
            tire.friction(&s, p, fz),
            fy(5.0, fz)
        );
    }
    println!("plots: {}-{{fy,kya,mu}}.{{png,svg}}", stem.display());
    Ok(())
}

fn stem_name(stem: &std::path::Path) -> String {
    stem.file_name().map_or_else(|| "tire".into(), |s| s.to_string_lossy().into_owned())
}
