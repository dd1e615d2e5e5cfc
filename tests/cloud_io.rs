//! Cloud files: every format round-trips, the real compressed PCD decodes to a pinhole
//! camera's points, a synthetic depth PNG of a plane gives the plane's normal, and bad
//! files are refused with the file and the line or byte named.

use std::path::{Path, PathBuf};
use std::process::Command;

use normal_rtl::cloud::{CloudOptions, PointNormal, PointStatus, estimate_normals};
use normal_rtl::io::cloud::{
    Cloud, PcdData, PlyEncoding, ReadOptions, Viewpoint, WriteOptions, read_cloud, write_cloud,
};
use normal_rtl::io::depth_png::{Intrinsics, encode_depth_png};
use normal_rtl::io::{InputError, Location};
use normal_rtl::reference::angle_deg;
use normal_rtl::unit::{Config, Hardware, SigmaMode, Status};

const CAPTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/capture0001.pcd");

/// A fresh directory under the target directory for one test's files.
fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("cloud_io_{name}"));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Awkward values: negative zero, subnormals, extremes, NaN, digits that need all nine
/// significant places.
const VALUES: [f32; 10] = [
    -0.0,
    1e-45,
    -1.1754942e-38,
    3.4028235e38,
    0.1,
    -2.7182817,
    16777217.0,
    1.0000001,
    f32::NAN,
    123.456_79,
];

/// A 4 x 3 organized cloud with normals, NaN points and every status word.
fn sample() -> (Cloud, Vec<PointNormal>) {
    let n = 12;
    let v = |i: usize| VALUES[i % VALUES.len()];
    let points: Vec<[f32; 3]> = (0..n).map(|i| [v(i), v(i + 3), v(i + 7)]).collect();
    let mut cloud = Cloud::organized(points, 4).unwrap();
    cloud.viewpoint = Some(Viewpoint {
        translation: [0.5, -1.25, 3.0],
        rotation: [1.0, 0.0, 0.0, 0.0],
    });
    let statuses: Vec<PointStatus> = PointStatus::all().collect();
    let normals = (0..n)
        .map(|i| PointNormal {
            normal: [v(i + 1), v(i + 2), v(i + 5)],
            curvature: v(i + 4),
            status: statuses[i % statuses.len()],
            ..PointNormal::skipped(PointStatus::Border)
        })
        .collect();
    (cloud, normals)
}

fn same_bits(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

fn assert_same(what: &str, a: &[f32], b: &[f32]) {
    assert_eq!(a.len(), b.len(), "{what}");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            same_bits(*x, *y),
            "{what}[{i}]: wrote {x:e} ({:#010x}), read {y:e} ({:#010x})",
            x.to_bits(),
            y.to_bits()
        );
    }
}

fn check_round_trip(path: &Path, opts: &WriteOptions, keeps_grid: bool) {
    let (cloud, normals) = sample();
    write_cloud(path, &cloud, &normals, opts).unwrap();
    let back = read_cloud(path, &ReadOptions::default()).unwrap();
    let name = path.display().to_string();
    assert_same(
        &format!("{name} points"),
        cloud.points.as_flattened(),
        back.points.as_flattened(),
    );
    let want_n: Vec<[f32; 3]> = normals.iter().map(|n| n.normal).collect();
    assert_same(
        &format!("{name} normals"),
        want_n.as_flattened(),
        back.normals
            .as_ref()
            .expect("normals read back")
            .as_flattened(),
    );
    let want_c: Vec<f32> = normals.iter().map(|n| n.curvature).collect();
    assert_same(
        &format!("{name} curvature"),
        &want_c,
        back.curvature.as_ref().expect("curvature read back"),
    );
    if keeps_grid {
        assert_eq!(
            (back.width, back.height, back.organized),
            (4, 3, true),
            "{name}"
        );
    }
}

#[test]
fn every_format_round_trips_bit_for_bit() {
    let d = scratch("round_trip");
    for (file, pcd) in [
        ("a.pcd", PcdData::Ascii),
        ("b.pcd", PcdData::Binary),
        ("c.pcd", PcdData::BinaryCompressed),
    ] {
        let o = WriteOptions {
            pcd,
            ..WriteOptions::default()
        };
        check_round_trip(&d.join(file), &o, true);
        let back = read_cloud(&d.join(file), &ReadOptions::default()).unwrap();
        assert_eq!(back.viewpoint.unwrap().translation, [0.5, -1.25, 3.0]);
    }
    for (file, ply) in [
        ("a.ply", PlyEncoding::Ascii),
        ("b.ply", PlyEncoding::BinaryLittleEndian),
    ] {
        let o = WriteOptions {
            ply,
            ..WriteOptions::default()
        };
        check_round_trip(&d.join(file), &o, true);
    }
    let csv = d.join("a.csv");
    check_round_trip(&csv, &WriteOptions::default(), false);
    // CSV has no grid but keeps the status words, in input order.
    let (_, normals) = sample();
    let back = read_cloud(&csv, &ReadOptions::default()).unwrap();
    let want: Vec<PointStatus> = normals.iter().map(|n| n.status).collect();
    assert_eq!(back.status.unwrap(), want);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(
        text.lines().next().unwrap(),
        "x,y,z,normal_x,normal_y,normal_z,curvature,status"
    );
    assert_eq!(text.lines().count(), 13);
    let grid = read_cloud(
        &csv,
        &ReadOptions {
            width: Some(4),
            ..ReadOptions::default()
        },
    )
    .unwrap();
    assert_eq!((grid.width, grid.height, grid.organized), (4, 3, true));
    // Nothing but the outputs is left in the directory (no temporary files).
    let mut names: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    assert_eq!(
        names,
        ["a.csv", "a.pcd", "a.ply", "b.pcd", "b.ply", "c.pcd"]
    );
}

#[test]
fn compressed_capture_decodes_to_pinhole_points() {
    // data/README.md: capture0001.pcd is organized 640 x 480, binary_compressed,
    // and its points fit fx = fy = 525, cx = 319.5, cy = 239.5. Column-major LZF data
    // decoded in the wrong order would not.
    let head = std::fs::read(CAPTURE).unwrap();
    assert!(
        String::from_utf8_lossy(&head[..400]).contains("DATA binary_compressed"),
        "the file is compressed"
    );
    let c = read_cloud(Path::new(CAPTURE), &ReadOptions::default()).unwrap();
    assert_eq!((c.width, c.height, c.organized), (640, 480, true));
    assert_eq!(c.points.len(), 307_200);
    assert_eq!(c.viewpoint.unwrap().translation, [0.0; 3]);
    let mut finite = 0;
    let mut worst = 0.0f64;
    for (i, p) in c.points.iter().enumerate() {
        if p.iter().any(|v| v.is_nan()) {
            assert!(p.iter().all(|v| v.is_nan()), "point {i} is partly NaN");
            continue;
        }
        finite += 1;
        let (u, v) = ((i % 640) as f64, (i / 640) as f64);
        let z = p[2] as f64;
        let pu = p[0] as f64 / z * 525.0 + 319.5;
        let pv = p[1] as f64 / z * 525.0 + 239.5;
        worst = worst.max((pu - u).abs()).max((pv - v).abs());
        assert!((0.3..10.0).contains(&z), "point {i} at depth {z}");
    }
    assert!(worst < 0.01, "a point is {worst} px off its pixel");
    assert!(
        finite > 200_000 && finite < 307_200,
        "{finite} finite points"
    );
    // The same points through a compressed file of ours.
    let d = scratch("capture");
    let out = d.join("again.pcd");
    let none = vec![PointNormal::skipped(PointStatus::Border); c.points.len()];
    let o = WriteOptions {
        pcd: PcdData::BinaryCompressed,
        ..WriteOptions::default()
    };
    write_cloud(&out, &c, &none, &o).unwrap();
    let back = read_cloud(&out, &ReadOptions::default()).unwrap();
    assert_same(
        "capture",
        c.points.as_flattened(),
        back.points.as_flattened(),
    );
}

/// The unit in the data-following shift mode (sigma = -0.017 * trace).
fn trace_hardware() -> Hardware {
    let mut cfg = Config::default();
    cfg.params.sigma_mode = SigmaMode::Trace;
    cfg.params.sigma = -0.017;
    Hardware::new(&cfg).unwrap()
}

#[test]
fn depth_png_of_a_tilted_plane_gives_its_normal() {
    // The plane n . X = 0.4 m in the camera frame, seen by a 64 x 48 pinhole camera with
    // depth in units of 10 micrometres.
    let (w, h) = (64usize, 48usize);
    let (fx, fy, cx, cy, scale) = (60.0, 55.0, 31.5, 23.5, 1e-5);
    let plane = {
        let n = [0.3f64, -0.2, -1.0];
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        n.map(|v| v / l)
    };
    let c = -0.4;
    let mut depth = vec![0u16; w * h];
    for v in 0..h {
        for u in 0..w {
            let ray = [(u as f64 - cx) / fx, (v as f64 - cy) / fy, 1.0];
            let z = c / (plane[0] * ray[0] + plane[1] * ray[1] + plane[2] * ray[2]);
            depth[v * w + u] = (z / scale).round() as u16;
        }
    }
    // A hole: no measurement at (10, 10).
    depth[10 * w + 10] = 0;
    let d = scratch("depth");
    let file = d.join("plane.png");
    std::fs::write(&file, encode_depth_png(w as u32, h as u32, &depth).unwrap()).unwrap();
    let opts = ReadOptions {
        camera: Intrinsics {
            fx: Some(fx),
            fy: Some(fy),
            cx: Some(cx),
            cy: Some(cy),
            depth_scale: Some(scale),
        },
        ..ReadOptions::default()
    };
    let cloud = read_cloud(&file, &opts).unwrap();
    assert_eq!((cloud.width, cloud.height, cloud.organized), (w, h, true));
    assert!(cloud.points[10 * w + 10][2].is_nan());
    // Each point lies on the plane to within the depth quantum.
    for p in cloud.points.iter().filter(|p| p[2].is_finite()) {
        let off: f64 = (0..3).map(|t| plane[t] * p[t] as f64).sum::<f64>() - c;
        assert!(off.abs() < 2.0 * scale, "{p:?} is {off} m off the plane");
    }
    let r = estimate_normals(&trace_hardware(), &cloud, &CloudOptions::default(), &|_| {}).unwrap();
    let mut ok = 0;
    let mut worst = 0.0f64;
    for (i, p) in r.iter().enumerate() {
        let (u, v) = (i % w, i / w);
        let border = u == 0 || v == 0 || u == w - 1 || v == h - 1;
        let near_hole = u.abs_diff(10) <= 1 && v.abs_diff(10) <= 1;
        match p.status {
            PointStatus::Unit(Status::Ok) => {
                ok += 1;
                let a = angle_deg(p.normal.map(f64::from), plane);
                worst = worst.max(a);
            }
            PointStatus::Border => assert!(border),
            PointStatus::InvalidPoint => assert_eq!((u, v), (10, 10)),
            PointStatus::InvalidNeighbourhood => assert!(near_hole),
            s => panic!("point ({u}, {v}): {s}"),
        }
    }
    eprintln!("depth plane: worst normal {worst:.4} degrees off");
    assert!(worst < 0.2, "{worst} degrees off the plane");
    assert_eq!(ok, (w - 2) * (h - 2) - 9);
}

fn read_err(name: &str, bytes: &[u8]) -> InputError {
    let d = scratch(&format!("bad_{}", name.replace('.', "_")));
    let f = d.join(name);
    std::fs::write(&f, bytes).unwrap();
    let e = read_cloud(&f, &ReadOptions::default()).unwrap_err();
    assert_eq!(e.path, f);
    assert!(e.to_string().starts_with(&f.display().to_string()), "{e}");
    e
}

#[test]
fn bad_files_name_the_file_and_the_place() {
    let capture = std::fs::read(CAPTURE).unwrap();
    // Truncated compressed data: the error points at the end of the file.
    let cut = &capture[..capture.len() / 2];
    let e = read_err("cut.pcd", cut);
    assert_eq!(e.at, Location::Byte(cut.len() as u64), "{e}");
    assert!(e.message.contains("truncated"), "{e}");
    // A header line damaged: its line.
    let text = String::from_utf8_lossy(&capture[..300]).to_string();
    let header_end = text.find("DATA binary_compressed\n").unwrap() + 23;
    let mut bad = text[..header_end]
        .replace("SIZE 4 4 4", "SIZE 4 4 3")
        .into_bytes();
    bad.extend_from_slice(&capture[header_end..]);
    let e = read_err("size.pcd", &bad);
    assert_eq!(e.at, Location::Line(4), "{e}");
    // Corrupt LZF: the first byte of the compressed block.
    let mut bad = capture.clone();
    for b in &mut bad[header_end + 8..header_end + 200] {
        *b = 0xff;
    }
    let e = read_err("lzf.pcd", &bad);
    assert_eq!(e.at, Location::Byte(header_end as u64 + 8), "{e}");
    // A truncated binary PLY and an ascii one with a bad value.
    let (cloud, normals) = sample();
    let d = scratch("bad_written");
    let ply = d.join("b.ply");
    write_cloud(&ply, &cloud, &normals, &WriteOptions::default()).unwrap();
    let bytes = std::fs::read(&ply).unwrap();
    let e = read_err("short.ply", &bytes[..bytes.len() - 5]);
    assert_eq!(e.at, Location::Byte(bytes.len() as u64 - 5), "{e}");
    let ply = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n\
               property float z\nend_header\n1 2 3\n4 five 6\n";
    assert_eq!(read_err("bad.ply", ply.as_bytes()).at, Location::Line(9));
    // CSV: the line.
    let e = read_err("bad.csv", b"x,y,z\n1,2,3\n4,5\n");
    assert_eq!(e.at, Location::Line(3), "{e}");
    // Depth PNG of the wrong kind.
    let rgb = {
        let img = normal_rtl::picture::render(2, 2, &[[0.0, 0.0, 1.0]; 4], [0.0, 0.0, 1.0]);
        img.encode_png().unwrap()
    };
    let e = read_err("rgb.png", &rgb);
    assert!(e.message.contains("16-bit greyscale"), "{e}");
    // A missing file and an unknown extension.
    let e = read_cloud(Path::new("/nonexistent/x.pcd"), &ReadOptions::default()).unwrap_err();
    assert_eq!(e.at, Location::File);
    let e = read_err("x.obj", b"v 1 2 3\n");
    assert!(e.message.contains("unknown point cloud format"), "{e}");
}

fn cli(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_normal-rtl"))
        .args(args)
        .output()
        .unwrap()
}

#[test]
fn cli_writes_nothing_for_bad_input() {
    let d = scratch("cli_bad");
    let bad = d.join("bad.csv");
    std::fs::write(&bad, "1 2 3\n4 5\n").unwrap();
    let out = d.join("out.csv");
    let png = d.join("out.png");
    let r = cli(&[
        "cloud",
        bad.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(err.contains(&format!("{}:2:", bad.display())), "{err}");
    // An unorganized cloud cannot be drawn: refused before anything runs.
    std::fs::write(&bad, "1 2 3\n4 5 6\n").unwrap();
    let r = cli(&[
        "cloud",
        bad.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--png",
        png.to_str().unwrap(),
    ]);
    assert_eq!(r.status.code(), Some(2));
    let names: Vec<_> = std::fs::read_dir(&d).unwrap().collect();
    assert_eq!(names.len(), 1, "only the input is there");
    // The maps are raster images: a picture named otherwise is refused first.
    let svg = d.join("maps.svg");
    let r = cli(&["cloud", "thesis:surface", "--png", svg.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("name a .png file"));
    assert!(!svg.exists());
}

#[test]
fn cli_runs_the_thesis_surface() {
    let d = scratch("cli_surface");
    let csv = d.join("surface.csv");
    let pcd = d.join("surface.pcd");
    let png = d.join("surface.png");
    let r = cli(&[
        "cloud",
        "thesis:surface",
        "--out",
        csv.to_str().unwrap(),
        "--png",
        png.to_str().unwrap(),
        "--json-summary",
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let j: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    // Thesis 3.4: 25 x 25 points; 3.3: only points with 8 neighbours get a normal, so the
    // 96 points of the outer ring are border points and the 23 x 23 inner ones are run.
    assert_eq!(j["points"], 625);
    assert_eq!(j["status"]["border"], 96);
    assert_eq!(j["processed"], 529);
    let cycles = &j["cycles"];
    assert!(cycles["min"].as_u64() <= cycles["median"].as_u64());
    assert!(cycles["median"].as_u64() <= cycles["max"].as_u64());
    let total = cycles["total"].as_u64().unwrap() as f64;
    assert!((cycles["seconds_at_200mhz"].as_f64().unwrap() - total * 5e-9).abs() < 1e-12);
    // One row per point, row-major, the thesis's coordinates.
    let back = read_cloud(&csv, &ReadOptions::default()).unwrap();
    assert_eq!(back.points, normal_rtl::thesis::surface());
    let status = back.status.unwrap();
    // The four neighbourhoods of thesis 5.2 are centred at (1, 1), (20, 12), (18, 1),
    // (18, 20) and each gives a normal.
    for (i, j) in [(1, 1), (20, 12), (18, 1), (18, 20)] {
        assert_eq!(
            status[i * 25 + j],
            PointStatus::Unit(Status::Ok),
            "({i}, {j})"
        );
    }
    assert!(std::fs::read(&png).unwrap().starts_with(b"\x89PNG"));
    // The same run to PCD gives the same normals.
    let r = cli(&["cloud", "--thesis-surface", "--out", pcd.to_str().unwrap()]);
    assert!(r.status.success());
    let p = read_cloud(&pcd, &ReadOptions::default()).unwrap();
    assert_eq!((p.width, p.height), (25, 25));
    assert_same(
        "pcd vs csv",
        p.normals.unwrap().as_flattened(),
        back.normals.unwrap().as_flattened(),
    );
}
