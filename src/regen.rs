//! Every committed generated file of the repository, by family, written and checked in one
//! place: `cargo xtask regen` rewrites them all and removes the files a family no longer
//! writes; the test `every_generated_file_is_current` fails, printing that command, when
//! any of them is stale.
//!
//! After a change to the design table (`src/unit/design.rs`), the compiler of the untimed
//! program or an emitter, run [`COMMAND`] once and then the tests. Each [`Family`] says
//! where its files live and which files there it owns, so that a file it stops writing is
//! removed rather than left behind. A new design's files join by a new entry in
//! [`families`].
//!
//! This module exists only with the `regen` feature (for the `xtask` workspace member) and
//! in the crate's own tests, because the kernel emitters do.

use std::collections::BTreeMap;
use std::io;
use std::path::{Path, PathBuf};

use crate::unit::{Config, Hardware, state_table_markdown};
use crate::vectors::GeneratedFile;

/// One generated file: its path relative to its family's directory, and its bytes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct File {
    /// Relative path, `/`-separated.
    pub path: String,
    /// Contents (text or, for a picture, binary).
    pub bytes: Vec<u8>,
}

impl From<GeneratedFile> for File {
    fn from(f: GeneratedFile) -> Self {
        Self {
            path: f.path,
            bytes: f.contents.into_bytes(),
        }
    }
}

fn text(path: &str, contents: String) -> File {
    File {
        path: path.into(),
        bytes: contents.into_bytes(),
    }
}

fn files(v: Vec<GeneratedFile>) -> Vec<File> {
    v.into_iter().map(File::from).collect()
}

/// The one command that regenerates every committed generated file.
pub const COMMAND: &str = "cargo xtask regen";

/// Which files under a family's directory the family owns: those it writes, and those it
/// removes when it no longer writes them.
#[derive(Clone, Debug)]
pub enum Owns {
    /// Every file under the directory except those under the listed subdirectories
    /// (which other families own).
    Tree {
        /// Subdirectories (relative to the family's directory) left to other families.
        except: Vec<String>,
    },
    /// The files written, and the files whose name starts with one of the prefixes and
    /// ends with the suffix, except the hand-written ones listed.
    Pattern {
        /// Path prefixes (relative to the family's directory).
        prefixes: Vec<&'static str>,
        /// The suffix every owned file has.
        suffix: &'static str,
        /// Files that match but are written by hand.
        hand_written: Vec<&'static str>,
    },
    /// Only the files written.
    Written,
}

/// One family of generated files.
#[derive(Clone, Debug)]
pub struct Family {
    /// What the files are, for messages.
    pub name: String,
    /// Their directory, relative to the repository's root (`""` for the root itself).
    pub dir: String,
    /// The files as the code writes them now (paths relative to `dir`).
    pub files: Vec<File>,
    /// Which files under `dir` the family owns.
    pub owns: Owns,
}

impl Family {
    fn owned(&self, rel: &str) -> bool {
        match &self.owns {
            Owns::Tree { except } => !except.iter().any(|d| rel.starts_with(&format!("{d}/"))),
            Owns::Pattern {
                prefixes,
                suffix,
                hand_written,
            } => {
                self.files.iter().any(|f| f.path == rel)
                    || (prefixes.iter().any(|p| rel.starts_with(p))
                        && rel.ends_with(suffix)
                        && !hand_written.contains(&rel))
            }
            Owns::Written => self.files.iter().any(|f| f.path == rel),
        }
    }

    /// The files under `root/dir` the family owns that it no longer writes.
    fn orphans(&self, root: &Path) -> Vec<String> {
        let dir = root.join(&self.dir);
        let mut out = Vec::new();
        if let Owns::Written = self.owns {
            return out;
        }
        for rel in files_under(&dir).into_keys() {
            if self.owned(&rel) && !self.files.iter().any(|f| f.path == rel) {
                out.push(rel);
            }
        }
        out
    }

    fn shown(&self, rel: &str) -> String {
        if self.dir.is_empty() {
            rel.to_string()
        } else {
            format!("{}/{rel}", self.dir.trim_end_matches('/'))
        }
    }
}

/// Every file under `dir` (recursively), by `/`-separated path relative to it; nothing
/// for a directory that does not exist.
fn files_under(dir: &Path) -> BTreeMap<String, PathBuf> {
    fn walk(base: &Path, dir: &Path, out: &mut BTreeMap<String, PathBuf>) {
        let Ok(entries) = std::fs::read_dir(dir) else {
            return;
        };
        for e in entries.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(base, &p, out);
            } else if let Ok(rel) = p.strip_prefix(base) {
                out.insert(rel.to_string_lossy().replace('\\', "/"), p.clone());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// Every family of committed generated files, as the code writes them now. (The SVG
/// renderings of the state diagrams are Graphviz's, whose output depends on its version;
/// `cargo xtask regen` draws them where Graphviz is installed, and they are not checked.)
pub fn families() -> Result<Vec<Family>, String> {
    let thesis = Hardware::new(&Config::default()).map_err(|e| e.to_string())?;
    let mut out = vec![
        Family {
            name: "the straight-line and lane kernels of the untimed model".into(),
            dir: "src/unit".into(),
            files: vec![
                text("generated.rs", crate::unit::generated_kernel_text()),
                text("generated_lanes.rs", crate::unit::generated_lanes_text()),
            ],
            owns: Owns::Written,
        },
        Family {
            name: "the unit's VHDL".into(),
            dir: "hdl/gen".into(),
            files: files(crate::vhdl::emit(&thesis).map_err(|e| e.to_string())?),
            owns: Owns::Tree { except: Vec::new() },
        },
        Family {
            name: "the IP core models and their bench".into(),
            dir: "hdl".into(),
            files: files(crate::vhdl::cores::model_files()),
            owns: Owns::Pattern {
                prefixes: vec!["cores/fp_"],
                suffix: ".vhd",
                hand_written: vec!["cores/fp_pkg.vhd", "cores/fp_pipe.vhd"],
            },
        },
        Family {
            name: "the controller's state table".into(),
            dir: "docs".into(),
            files: vec![text("states.md", state_table_markdown(&thesis))],
            owns: Owns::Written,
        },
        Family {
            name: "the controllers' state diagrams".into(),
            dir: "docs".into(),
            files: state_diagrams(&thesis, &options_config())?,
            owns: Owns::Pattern {
                prefixes: vec!["states_"],
                suffix: ".dot",
                hand_written: Vec::new(),
            },
        },
    ];
    out.push(Family {
        name: "the streaming unit's pictures".into(),
        dir: "docs".into(),
        files: stream_pictures()?,
        owns: Owns::Written,
    });
    #[cfg(feature = "cloud")]
    out.push(Family {
        name: "the normal and slope maps".into(),
        dir: "docs".into(),
        files: maps()?,
        owns: Owns::Written,
    });
    let sets = crate::vectors::committed_sets();
    let dirs: Vec<String> = sets
        .iter()
        .map(|(d, _)| d.trim_end_matches('/').to_string())
        .collect();
    let set = crate::vectors::vector_set();
    for (dir, config) in &sets {
        let dir = dir.trim_end_matches('/').to_string();
        // A set's directory may hold other sets, which are theirs.
        let except = dirs
            .iter()
            .filter_map(|d| Some(d.strip_prefix(&dir)?.strip_prefix('/')?.to_string()))
            .collect();
        let hw = Hardware::new(config).map_err(|e| format!("{dir}: {e}"))?;
        out.push(Family {
            name: format!("the test vectors of {dir}/"),
            files: files(crate::vectors::generate(&hw, &set)),
            dir,
            owns: Owns::Tree { except },
        });
    }
    Ok(out)
}

/// The streaming unit of docs/stream.md: VGA frames, the real frame's configuration
/// (`--sigma-mode trace --sigma -0.017 --d-thr 0.05`), the default intervals.
pub fn stream_docs_unit() -> Result<crate::stream::Stream, String> {
    let mut c = Config::default();
    c.params.sigma_mode = crate::unit::SigmaMode::Trace;
    c.params.sigma = -0.017;
    c.params.d_thr = 0.05;
    let hw = Hardware::new(&c).map_err(|e| e.to_string())?;
    crate::stream::Stream::new(&hw, &crate::stream::StreamParams::for_frame(640, 480))
        .map_err(|e| e.to_string())
}

fn stream_pictures() -> Result<Vec<File>, String> {
    let s = stream_docs_unit()?;
    #[allow(unused_mut)]
    let mut v = vec![text(
        "stream.dot",
        crate::stream::picture::architecture_dot(&s),
    )];
    #[cfg(feature = "cloud")]
    v.push(text(
        "stream_schedule.svg",
        crate::stream::picture::schedule_svg(
            &s,
            "The cores' reservation table: VGA, the real frame's configuration",
        )?,
    ));
    Ok(v)
}

/// The thesis's unit with both options that add states: the trace-following shift and the
/// data start vector.
fn options_config() -> Config {
    let mut c = Config::default();
    c.params.sigma_mode = crate::unit::SigmaMode::Trace;
    c.params.start_vector = crate::unit::StartVector::Data;
    c
}

/// `states_ne1.dot` and `states_norm_computation.dot` for the thesis's configuration, and
/// `states_ne1_options.dot` with the options of `options`.
fn state_diagrams(thesis: &Hardware, options: &Config) -> Result<Vec<File>, String> {
    let opt = Hardware::new(options).map_err(|e| e.to_string())?;
    let file = |name: &str, suffix: &str, contents: String| {
        text(
            &format!("states_{}{suffix}.dot", name.to_ascii_lowercase()),
            contents,
        )
    };
    let mut files: Vec<File> = crate::unit::state_diagrams_dot(thesis)
        .into_iter()
        .map(|(n, dot)| file(n, "", dot))
        .collect();
    let (n, dot) = crate::unit::state_diagrams_dot(&opt).swap_remove(0);
    files.push(file(n, "_options", dot));
    Ok(files)
}

/// The normal and slope maps of docs/clouds.md, each as `normal-rtl cloud` draws it with
/// the options that page gives.
#[cfg(feature = "cloud")]
fn maps() -> Result<Vec<File>, String> {
    use crate::cloud::{CloudOptions, Model, estimate_normals};
    use crate::io::cloud::{Cloud, ReadOptions, read_cloud};
    // The frame is read once and drawn under both shifts.
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/capture0001.pcd");
    let frame = read_cloud(&path, &ReadOptions::default()).map_err(|e| e.to_string())?;
    let mut surface = Cloud::thesis_surface();
    surface.viewpoint = None;
    let mut trace = Config::default();
    trace.params.sigma_mode = crate::unit::SigmaMode::Trace;
    trace.params.sigma = -0.017;
    let down = [0.0, -1.0, 0.0];
    // (file, cloud, configuration, orient to the viewpoint, up)
    let maps = [
        (
            "thesis_surface.png",
            surface,
            Config::default(),
            false,
            [0.0, 0.0, 1.0],
        ),
        ("capture0001_trace.png", frame.clone(), trace, true, down),
        (
            "capture0001_thesis.png",
            frame,
            Config::default(),
            true,
            down,
        ),
    ];
    let mut out = Vec::new();
    for (path, cloud, config, orient, up) in maps {
        let hw = Hardware::new(&config).map_err(|e| e.to_string())?;
        let opts = CloudOptions {
            model: Model::Untimed,
            orient: orient.then(|| cloud.viewpoint.map(|v| v.translation).unwrap_or([0.0; 3])),
            no_reference: true,
        };
        let results = estimate_normals(&hw, &cloud, &opts, &|_| {}).map_err(|e| e.to_string())?;
        let normals: Vec<[f32; 3]> = results.iter().map(|r| r.normal).collect();
        let img = crate::picture::render(cloud.width, cloud.height, &normals, up);
        out.push(File {
            path: path.into(),
            bytes: img.encode_png()?,
        });
    }
    Ok(out)
}

/// How the committed files under `root` differ from what the code writes now: one line
/// per missing, differing (with its first differing line) or no longer generated file.
pub fn stale(root: &Path, families: &[Family]) -> Vec<String> {
    let mut problems = Vec::new();
    for fam in families {
        for f in &fam.files {
            let shown = fam.shown(&f.path);
            match std::fs::read(root.join(&fam.dir).join(&f.path)) {
                Err(_) => problems.push(format!("{shown}: missing")),
                Ok(old) if old != f.bytes => {
                    problems.push(format!(
                        "{shown} differs ({}): {}",
                        fam.name,
                        how(&old, &f.bytes)
                    ));
                }
                Ok(_) => {}
            }
        }
        for rel in fam.orphans(root) {
            problems.push(format!(
                "{}: not generated any more ({})",
                fam.shown(&rel),
                fam.name
            ));
        }
    }
    problems
}

/// Where a committed file first differs from what is written now: its first differing
/// line for text, its sizes for a picture.
fn how(old: &[u8], new: &[u8]) -> String {
    let (Ok(o), Ok(n)) = (std::str::from_utf8(old), std::str::from_utf8(new)) else {
        return format!("{} bytes committed, {} now", old.len(), new.len());
    };
    match o.lines().zip(n.lines()).position(|(a, b)| a != b) {
        Some(i) => format!(
            "line {}: committed {:?}, now {:?}",
            i + 1,
            o.lines().nth(i).unwrap_or_default(),
            n.lines().nth(i).unwrap_or_default()
        ),
        None => format!(
            "{} lines committed, {} now",
            o.lines().count(),
            n.lines().count()
        ),
    }
}

/// What [`write`] changed, by path relative to the root.
#[derive(Clone, Debug, Default)]
pub struct Changes {
    /// Files written because they were missing or differed.
    pub written: Vec<String>,
    /// Files removed because their family no longer writes them.
    pub removed: Vec<String>,
    /// Files already current.
    pub unchanged: usize,
}

/// Writes every family's files under `root` where they differ, and removes the files a
/// family owns but no longer writes.
pub fn write(root: &Path, families: &[Family]) -> io::Result<Changes> {
    let mut ch = Changes::default();
    for fam in families {
        let dir = root.join(&fam.dir);
        for f in &fam.files {
            let p = dir.join(&f.path);
            if std::fs::read(&p).ok().as_deref() == Some(f.bytes.as_slice()) {
                ch.unchanged += 1;
                continue;
            }
            if let Some(parent) = p.parent() {
                std::fs::create_dir_all(parent)
                    .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", parent.display())))?;
            }
            std::fs::write(&p, &f.bytes)
                .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", p.display())))?;
            ch.written.push(fam.shown(&f.path));
        }
        for rel in fam.orphans(root) {
            let p = dir.join(&rel);
            std::fs::remove_file(&p)
                .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", p.display())))?;
            ch.removed.push(fam.shown(&rel));
        }
    }
    Ok(ch)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root() -> PathBuf {
        PathBuf::from(env!("CARGO_MANIFEST_DIR"))
    }

    /// The one staleness test: every family's committed files are what the code writes
    /// now, and no owned file is left that the code no longer writes.
    #[test]
    fn every_generated_file_is_current() {
        let fams = families().unwrap();
        let problems = stale(&root(), &fams);
        assert!(
            problems.is_empty(),
            "the committed generated files are not what the code writes now:\n  {}\n\
             Regenerate them all with `{COMMAND}`, then run the tests again.",
            problems.join("\n  ")
        );
    }

    /// Writing into an empty directory and then checking it finds nothing stale; a file
    /// changed, one removed and an orphan added are each reported, and writing again
    /// repairs all three.
    #[test]
    fn write_then_check_round_trips_and_prunes() {
        let dir = std::env::temp_dir().join(format!("normal_rtl_regen_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let fams: Vec<Family> = families()
            .unwrap()
            .into_iter()
            .filter(|f| f.dir != "src/unit")
            .collect();
        let ch = write(&dir, &fams).unwrap();
        assert_eq!(ch.unchanged, 0);
        assert!(ch.removed.is_empty());
        assert!(stale(&dir, &fams).is_empty());
        std::fs::write(dir.join("hdl/gen/regn.vhd"), "-- edited\n").unwrap();
        std::fs::remove_file(dir.join("vectors/options/expected.csv")).unwrap();
        std::fs::write(dir.join("hdl/gen/old_block.vhd"), "-- gone\n").unwrap();
        std::fs::write(dir.join("hdl/cores/fp_old.vhd"), "-- gone\n").unwrap();
        // Hand-written files beside generated ones are not the families' own.
        std::fs::write(dir.join("hdl/cores/fp_pkg.vhd"), "-- by hand\n").unwrap();
        std::fs::write(dir.join("docs/design.md"), "# by hand\n").unwrap();
        let problems = stale(&dir, &fams);
        assert_eq!(problems.len(), 4, "{problems:#?}");
        assert!(problems[0].starts_with("hdl/gen/regn.vhd differs"));
        let ch = write(&dir, &fams).unwrap();
        assert_eq!(
            ch.written,
            ["hdl/gen/regn.vhd", "vectors/options/expected.csv"]
        );
        assert_eq!(
            ch.removed,
            ["hdl/gen/old_block.vhd", "hdl/cores/fp_old.vhd"]
        );
        assert!(stale(&dir, &fams).is_empty());
        assert!(dir.join("hdl/cores/fp_pkg.vhd").exists());
        assert!(dir.join("docs/design.md").exists());
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
