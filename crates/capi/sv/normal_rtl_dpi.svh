// The DPI-C import lines of the normal-rtl C ABI (crates/capi/include/normal_rtl.h) for
// SystemVerilog benches: ModelSim, Questa, Verilator. Include it inside a module or
// package and link libnormal_rtl_capi (docs/verification.md, "SystemVerilog DPI-C").
// Checked by crates/capi/sv/dpi.sh with Verilator.

// A configured unit by handle ("" the thesis's configuration, or the command line's unit
// options, e.g. "--n-max 64 --rom-ports"); every call returns 0 (NRTL_OK) or an error code,
// whose message nrtl_last_error returns.
import "DPI-C" function int nrtl_unit_new(input string options, output chandle unit);
import "DPI-C" function void nrtl_unit_free(input chandle unit);
import "DPI-C" function string nrtl_last_error();
import "DPI-C" function string nrtl_status_name(input int status);
// Stepping: RESET, clock edges, a thesis-named block's value, the loadable unit's ports
// (the points go in as binary32 words through ROM_WE, ROM_ADDR, ROM_X, ROM_Y, ROM_Z: only
// integers cross, since Verilator passes a shortreal as a double), DONE.
import "DPI-C" function int nrtl_reset(input chandle unit);
import "DPI-C" function int nrtl_tick(input chandle unit, input longint unsigned edges);
import "DPI-C" function int nrtl_read(input chandle unit, input string name,
                                      output int unsigned value);
import "DPI-C" function int nrtl_set_port(input chandle unit, input string name,
                                          input int unsigned value);
import "DPI-C" function int nrtl_is_done(input chandle unit);
// The transaction, integer calls (handle, nine points as binary32 words, a run that
// returns the status, fields 0 NX, 1 NY, 2 NZ, 3 K, 4 N, 5 status, 6 cycles).
import "DPI-C" function int nrtl_vhpi_new();
import "DPI-C" function int nrtl_vhpi_point(input int h, input int index, input int x,
                                            input int y, input int z);
import "DPI-C" function int nrtl_vhpi_run(input int h);
import "DPI-C" function int nrtl_vhpi_result(input int h, input int field);
