//! `normal-rtl cloud INPUT --out OUTPUT`: a normal for every point of a cloud.

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::ValueEnum;
use serde_json::json;

use super::CliError;
use super::options::{ModelKind, UnitArgs, parse_vec3};
use super::progress::Progress;
use normal_rtl::cloud::{CloudOptions, Model, Summary, estimate_normals};
use normal_rtl::io::cloud::{
    Cloud, CloudFormat, PcdData, PlyEncoding, ReadOptions, WriteOptions, read_cloud, write_cloud,
};
use normal_rtl::io::depth_png::Intrinsics;
use normal_rtl::unit::Hardware;

/// The INPUT that names the thesis's 25 x 25 surface instead of a file.
pub const THESIS_SURFACE: &str = "thesis:surface";

/// PCD data encodings on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum PcdDataArg {
    /// Text.
    Ascii,
    /// Little-endian records.
    Binary,
    /// LZF-compressed columns.
    BinaryCompressed,
}

/// PLY encodings on the command line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum PlyFormatArg {
    /// Text.
    Ascii,
    /// Little-endian binary.
    Binary,
}

/// The input of `cloud` and `stream`: a cloud file or the thesis's surface.
#[derive(clap::Args, Debug)]
pub struct Input {
    /// The cloud: a .pcd, .ply, .csv/.xyz/.txt or 16-bit depth .png file, or
    /// `thesis:surface` for the thesis's 25 x 25 surface (3.4).
    #[arg(required_unless_present = "thesis_surface")]
    pub input: Option<PathBuf>,
    /// Use the thesis's 25 x 25 surface (3.4) as the input.
    #[arg(long, conflicts_with = "input")]
    pub thesis_surface: bool,
    /// Columns of an organized cloud for CSV, XYZ and PLY input.
    #[arg(long)]
    pub width: Option<usize>,
    /// Depth PNG: focal length in pixels along u (default 525).
    #[arg(long)]
    pub fx: Option<f64>,
    /// Depth PNG: focal length in pixels along v (default 525).
    #[arg(long)]
    pub fy: Option<f64>,
    /// Depth PNG: principal point u (default (width - 1) / 2).
    #[arg(long, allow_negative_numbers = true)]
    pub cx: Option<f64>,
    /// Depth PNG: principal point v (default (height - 1) / 2).
    #[arg(long, allow_negative_numbers = true)]
    pub cy: Option<f64>,
    /// Depth PNG: metres per depth unit, z = d * scale (default 0.001).
    #[arg(long)]
    pub depth_scale: Option<f64>,
    /// Only the window of an organized cloud whose top-left point is (ROW, COL), HEIGHT
    /// rows by WIDTH columns.
    #[arg(long, value_name = "ROW,COL,HEIGHT,WIDTH", value_parser = parse_crop)]
    pub crop: Option<[usize; 4]>,
}

fn parse_crop(s: &str) -> Result<[usize; 4], String> {
    let v: Vec<usize> = s
        .split(',')
        .map(|x| x.trim().parse::<usize>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("{s:?}: four whole numbers ROW,COL,HEIGHT,WIDTH"))?;
    <[usize; 4]>::try_from(v).map_err(|_| format!("{s:?}: four numbers ROW,COL,HEIGHT,WIDTH"))
}

impl Input {
    /// The input's name and its cloud.
    pub fn read(&self) -> Result<(PathBuf, Cloud), CliError> {
        let input = self
            .input
            .clone()
            .unwrap_or_else(|| PathBuf::from(THESIS_SURFACE));
        let cloud = if self.thesis_surface || input.as_os_str() == THESIS_SURFACE {
            let mut c = Cloud::thesis_surface();
            if let Some(w) = self.width
                && w != c.width
            {
                return Err(CliError::input(format!(
                    "the thesis surface is {} wide, not --width {w}",
                    c.width
                )));
            }
            c.viewpoint = None;
            c
        } else {
            let opts = ReadOptions {
                width: self.width,
                camera: Intrinsics {
                    fx: self.fx,
                    fy: self.fy,
                    cx: self.cx,
                    cy: self.cy,
                    depth_scale: self.depth_scale,
                },
            };
            read_cloud(&input, &opts)?
        };
        let cloud = match self.crop {
            Some([r, c, h, w]) => cloud.crop(r, c, h, w).map_err(|e| {
                CliError::input(format!("{}: --crop {r},{c},{h},{w}: {e}", input.display()))
            })?,
            None => cloud,
        };
        Ok((input, cloud))
    }
}

/// Options of `cloud`.
#[derive(clap::Args, Debug)]
pub struct Args {
    #[command(flatten)]
    pub source: Input,
    /// Output file: .pcd or .ply (x y z normal_x normal_y normal_z curvature) or .csv (the
    /// same and a status word per point).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Which model runs the unit (bit-identical, same cycle counts).
    #[arg(long, value_enum, default_value = "untimed")]
    pub model: ModelKind,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Orient each normal towards the viewpoint, N . (vp - p) > 0 (thesis 5.4; the
    /// thesis's hardware does not).
    #[arg(long)]
    pub orient: bool,
    /// The viewpoint for --orient (default: the PCD file's VIEWPOINT, else 0,0,0).
    #[arg(long, value_name = "X,Y,Z", requires = "orient", value_parser = parse_vec3,
          allow_hyphen_values = true)]
    pub viewpoint: Option<[f64; 3]>,
    /// Skip the f64 reference comparison (and so the curvature column, left NaN): the
    /// unit's work alone.
    #[arg(long)]
    pub no_reference: bool,
    /// Write a normal map and a slope map side by side to this PNG (organized clouds; the
    /// maps are raster images, so the file must be a .png).
    #[arg(long, value_name = "FILE.png")]
    pub png: Option<PathBuf>,
    /// The vertical axis the slope map measures from (the thesis surface: z; a camera
    /// frame with y down: 0,-1,0).
    #[arg(long, value_name = "X,Y,Z", default_value = "0,0,1", value_parser = parse_vec3,
          allow_hyphen_values = true)]
    pub up: [f64; 3],
    /// Print the summary as one JSON object.
    #[arg(long)]
    pub json_summary: bool,
    /// Encoding of .pcd output.
    #[arg(long, value_enum, default_value = "binary")]
    pub pcd_data: PcdDataArg,
    /// Encoding of .ply output.
    #[arg(long, value_enum, default_value = "binary")]
    pub ply_format: PlyFormatArg,
    #[command(flatten)]
    pub unit: UnitArgs,
}

pub(super) fn check_output(path: &Path) -> Result<(), CliError> {
    let csv = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    match CloudFormat::of(path) {
        Some(CloudFormat::Pcd | CloudFormat::Ply) => Ok(()),
        Some(CloudFormat::Text) if csv => Ok(()),
        _ => Err(CliError::input(format!(
            "{}: the output must end in .pcd, .ply or .csv",
            path.display()
        ))),
    }
}

pub fn run(a: Args) -> Result<(), CliError> {
    if let Some(out) = &a.out {
        check_output(out)?;
    }
    if let Some(png) = &a.png
        && !png
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("png"))
    {
        return Err(CliError::input(format!(
            "--png {}: the normal and slope maps are raster images; name a .png file",
            png.display()
        )));
    }
    let (input, cloud) = a.source.read()?;
    if a.png.is_some() && cloud.is_empty() {
        return Err(CliError::input(format!(
            "{}: no points to draw",
            input.display()
        )));
    }
    if a.png.is_some() && !cloud.organized {
        return Err(CliError::input(format!(
            "{}: --png needs an organized cloud (this one has no grid; give --width for \
             CSV, XYZ or PLY input)",
            input.display()
        )));
    }
    if a.threads == Some(0) {
        return Err(CliError::input("--threads must be at least 1"));
    }
    let config = a.unit.config(None);
    let hw = Hardware::new(&config)?;
    let viewpoint = a.orient.then(|| {
        a.viewpoint
            .unwrap_or_else(|| cloud.viewpoint.map(|v| v.translation).unwrap_or([0.0; 3]))
    });
    let opts = CloudOptions {
        model: match a.model {
            ModelKind::Cycle => Model::Cycle,
            ModelKind::Untimed => Model::Untimed,
        },
        orient: viewpoint,
        no_reference: a.no_reference,
    };
    let pool = super::thread_pool(a.threads)?;
    let threads = pool.current_num_threads();
    let progress = Progress::new(cloud.len(), "points");
    let start = Instant::now();
    let results = pool.install(|| estimate_normals(&hw, &cloud, &opts, &|n| progress.inc(n)));
    progress.finish();
    let results = results.map_err(|e| CliError::run(e.to_string()))?;
    let wall = start.elapsed().as_secs_f64();
    if let Some(out) = &a.out {
        let w = WriteOptions {
            pcd: match a.pcd_data {
                PcdDataArg::Ascii => PcdData::Ascii,
                PcdDataArg::Binary => PcdData::Binary,
                PcdDataArg::BinaryCompressed => PcdData::BinaryCompressed,
            },
            ply: match a.ply_format {
                PlyFormatArg::Ascii => PlyEncoding::Ascii,
                PlyFormatArg::Binary => PlyEncoding::BinaryLittleEndian,
            },
        };
        write_cloud(out, &cloud, &results, &w).map_err(|e| CliError::run(e.to_string()))?;
    }
    if let Some(png) = &a.png {
        let normals: Vec<[f32; 3]> = results.iter().map(|r| r.normal).collect();
        normal_rtl::picture::write_png(png, cloud.width, cloud.height, &normals, a.up)
            .map_err(|e| CliError::run(e.to_string()))?;
    }
    let summary = Summary::of(&results);
    let model = match a.model {
        ModelKind::Cycle => "cycle",
        ModelKind::Untimed => "untimed",
    };
    if a.json_summary {
        let mut j = summary.to_json();
        j["input"] = json!(input.display().to_string());
        j["width"] = json!(cloud.width);
        j["height"] = json!(cloud.height);
        j["organized"] = json!(cloud.organized);
        j["model"] = json!(model);
        j["threads"] = json!(threads);
        j["wall_seconds"] = json!(wall);
        j["orient"] = json!(viewpoint);
        super::print_json(&j);
    } else {
        println!(
            "{}: {} x {}{}",
            input.display(),
            cloud.width,
            cloud.height,
            if cloud.organized {
                " (organized)"
            } else {
                " (unorganized)"
            }
        );
        println!("{}", super::configuration_line(hw.config()));
        println!("{summary}");
        println!(
            "wall time {wall:.3} s ({model} model, {threads} thread{})",
            if threads == 1 { "" } else { "s" }
        );
        for p in a.out.iter().chain(a.png.iter()) {
            println!("wrote {}", p.display());
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vectors() {
        assert_eq!(parse_vec3("0,-1, 2.5"), Ok([0.0, -1.0, 2.5]));
        assert!(parse_vec3("1,2").is_err());
        assert!(parse_vec3("1,2,x").is_err());
        assert!(parse_vec3("1,2,inf").is_err());
    }
}
