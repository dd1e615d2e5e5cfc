//! The CSV/XYZ reader on arbitrary bytes.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = normal_rtl::io::csv::parse_text(std::path::Path::new("fuzz.csv"), data);
});
