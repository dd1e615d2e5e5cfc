//! The neighbourhood text reader on arbitrary bytes (lossily decoded as UTF-8).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let text = String::from_utf8_lossy(data);
    let _ = normal_rtl::io::text::parse_neighbourhoods(std::path::Path::new("fuzz.txt"), &text);
});
