//! The committed C header is the one cbindgen writes from this crate's source, so that it
//! cannot drift from the functions: this test regenerates it and compares.
//! `cargo xtask regen` rewrites it after a change (so does
//! `NRTL_BLESS=1 cargo test -p normal-rtl-capi --test header`).

use std::path::Path;

fn generated() -> String {
    let dir = env!("CARGO_MANIFEST_DIR");
    let config =
        cbindgen::Config::from_file(Path::new(dir).join("cbindgen.toml")).expect("cbindgen.toml");
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_crate(dir)
        .with_config(config)
        .generate()
        .expect("cbindgen reads the crate")
        .write(&mut out);
    String::from_utf8(out).expect("UTF-8")
}

#[test]
fn the_header_is_current() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("include/normal_rtl.h");
    let want = generated();
    if std::env::var_os("NRTL_BLESS").is_some() {
        std::fs::write(&path, &want).unwrap();
    }
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "{} is stale: cargo xtask regen rewrites it",
        path.display()
    );
    // Every entry point is declared (a check of the check).
    for f in [
        "nrtl_unit_new",
        "nrtl_untimed",
        "nrtl_tick",
        "nrtl_read",
        "nrtl_vhpi_run",
    ] {
        assert!(want.contains(&format!(" {f}(")), "{f}");
    }
}
