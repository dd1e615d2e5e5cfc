//! Readers never panic, hang or blow up on arbitrary bytes: proptest feeds every reader
//! random byte strings and mutations (flipped bits, inserted, deleted and duplicated
//! bytes, numbers swapped for extreme ones, truncations) of small valid files of each
//! kind, and requires `Ok` or `Err` within a few seconds.
//!
//! The number of cases per harness is `PROPTEST_CASES` (default 3000, which keeps this
//! file within its time budget); scripts/fuzz_readers.sh runs it with 200000. Before each
//! case the input is written to `target/tmp/readers_fuzz/<harness>.last`, so an input that
//! aborts the process (an allocation failure is not a panic) is still on disk. Inputs
//! that failed are kept in tests/fuzz_corpus/ and replayed by
//! `fuzz_corpus_replays_without_panic`.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

use normal_rtl::cloud::{PointNormal, PointStatus};
use normal_rtl::io::cloud::{
    Cloud, PcdData, PlyEncoding, ReadOptions, WriteOptions, read_cloud, write_cloud,
};
use normal_rtl::io::depth_png::{Intrinsics, encode_depth_png, parse_depth_png};
use normal_rtl::io::{csv, pcd, ply, text};
use proptest::prelude::*;
use proptest::test_runner::{
    Config, FileFailurePersistence, RngSeed, TestCaseError, TestError, TestRunner,
};

const FUZZ_CORPUS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fuzz_corpus");

/// Longest a reader may take on one small input before it counts as a hang.
const HANG: Duration = Duration::from_secs(5);

fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(3000)
}

fn work_dir() -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("readers_fuzz");
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The readers, by the name used for corpus files and the extension `read_cloud` needs.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Reader {
    Text,
    Pcd,
    Ply,
    Csv,
    Png,
}

impl Reader {
    fn name(self) -> &'static str {
        match self {
            Reader::Text => "nbh",
            Reader::Pcd => "pcd",
            Reader::Ply => "ply",
            Reader::Csv => "csv",
            Reader::Png => "png",
        }
    }
    fn ext(self) -> &'static str {
        match self {
            Reader::Text => "txt",
            Reader::Pcd => "pcd",
            Reader::Ply => "ply",
            Reader::Csv => "csv",
            Reader::Png => "png",
        }
    }
}

/// Runs one reader on `bytes`, in memory and, every `via_file`-th time, through its file
/// entry point too. Returns whether it read a cloud.
fn read(reader: Reader, bytes: &[u8], file: Option<&Path>) -> bool {
    let p = Path::new("fuzz");
    let ok = match reader {
        Reader::Text => {
            let s = String::from_utf8_lossy(bytes);
            text::parse_neighbourhoods(p, &s).is_ok()
        }
        Reader::Pcd => pcd::parse_pcd(p, bytes).is_ok(),
        Reader::Ply => ply::parse_ply(p, bytes).is_ok(),
        Reader::Csv => csv::parse_text(p, bytes).is_ok(),
        Reader::Png => parse_depth_png(p, bytes, &Intrinsics::default()).is_ok(),
    };
    if let Some(f) = file {
        std::fs::write(f, bytes).unwrap();
        let from_file = match reader {
            Reader::Text => text::read_neighbourhoods(f).is_ok(),
            _ => read_cloud(f, &ReadOptions::default()).is_ok(),
        };
        // The file entry points add only the reading and, for text, the UTF-8 check.
        if reader != Reader::Text {
            assert_eq!(ok, from_file, "parse and read_cloud disagree");
        }
    }
    ok
}

/// Runs `read` on a worker thread so that a hang fails the case instead of the run;
/// a panic in the reader fails it too.
fn guarded(reader: Reader, bytes: &[u8], file: Option<PathBuf>) -> Result<bool, TestCaseError> {
    let (tx, rx) = mpsc::channel();
    let input = bytes.to_vec();
    let worker = std::thread::spawn(move || {
        let r = read(reader, &input, file.as_deref());
        let _ = tx.send(r);
    });
    match rx.recv_timeout(HANG) {
        Ok(r) => {
            worker.join().unwrap();
            Ok(r)
        }
        Err(mpsc::RecvTimeoutError::Disconnected) => {
            let e = worker.join().unwrap_err();
            let msg = e
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            Err(TestCaseError::fail(format!(
                "{} reader panicked: {msg}",
                reader.name()
            )))
        }
        Err(mpsc::RecvTimeoutError::Timeout) => {
            // Keep the input: the hung thread cannot be stopped, so the process will not
            // get to shrink it.
            let f = work_dir().join(format!("{}.hang", reader.name()));
            std::fs::write(&f, bytes).unwrap();
            panic!(
                "{} reader took more than {HANG:?} on a {}-byte input, kept in {}",
                reader.name(),
                bytes.len(),
                f.display()
            );
        }
    }
}

// ------------------------------------------------------------------ valid seeds

/// A 3 x 2 organized cloud with normals, one NaN point and awkward values.
fn seed_cloud() -> (Cloud, Vec<PointNormal>) {
    let points = vec![
        [0.0, 0.0, 1.0],
        [0.5, -0.25, 1.5],
        [f32::NAN; 3],
        [1e-30, 3.0e38, -0.0],
        [2.0, 2.0, 2.0],
        [-1.0, 0.125, 7.0],
    ];
    let cloud = Cloud::organized(points, 3).unwrap();
    let statuses: Vec<PointStatus> = PointStatus::all().collect();
    let normals = (0..6)
        .map(|i| (i, statuses[i % statuses.len()]))
        .map(|(i, s)| {
            let mut n = PointNormal::skipped(s);
            n.normal = [0.0, (i as f32) * 0.1, 1.0];
            n.curvature = 0.01 * i as f32;
            n
        })
        .collect();
    (cloud, normals)
}

/// A small valid file of every kind the readers take, by reader.
fn seeds() -> &'static [(Reader, &'static str, Vec<u8>)] {
    static SEEDS: std::sync::OnceLock<Vec<(Reader, &'static str, Vec<u8>)>> =
        std::sync::OnceLock::new();
    SEEDS.get_or_init(make_seeds)
}

fn make_seeds() -> Vec<(Reader, &'static str, Vec<u8>)> {
    let (cloud, normals) = seed_cloud();
    let dir = work_dir();
    let mut out = Vec::new();
    for (name, file, opts) in [
        (
            "pcd ascii",
            "s_ascii.pcd",
            WriteOptions {
                pcd: PcdData::Ascii,
                ..WriteOptions::default()
            },
        ),
        (
            "pcd binary",
            "s_binary.pcd",
            WriteOptions {
                pcd: PcdData::Binary,
                ..WriteOptions::default()
            },
        ),
        (
            "pcd binary_compressed",
            "s_compressed.pcd",
            WriteOptions {
                pcd: PcdData::BinaryCompressed,
                ..WriteOptions::default()
            },
        ),
        (
            "ply ascii",
            "s_ascii.ply",
            WriteOptions {
                ply: PlyEncoding::Ascii,
                ..WriteOptions::default()
            },
        ),
        (
            "ply binary",
            "s_binary.ply",
            WriteOptions {
                ply: PlyEncoding::BinaryLittleEndian,
                ..WriteOptions::default()
            },
        ),
        ("csv", "s.csv", WriteOptions::default()),
    ] {
        let f = dir.join(file);
        write_cloud(&f, &cloud, &normals, &opts).unwrap();
        let reader = match file.rsplit('.').next().unwrap() {
            "pcd" => Reader::Pcd,
            "ply" => Reader::Ply,
            _ => Reader::Csv,
        };
        out.push((reader, name, std::fs::read(&f).unwrap()));
    }
    // A hand-written PCD with padding, an extra field and a big-endian PLY with a list.
    out.push((
        Reader::Pcd,
        "pcd with padding",
        b"# .PCD v0.7\nVERSION 0.7\nFIELDS x _ y z rgb\nSIZE 4 1 8 4 4\nTYPE F U F F U\n\
          COUNT 1 3 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n\
          1 0 0 0 2 3 255\nnan 1 1 1 nan nan 0\n"
            .to_vec(),
    ));
    let mut ply = b"ply\nformat binary_big_endian 1.0\nelement vertex 2\nproperty double x\n\
                    property float y\nproperty float z\nproperty list uchar int idx\n\
                    element face 1\nproperty list uchar int vertex_indices\nend_header\n"
        .to_vec();
    for v in 0..2u8 {
        ply.extend_from_slice(&f64::from(v).to_be_bytes());
        ply.extend_from_slice(&1.5f32.to_be_bytes());
        ply.extend_from_slice(&(-2.0f32).to_be_bytes());
        ply.push(1);
        ply.extend_from_slice(&7i32.to_be_bytes());
    }
    ply.push(3);
    for i in 0..3i32 {
        ply.extend_from_slice(&i.to_be_bytes());
    }
    out.push((Reader::Ply, "ply big endian with lists", ply));
    out.push((
        Reader::Csv,
        "xyz",
        b"# x y z\n1 2 3\n4\t5\t6\n\n7 8 9 # last\n".to_vec(),
    ));
    let depth: Vec<u16> = (0..20).map(|i| if i == 7 { 0 } else { 1000 + i }).collect();
    out.push((Reader::Png, "png", encode_depth_png(5, 4, &depth).unwrap()));
    let mut t = String::from("# two neighbourhoods\n");
    for i in 0..18 {
        t += &format!("{}, {} {} # p{i}\n", i % 3, i / 3, 0.5 * i as f32);
    }
    out.push((Reader::Text, "neighbourhood text", t.into_bytes()));
    out
}

// ------------------------------------------------------------------ mutations

/// Numbers that make sizes and counts absurd.
const NUMBERS: [&str; 12] = [
    "0",
    "-1",
    "1000000000000",
    "4294967295",
    "4294967296",
    "18446744073709551615",
    "99999999999999999999999",
    "1e40",
    "nan",
    "-inf",
    "3",
    "65536",
];

/// One edit of a file.
#[derive(Clone, Debug)]
enum Edit {
    Flip(usize, u8),
    Set(usize, u8),
    Insert(usize, Vec<u8>),
    Delete(usize, usize),
    Duplicate(usize, usize),
    Truncate(usize),
    /// Replace the n-th run of ASCII digits with one of NUMBERS.
    Number(usize, usize),
    /// Overwrite four bytes with a little- or big-endian u32.
    Word(usize, u32, bool),
}

fn edit() -> impl Strategy<Value = Edit> {
    let pos = any::<usize>();
    prop_oneof![
        (pos, 0u8..8).prop_map(|(p, b)| Edit::Flip(p, b)),
        (pos, any::<u8>()).prop_map(|(p, b)| Edit::Set(p, b)),
        (
            pos,
            prop_oneof![
                prop::collection::vec(any::<u8>(), 1..8),
                Just(b"\n".to_vec()),
                Just(b" ".to_vec()),
                Just(b"#".to_vec()),
                Just(b"\xff".to_vec()),
                Just(b"\x00".to_vec()),
            ]
        )
            .prop_map(|(p, b)| Edit::Insert(p, b)),
        (pos, 1usize..32).prop_map(|(p, n)| Edit::Delete(p, n)),
        (pos, 1usize..64).prop_map(|(p, n)| Edit::Duplicate(p, n)),
        pos.prop_map(Edit::Truncate),
        (pos, 0..NUMBERS.len()).prop_map(|(p, n)| Edit::Number(p, n)),
        (
            pos,
            prop_oneof![
                Just(0u32),
                Just(u32::MAX),
                Just(0x8000_0000),
                Just(1 << 20),
                any::<u32>()
            ],
            any::<bool>()
        )
            .prop_map(|(p, w, be)| Edit::Word(p, w, be)),
    ]
}

fn apply(bytes: &mut Vec<u8>, e: &Edit) {
    let n = bytes.len();
    let at = |p: usize| if n == 0 { 0 } else { p % n };
    match e {
        Edit::Flip(p, b) if n > 0 => bytes[at(*p)] ^= 1 << b,
        Edit::Set(p, b) if n > 0 => bytes[at(*p)] = *b,
        Edit::Insert(p, b) => {
            let i = if n == 0 { 0 } else { p % (n + 1) };
            bytes.splice(i..i, b.iter().copied());
        }
        Edit::Delete(p, k) if n > 0 => {
            let i = at(*p);
            bytes.drain(i..(i + k).min(n));
        }
        Edit::Duplicate(p, k) if n > 0 => {
            let i = at(*p);
            let part: Vec<u8> = bytes[i..(i + k).min(n)].to_vec();
            bytes.splice(i..i, part);
        }
        Edit::Truncate(p) => bytes.truncate(if n == 0 { 0 } else { p % n }),
        Edit::Number(k, which) => {
            let mut runs = Vec::new();
            let mut i = 0;
            while i < n {
                if bytes[i].is_ascii_digit() {
                    let s = i;
                    while i < n && bytes[i].is_ascii_digit() {
                        i += 1;
                    }
                    runs.push((s, i));
                } else {
                    i += 1;
                }
            }
            if !runs.is_empty() {
                let (s, t) = runs[k % runs.len()];
                bytes.splice(s..t, NUMBERS[*which].bytes());
            }
        }
        Edit::Word(p, w, be) if n >= 4 => {
            let i = p % (n - 3);
            let b = if *be {
                w.to_be_bytes()
            } else {
                w.to_le_bytes()
            };
            bytes[i..i + 4].copy_from_slice(&b);
        }
        _ => {}
    }
}

/// CRC-32 as PNG uses it (bitwise: the inputs are small).
fn crc32(data: &[u8]) -> u32 {
    let mut c = !0u32;
    for &b in data {
        c ^= b as u32;
        for _ in 0..8 {
            c = if c & 1 != 0 {
                0xEDB8_8320 ^ (c >> 1)
            } else {
                c >> 1
            };
        }
    }
    !c
}

/// Recomputes the CRC of every whole chunk after the signature.
fn fix_png_crcs(b: &mut [u8]) {
    let mut pos = 8;
    while pos + 12 <= b.len() {
        let n = u32::from_be_bytes([b[pos], b[pos + 1], b[pos + 2], b[pos + 3]]) as usize;
        if n > b.len() - pos - 12 {
            break;
        }
        let crc = crc32(&b[pos + 4..pos + 8 + n]);
        b[pos + 8 + n..pos + 12 + n].copy_from_slice(&crc.to_be_bytes());
        pos += 12 + n;
    }
}

#[test]
fn png_crc_matches_the_encoder() {
    // The repaired CRC of an untouched file is the one the png crate wrote.
    let (_, _, png) = seeds().iter().find(|s| s.0 == Reader::Png).unwrap();
    let mut b = png.clone();
    fix_png_crcs(&mut b);
    assert_eq!(&b, png);
    // The check value of CRC-32 (ISO 3309).
    assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
}

// ------------------------------------------------------------------ harnesses

/// `FUZZ_SEED`: a number, or `random` for a fresh sequence each run; by default a fixed
/// seed, so that a run in CI tries the same inputs each time.
fn rng_seed() -> RngSeed {
    match std::env::var("FUZZ_SEED").as_deref() {
        Ok("random") => RngSeed::Random,
        Ok(n) => RngSeed::Fixed(n.parse().expect("FUZZ_SEED is a number or random")),
        Err(_) => RngSeed::Fixed(0x6e6f_726d),
    }
}

/// Writes a failing input where scripts/fuzz_readers.sh collects it, and fails.
fn keep_failure(reader: Reader, what: &str, bytes: &[u8], e: impl std::fmt::Display) -> ! {
    let d = work_dir().join("failures");
    std::fs::create_dir_all(&d).unwrap();
    let f = d.join(format!(
        "{}_{}_{:016x}.{}",
        reader.name(),
        what,
        fnv(bytes),
        reader.ext()
    ));
    std::fs::write(&f, bytes).unwrap();
    panic!(
        "{} reader, {what}: {e}\ninput kept in {}",
        reader.name(),
        f.display()
    );
}

/// FNV-1a, to name kept inputs by their content.
fn fnv(b: &[u8]) -> u64 {
    b.iter().fold(0xcbf2_9ce4_8422_2325, |h, &x| {
        (h ^ x as u64).wrapping_mul(0x100_0000_01b3)
    })
}

fn runner() -> TestRunner {
    TestRunner::new(Config {
        cases: cases(),
        rng_seed: rng_seed(),
        // Failures are kept by hand in tests/fuzz_corpus/, with a name that says what
        // they are.
        failure_persistence: Some(Box::new(FileFailurePersistence::Off)),
        max_shrink_iters: 2000,
        ..Config::default()
    })
}

/// Mutations of every seed of `reader`, then arbitrary bytes; returns how many inputs it
/// tried and how many were read as valid.
fn fuzz(reader: Reader) -> (u32, u32) {
    let seeds: Vec<&[u8]> = seeds()
        .iter()
        .filter(|s| s.0 == reader)
        .map(|s| s.2.as_slice())
        .collect();
    assert!(!seeds.is_empty());
    let last = work_dir().join(format!("{}.last", reader.name()));
    let via = work_dir().join(format!("{}.via.{}", reader.name(), reader.ext()));
    let tried = std::cell::Cell::new(0u32);
    let valid = std::cell::Cell::new(0u32);
    let count = |ok: bool| {
        tried.set(tried.get() + 1);
        valid.set(valid.get() + ok as u32);
    };
    let strategy = (
        0..seeds.len(),
        prop::collection::vec(edit(), 1..6),
        any::<u8>(),
    );
    let mutated = |(s, edits, k): &(usize, Vec<Edit>, u8)| {
        let mut b = seeds[*s].to_vec();
        for e in edits {
            apply(&mut b, e);
        }
        // Half the PNG mutations get their CRCs repaired, so they reach the decoder.
        if reader == Reader::Png && k % 2 == 1 {
            fix_png_crcs(&mut b);
        }
        b
    };
    let result = runner().run(&strategy, |v| {
        let k = v.2;
        let b = mutated(&v);
        std::fs::write(&last, &b).unwrap();
        let file = (k % 16 == 0).then(|| via.clone());
        let ok = guarded(reader, &b, file)?;
        count(ok);
        Ok(())
    });
    match result {
        Err(TestError::Fail(why, v)) => keep_failure(reader, "mutated", &mutated(&v), why),
        Err(e) => panic!("{e}"),
        Ok(()) => {}
    }
    let result = runner().run(&prop::collection::vec(any::<u8>(), 0..1024), |b| {
        std::fs::write(&last, &b).unwrap();
        let ok = guarded(reader, &b, None)?;
        count(ok);
        Ok(())
    });
    match result {
        Err(TestError::Fail(why, b)) => keep_failure(reader, "arbitrary", &b, why),
        Err(e) => panic!("{e}"),
        Ok(()) => {}
    }
    // Arbitrary bytes behind a valid beginning: the header's first line or signature.
    let prefix: &[u8] = match reader {
        Reader::Pcd => b"VERSION 0.7\n",
        Reader::Ply => b"ply\nformat binary_little_endian 1.0\n",
        Reader::Png => b"\x89PNG\r\n\x1a\n",
        Reader::Csv => b"x,y,z\n",
        Reader::Text => b"0 0 0\n",
    };
    let result = runner().run(&prop::collection::vec(any::<u8>(), 0..512), |tail| {
        let mut b = prefix.to_vec();
        b.extend_from_slice(&tail);
        std::fs::write(&last, &b).unwrap();
        let ok = guarded(reader, &b, None)?;
        count(ok);
        Ok(())
    });
    match result {
        Err(TestError::Fail(why, tail)) => {
            let mut b = prefix.to_vec();
            b.extend_from_slice(&tail);
            keep_failure(reader, "prefix", &b, why)
        }
        Err(e) => panic!("{e}"),
        Ok(()) => {}
    }
    let (tried, valid) = (tried.get(), valid.get());
    eprintln!("{}: {tried} inputs, {valid} read as valid", reader.name());
    (tried, valid)
}

#[test]
fn seeds_are_valid() {
    // The mutations start from files every reader accepts, so they reach past the header.
    for (reader, name, bytes) in seeds() {
        assert!(read(*reader, bytes, None), "seed {name} is not read");
    }
}

#[test]
fn mutation_changes_the_bytes() {
    let mut b = b"WIDTH 12\nHEIGHT 3\n".to_vec();
    apply(&mut b, &Edit::Number(1, 2));
    assert_eq!(b, b"WIDTH 12\nHEIGHT 1000000000000\n");
    apply(&mut b, &Edit::Truncate(5));
    assert_eq!(b, b"WIDTH");
}

#[test]
fn text_reader_never_panics() {
    let (n, _) = fuzz(Reader::Text);
    assert!(n >= 3 * cases());
}

#[test]
fn pcd_reader_never_panics() {
    let (n, valid) = fuzz(Reader::Pcd);
    assert!(n >= 3 * cases());
    // Some mutations (a changed digit in the data) still read: the harness reaches the
    // data, not only the header.
    assert!(valid > 0);
}

#[test]
fn ply_reader_never_panics() {
    let (n, valid) = fuzz(Reader::Ply);
    assert!(n >= 3 * cases());
    assert!(valid > 0);
}

#[test]
fn csv_reader_never_panics() {
    let (n, _) = fuzz(Reader::Csv);
    assert!(n >= 3 * cases());
}

#[test]
fn png_reader_never_panics() {
    let (n, _) = fuzz(Reader::Png);
    assert!(n >= 3 * cases());
}

/// Inputs that once failed: replayed through the reader their name starts with.
#[test]
fn fuzz_corpus_replays_without_panic() {
    let Ok(dir) = std::fs::read_dir(FUZZ_CORPUS) else {
        return;
    };
    for e in dir {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().to_string();
        let reader = match name.split('_').next() {
            Some("nbh") => Reader::Text,
            Some("pcd") => Reader::Pcd,
            Some("ply") => Reader::Ply,
            Some("csv") => Reader::Csv,
            Some("png") => Reader::Png,
            _ => continue,
        };
        let bytes = std::fs::read(&p).unwrap();
        guarded(reader, &bytes, None).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}
