//! The PLY reader (ascii, binary) on arbitrary bytes.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = normal_rtl::io::ply::parse_ply(std::path::Path::new("fuzz.ply"), data);
});
