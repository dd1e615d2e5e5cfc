//! The PCD reader (ascii, binary, binary_compressed) on arbitrary bytes.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let _ = normal_rtl::io::pcd::parse_pcd(std::path::Path::new("fuzz.pcd"), data);
});
