//! The C ABI of normal-rtl: a configured unit created and destroyed by handle, a
//! transaction call (nine points in, the result out), a stepping call (tick, read a
//! thesis-named block), and error codes with a message ([`nrtl_last_error`]). The header
//! is `include/normal_rtl.h`, written by cbindgen (`cargo xtask regen`); the test
//! `tests/header.rs` regenerates it and compares it with the committed one.
//!
//! The `nrtl_vhpi_*` functions take and return only 32-bit integers, for GHDL's VHPIDIRECT
//! (VHDL `integer`) and SystemVerilog DPI-C (`int`), which pass no structs or strings
//! simply: a handle from [`nrtl_vhpi_new`], the nine points as binary32 words, the result
//! field by field.
//!
//! Every function checks its pointers and never unwinds into C: a panic in the model (none
//! is known) is caught and reported as [`NRTL_ERR_INTERNAL`].

/// The C header, `include/normal_rtl.h`, as cbindgen writes it from this crate's source
/// with `cbindgen.toml` (`cargo xtask regen` writes it; `tests/header.rs` checks it).
#[cfg(feature = "header")]
pub fn header() -> String {
    let dir = env!("CARGO_MANIFEST_DIR");
    let config = cbindgen::Config::from_file(std::path::Path::new(dir).join("cbindgen.toml"))
        .expect("cbindgen.toml");
    let mut out = Vec::new();
    cbindgen::Builder::new()
        .with_crate(dir)
        .with_config(config)
        .generate()
        .expect("cbindgen reads the crate")
        .write(&mut out);
    String::from_utf8(out).expect("cbindgen writes UTF-8")
}

use std::cell::RefCell;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Mutex;

use normal_rtl::unit::{Config, Hardware, Output, Status, Unit, config_from_options};

/// Success.
pub const NRTL_OK: i32 = 0;
/// A pointer argument was null.
pub const NRTL_ERR_NULL: i32 = 1;
/// The options are not a configuration (unknown option, bad value, impossible
/// configuration); the message says which.
pub const NRTL_ERR_CONFIG: i32 = 2;
/// No block, signal or port of that name; the message names the nearest ones.
pub const NRTL_ERR_NAME: i32 = 3;
/// The unit was not done within the cycles allowed.
pub const NRTL_ERR_TIMEOUT: i32 = 4;
/// A string argument is not UTF-8.
pub const NRTL_ERR_UTF8: i32 = 5;
/// A value does not fit the port or index it is meant for.
pub const NRTL_ERR_VALUE: i32 = 6;
/// The model panicked (a bug: please report it with the message).
pub const NRTL_ERR_INTERNAL: i32 = 7;

/// The result of one run: NX, NY, NZ as binary32 bits, K (points kept), N (iterations),
/// the status ([`Status`] as `NRTL_STATUS_*`) and the cycles from reset (or START) to DONE.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NrtlResult {
    /// NX, binary32 bits.
    pub nx: u32,
    /// NY, binary32 bits.
    pub ny: u32,
    /// NZ, binary32 bits.
    pub nz: u32,
    /// K: the points that passed the distance test.
    pub k: u32,
    /// N: the iterations run.
    pub n: u32,
    /// One of `NRTL_STATUS_*`.
    pub status: i32,
    /// Clock cycles to DONE.
    pub cycles: u64,
}

/// Converged within N_MAX iterations.
pub const NRTL_STATUS_OK: i32 = 0;
/// Six or fewer points passed the distance test: N = (0, 0, 0).
pub const NRTL_STATUS_TOO_FEW_POINTS: i32 = 1;
/// A coordinate or a component of the normal is a NaN or an infinity.
pub const NRTL_STATUS_NON_FINITE: i32 = 2;
/// N_MAX iterations without meeting the stop rule.
pub const NRTL_STATUS_NOT_CONVERGED: i32 = 3;
/// The shifted covariance matrix is singular.
pub const NRTL_STATUS_SINGULAR: i32 = 4;

fn status_code(s: Status) -> i32 {
    match s {
        Status::Ok => NRTL_STATUS_OK,
        Status::TooFewPoints => NRTL_STATUS_TOO_FEW_POINTS,
        Status::NonFinite => NRTL_STATUS_NON_FINITE,
        Status::NotConverged => NRTL_STATUS_NOT_CONVERGED,
        Status::Singular => NRTL_STATUS_SINGULAR,
    }
}

impl From<&Output> for NrtlResult {
    fn from(o: &Output) -> Self {
        Self {
            nx: o.normal_bits[0],
            ny: o.normal_bits[1],
            nz: o.normal_bits[2],
            k: o.k,
            n: o.iterations,
            status: status_code(o.status),
            cycles: o.cycles.total,
        }
    }
}

/// A configured unit: the resolved configuration, its cycle-accurate unit (the stepping
/// calls) and the untimed model (the transaction call).
pub struct NrtlUnit {
    hw: Hardware,
    unit: Unit,
}

thread_local! {
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

fn set_error(msg: &str) {
    let c = CString::new(msg.replace('\0', " ")).unwrap_or_default();
    LAST_ERROR.with(|e| *e.borrow_mut() = c);
}

/// Runs `f`, turning an error into its code (its message kept for [`nrtl_last_error`])
/// and a panic into [`NRTL_ERR_INTERNAL`].
fn guard(f: impl FnOnce() -> Result<(), (i32, String)>) -> i32 {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(Ok(())) => {
            set_error("");
            NRTL_OK
        }
        Ok(Err((code, msg))) => {
            set_error(&msg);
            code
        }
        Err(p) => {
            let what = p
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            set_error(&format!("normal-rtl panicked: {what}"));
            NRTL_ERR_INTERNAL
        }
    }
}

fn null(what: &str) -> (i32, String) {
    (NRTL_ERR_NULL, format!("{what} is a null pointer"))
}

/// The options of `text` as name/value pairs: the command line's `--name value`,
/// `--name=value` and the flag `--rom-ports`.
fn option_pairs(text: &str) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    let mut words = text.split_whitespace().peekable();
    while let Some(w) = words.next() {
        let Some(name) = w.strip_prefix("--") else {
            return Err(format!(
                "{w:?} is not an option: write --name value or --name=value, as on the command line"
            ));
        };
        if let Some((n, v)) = name.split_once('=') {
            out.push((n.to_string(), v.to_string()));
        } else if name == "rom-ports" || name == "rom_ports" {
            out.push((name.to_string(), "true".into()));
        } else {
            let v = words
                .next()
                .ok_or_else(|| format!("--{name} needs a value"))?;
            out.push((name.to_string(), v.to_string()));
        }
    }
    Ok(out)
}

fn config_of(text: &str) -> Result<Config, String> {
    let pairs = option_pairs(text)?;
    config_from_options(pairs.iter().map(|(n, v)| (n.as_str(), v.as_str()))).map_err(|e| e.0)
}

/// `p` as a string, or the error for it.
///
/// # Safety
///
/// `p` is null or points to a NUL-terminated string.
unsafe fn text<'a>(p: *const c_char, what: &str) -> Result<&'a str, (i32, String)> {
    if p.is_null() {
        return Err(null(what));
    }
    // SAFETY: the caller passes a NUL-terminated string.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|e| (NRTL_ERR_UTF8, format!("{what} is not UTF-8: {e}")))
}

/// Creates a unit configured by `options`, the command line's unit options as one string
/// (`""` for the thesis's configuration, `"--format binary16 --n-max 64 --rom-ports"`),
/// and stores it in `*out`. Returns [`NRTL_OK`] or an error code; on error `*out` is set
/// to null and [`nrtl_last_error`] says why.
///
/// # Safety
///
/// `options` is null or a NUL-terminated string; `out` is null or valid for a write.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nrtl_unit_new(options: *const c_char, out: *mut *mut NrtlUnit) -> i32 {
    guard(|| {
        if out.is_null() {
            return Err(null("out"));
        }
        // SAFETY: `out` is valid for a write (checked non-null above).
        unsafe { *out = std::ptr::null_mut() };
        // SAFETY: the caller passes a NUL-terminated string.
        let opts = unsafe { text(options, "options") }?;
        let config = config_of(opts).map_err(|e| (NRTL_ERR_CONFIG, e))?;
        let hw = Hardware::new(&config).map_err(|e| (NRTL_ERR_CONFIG, e.0))?;
        let mut unit = hw.unit();
        unit.reset();
        let b = Box::new(NrtlUnit { hw, unit });
        // SAFETY: as above.
        unsafe { *out = Box::into_raw(b) };
        Ok(())
    })
}

/// Destroys a unit made by [`nrtl_unit_new`]; null is allowed and does nothing.
///
/// # Safety
///
/// `unit` is null or a pointer from [`nrtl_unit_new`] not destroyed yet.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nrtl_unit_free(unit: *mut NrtlUnit) {
    if !unit.is_null() {
        // SAFETY: the pointer came from Box::into_raw in nrtl_unit_new.
        drop(unsafe { Box::from_raw(unit) });
    }
}

/// The message of the last call on this thread that failed ("" after a success): valid
/// until the next call on the thread.
#[unsafe(no_mangle)]
pub extern "C" fn nrtl_last_error() -> *const c_char {
    LAST_ERROR.with(|e| e.borrow().as_ptr())
}

/// The name of a status code (`"ok"`, `"too_few_points"`, `"non_finite"`,
/// `"not_converged"`, `"singular"`), or `"unknown"`; a static string.
#[unsafe(no_mangle)]
pub extern "C" fn nrtl_status_name(status: i32) -> *const c_char {
    let s: &'static CStr = match status {
        NRTL_STATUS_OK => c"ok",
        NRTL_STATUS_TOO_FEW_POINTS => c"too_few_points",
        NRTL_STATUS_NON_FINITE => c"non_finite",
        NRTL_STATUS_NOT_CONVERGED => c"not_converged",
        NRTL_STATUS_SINGULAR => c"singular",
        _ => c"unknown",
    };
    s.as_ptr()
}

/// `points` as nine (x, y, z) points.
///
/// # Safety
///
/// `points` is null or valid for 27 reads.
unsafe fn points_of(points: *const f32) -> Result<[[f32; 3]; 9], (i32, String)> {
    if points.is_null() {
        return Err(null("points"));
    }
    // SAFETY: the caller passes 27 floats.
    let s = unsafe { std::slice::from_raw_parts(points, 27) };
    Ok(std::array::from_fn(|i| {
        [s[3 * i], s[3 * i + 1], s[3 * i + 2]]
    }))
}

/// The transaction: nine points (x, y, z each, ROM order 3 x row + column, centre at 4:
/// 27 floats) through the untimed model, bit- and cycle-identical with the clocked unit;
/// the result in `*out`.
///
/// # Safety
///
/// `unit` is null or from [`nrtl_unit_new`]; `points` is null or valid for 27 reads;
/// `out` is null or valid for a write.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nrtl_untimed(
    unit: *const NrtlUnit,
    points: *const f32,
    out: *mut NrtlResult,
) -> i32 {
    guard(|| {
        // SAFETY: the caller passes a unit from nrtl_unit_new or null.
        let u = unsafe { unit.as_ref() }.ok_or_else(|| null("unit"))?;
        // SAFETY: as documented.
        let pts = unsafe { points_of(points) }?;
        if out.is_null() {
            return Err(null("out"));
        }
        let r = NrtlResult::from(&u.hw.untimed(&pts));
        // SAFETY: `out` is valid for a write.
        unsafe { *out = r };
        Ok(())
    })
}

/// Loads the clocked unit's ROMs with nine points (27 floats, ROM order) directly, as the
/// generics unit's ROM contents (the loadable unit's are written by ports too).
///
/// # Safety
///
/// `unit` is null or from [`nrtl_unit_new`]; `points` is null or valid for 27 reads.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nrtl_load_points(unit: *mut NrtlUnit, points: *const f32) -> i32 {
    guard(|| {
        // SAFETY: the caller passes a unit from nrtl_unit_new or null.
        let u = unsafe { unit.as_mut() }.ok_or_else(|| null("unit"))?;
        // SAFETY: as documented.
        let pts = unsafe { points_of(points) }?;
        u.unit.load_points(&pts);
        Ok(())
    })
}

/// RESET: the clocked unit returns to S0 (IDLE under `--rom-ports`), its cycle count to 0.
///
/// # Safety
///
/// `unit` is null or from [`nrtl_unit_new`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nrtl_reset(unit: *mut NrtlUnit) -> i32 {
    guard(|| {
        // SAFETY: the caller passes a unit from nrtl_unit_new or null.
        let u = unsafe { unit.as_mut() }.ok_or_else(|| null("unit"))?;
        u.unit.reset();
        Ok(())
    })
}

/// The stepping call: `edges` rising clock edges of the clocked unit.
///
/// # Safety
///
/// `unit` is null or from [`nrtl_unit_new`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nrtl_tick(unit: *mut NrtlUnit, edges: u64) -> i32 {
    guard(|| {
        // SAFETY: the caller passes a unit from nrtl_unit_new or null.
        let u = unsafe { unit.as_mut() }.ok_or_else(|| null("unit"))?;
        for _ in 0..edges {
            u.unit.tick();
        }
        Ok(())
    })
}

/// Reads a thesis-named block of the clocked unit now into `*value`: a register's word
/// (`"XC"`, `"NORM_COMPUTATION_EV0.NORM"`), a counter, a core's `q`, a control or status
/// signal (0 or 1), a ROM's word at the current address, a multiplexer's output. A
/// misspelt name fails with [`NRTL_ERR_NAME`] and the nearest names.
///
/// # Safety
///
/// `unit` is null or from [`nrtl_unit_new`]; `name` is null or NUL-terminated; `value`
/// is null or valid for a write.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nrtl_read(
    unit: *const NrtlUnit,
    name: *const c_char,
    value: *mut u32,
) -> i32 {
    guard(|| {
        // SAFETY: the caller passes a unit from nrtl_unit_new or null.
        let u = unsafe { unit.as_ref() }.ok_or_else(|| null("unit"))?;
        // SAFETY: as documented.
        let name = unsafe { text(name, "name") }?;
        if value.is_null() {
            return Err(null("value"));
        }
        let v = match u.unit.signal(name) {
            Ok(b) => u32::from(b),
            Err(_) => u
                .unit
                .component(name)
                .map_err(|e| (NRTL_ERR_NAME, e.to_string()))?,
        };
        // SAFETY: `value` is valid for a write.
        unsafe { *value = v };
        Ok(())
    })
}

/// Drives an input port of the loadable unit (`--rom-ports`): `START`, `ROM_WE`,
/// `ROM_ADDR`, `ROM_X`, `ROM_Y`, `ROM_Z`, sampled on the following edges.
///
/// # Safety
///
/// `unit` is null or from [`nrtl_unit_new`]; `name` is null or NUL-terminated.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nrtl_set_port(
    unit: *mut NrtlUnit,
    name: *const c_char,
    value: u32,
) -> i32 {
    guard(|| {
        // SAFETY: the caller passes a unit from nrtl_unit_new or null.
        let u = unsafe { unit.as_mut() }.ok_or_else(|| null("unit"))?;
        // SAFETY: as documented.
        let name = unsafe { text(name, "name") }?;
        u.unit
            .set_port(name, value)
            .map_err(|e| (NRTL_ERR_VALUE, e.0))
    })
}

/// Whether the clocked unit is in DONE: 1 or 0 (0 for a null unit).
///
/// # Safety
///
/// `unit` is null or from [`nrtl_unit_new`].
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nrtl_is_done(unit: *const NrtlUnit) -> i32 {
    // SAFETY: the caller passes a unit from nrtl_unit_new or null.
    unsafe { unit.as_ref() }.is_some_and(|u| u.unit.is_done()) as i32
}

/// Ticks the clocked unit until DONE, at most `max_cycles` edges, and writes its result
/// to `*out` ([`NRTL_ERR_TIMEOUT`] if it is not done by then).
///
/// # Safety
///
/// `unit` is null or from [`nrtl_unit_new`]; `out` is null or valid for a write.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn nrtl_run_to_done(
    unit: *mut NrtlUnit,
    max_cycles: u64,
    out: *mut NrtlResult,
) -> i32 {
    guard(|| {
        // SAFETY: the caller passes a unit from nrtl_unit_new or null.
        let u = unsafe { unit.as_mut() }.ok_or_else(|| null("unit"))?;
        if out.is_null() {
            return Err(null("out"));
        }
        let o = u
            .unit
            .run_to_done(max_cycles)
            .map_err(|e| (NRTL_ERR_TIMEOUT, e.to_string()))?;
        // SAFETY: `out` is valid for a write.
        unsafe { *out = NrtlResult::from(&o) };
        Ok(())
    })
}

/// The units of the integer-only calls, by handle (their index).
struct Slot {
    unit: Box<NrtlUnit>,
    points: [[f32; 3]; 9],
    result: NrtlResult,
}

static SLOTS: Mutex<Vec<Slot>> = Mutex::new(Vec::new());

fn with_slot<T>(h: i32, f: impl FnOnce(&mut Slot) -> Result<T, String>) -> Result<T, String> {
    let mut slots = SLOTS
        .lock()
        .map_err(|_| "the handle table is poisoned".to_string())?;
    let n = slots.len();
    let s = usize::try_from(h)
        .ok()
        .and_then(|i| slots.get_mut(i))
        .ok_or_else(|| format!("{h} is no handle of nrtl_vhpi_new (there are {n})"))?;
    f(s)
}

/// Reports an integer call's error on standard error (a VHDL or SystemVerilog caller has
/// no string to read it from) and returns -1.
fn vhpi_error(what: &str, msg: &str) -> i32 {
    eprintln!("normal-rtl: {what}: {msg}");
    set_error(msg);
    -1
}

/// A unit of the thesis's configuration for the integer-only calls; returns its handle
/// (0, 1, ...).
#[unsafe(no_mangle)]
pub extern "C" fn nrtl_vhpi_new() -> i32 {
    let r = catch_unwind(|| -> Result<i32, String> {
        let hw = Hardware::new(&Config::default()).map_err(|e| e.0)?;
        let unit = hw.unit();
        let mut slots = SLOTS
            .lock()
            .map_err(|_| "the handle table is poisoned".to_string())?;
        slots.push(Slot {
            unit: Box::new(NrtlUnit { hw, unit }),
            points: [[0.0; 3]; 9],
            result: NrtlResult::default(),
        });
        Ok(slots.len() as i32 - 1)
    });
    match r {
        Ok(Ok(h)) => h,
        Ok(Err(e)) => vhpi_error("nrtl_vhpi_new", &e),
        Err(_) => vhpi_error("nrtl_vhpi_new", "normal-rtl panicked"),
    }
}

/// Sets point `index` (0 to 8, ROM order) of handle `h` to the binary32 words `x`, `y`,
/// `z` (as signed 32-bit integers, the VHDL `integer` of a word). Returns 0, or -1 with a
/// message on standard error.
#[unsafe(no_mangle)]
pub extern "C" fn nrtl_vhpi_point(h: i32, index: i32, x: i32, y: i32, z: i32) -> i32 {
    let r = with_slot(h, |s| {
        let i = usize::try_from(index)
            .ok()
            .filter(|&i| i < 9)
            .ok_or_else(|| format!("point index {index} is not 0 to 8"))?;
        s.points[i] = [x, y, z].map(|w| f32::from_bits(w as u32));
        Ok(0)
    });
    r.unwrap_or_else(|e| vhpi_error("nrtl_vhpi_point", &e))
}

/// Runs the untimed model of handle `h` on its nine points; returns the status code
/// (`NRTL_STATUS_*`, >= 0), or -1 with a message on standard error. The result's fields
/// are then read with [`nrtl_vhpi_result`].
#[unsafe(no_mangle)]
pub extern "C" fn nrtl_vhpi_run(h: i32) -> i32 {
    let r = catch_unwind(|| {
        with_slot(h, |s| {
            s.result = NrtlResult::from(&s.unit.hw.untimed(&s.points));
            Ok(s.result.status)
        })
    });
    match r {
        Ok(Ok(v)) => v,
        Ok(Err(e)) => vhpi_error("nrtl_vhpi_run", &e),
        Err(_) => vhpi_error("nrtl_vhpi_run", "normal-rtl panicked"),
    }
}

/// Field `field` of handle `h`'s last result: 0 NX, 1 NY, 2 NZ (binary32 bits as a signed
/// integer), 3 K, 4 N, 5 the status, 6 the cycles. An unknown field or handle gives -1 with
/// a message on standard error (-1 is also the word 0xFFFFFFFF, a NaN no run gives: the
/// unit's NaN is 0x7FC00000).
#[unsafe(no_mangle)]
pub extern "C" fn nrtl_vhpi_result(h: i32, field: i32) -> i32 {
    let r = with_slot(h, |s| {
        let r = s.result;
        Ok(match field {
            0 => r.nx as i32,
            1 => r.ny as i32,
            2 => r.nz as i32,
            3 => r.k as i32,
            4 => r.n as i32,
            5 => r.status,
            6 => i32::try_from(r.cycles).map_err(|_| format!("{} cycles do not fit", r.cycles))?,
            _ => return Err(format!("result field {field} is not 0 to 6")),
        })
    });
    r.unwrap_or_else(|e| vhpi_error("nrtl_vhpi_result", &e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn options_read_like_the_command_line() {
        let c = config_of("--n-max 64 --latency=add=3 --rom-ports --format binary16").unwrap();
        assert_eq!((c.params.n_max, c.latencies.add), (64, 3));
        assert!(c.params.rom_ports);
        assert!(config_of("n-max 64").unwrap_err().contains("--name value"));
        assert_eq!(config_of("--n-max").unwrap_err(), "--n-max needs a value");
    }
}
