//! The 16-bit depth PNG reader on arbitrary bytes.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let camera = normal_rtl::io::depth_png::Intrinsics::default();
    let _ =
        normal_rtl::io::depth_png::parse_depth_png(std::path::Path::new("fuzz.png"), data, &camera);
});
