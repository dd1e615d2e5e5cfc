// A small SystemVerilog bench that calls the Rust model through DPI-C (it does not
// simulate the unit): a horizontal 3 x 3 grid of spacing 0.125 m at z = 0.5 (thesis 5.2.1's
// region 1 has the same shape) as a transaction and clock by clock, and an error. Built and
// run by crates/capi/sv/dpi.sh. The words are written as binary32 bits: Verilator has no
// shortreal (it promotes one to real, and $shortrealtobits gives 64 bits).
module tb_dpi;
  `include "normal_rtl_dpi.svh"

  int failures = 0;
  task automatic check(bit ok, string what);
    if (!ok) begin
      $display("tb_dpi: failed: %s", what);
      failures++;
    end
  endtask

  initial begin
    // 0, 0.125, 0.25 and 0.5 as binary32.
    int unsigned c[3] = '{32'h0000_0000, 32'h3E00_0000, 32'h3E80_0000};
    int unsigned w[27];
    chandle unit, bad;
    int h, status, rc, cycles;
    int unsigned xc, nz, load;
    for (int i = 0; i < 9; i++) begin
      w[3 * i] = c[i / 3];
      w[3 * i + 1] = c[i % 3];
      w[3 * i + 2] = 32'h3F00_0000;
    end
    // The transaction.
    h = nrtl_vhpi_new();
    check(h >= 0, "nrtl_vhpi_new");
    for (int i = 0; i < 9; i++)
      check(nrtl_vhpi_point(h, i, w[3 * i], w[3 * i + 1], w[3 * i + 2]) == 0, "nrtl_vhpi_point");
    status = nrtl_vhpi_run(h);
    check(status == 0, "status ok");
    check(nrtl_status_name(status) == "ok", "the status's name");
    check(nrtl_vhpi_result(h, 3) == 9, "K = 9: every point within d_THR");
    // A horizontal plane: NZ = +-1 (0x3F800000 with either sign) to within a few ulps.
    nz = nrtl_vhpi_result(h, 2) & 32'h7FFF_FFFF;
    check(nz > 32'h3F7F_FFC0 && nz < 32'h3F80_0040, "NZ = +-1 for a horizontal plane");
    cycles = nrtl_vhpi_result(h, 6);
    // Clock by clock, the loadable unit: nine writes, START, then the centroid is
    // registered on the 104th edge after START (thesis 5.3).
    check(nrtl_unit_new("--rom-ports", unit) == 0, "nrtl_unit_new");
    check(nrtl_reset(unit) == 0, "nrtl_reset");
    check(nrtl_set_port(unit, "ROM_WE", 1) == 0, "ROM_WE");
    for (int i = 0; i < 9; i++) begin
      check(nrtl_set_port(unit, "ROM_ADDR", i) == 0, "ROM_ADDR");
      check(nrtl_set_port(unit, "ROM_X", w[3 * i]) == 0, "ROM_X");
      check(nrtl_set_port(unit, "ROM_Y", w[3 * i + 1]) == 0, "ROM_Y");
      check(nrtl_set_port(unit, "ROM_Z", w[3 * i + 2]) == 0, "ROM_Z");
      check(nrtl_tick(unit, 1) == 0, "nrtl_tick");
    end
    // One call a statement: with Verilator 5.006, the second call of
    // `a(..) == 0 && b(..) == 0` did not take effect.
    check(nrtl_set_port(unit, "ROM_WE", 0) == 0, "ROM_WE");
    check(nrtl_set_port(unit, "START", 1) == 0, "START");
    check(nrtl_tick(unit, 1) == 0, "the START edge");
    check(nrtl_set_port(unit, "START", 0) == 0, "START");
    check(nrtl_tick(unit, 104) == 0, "nrtl_tick");
    check(nrtl_read(unit, "XC", xc) == 0, "nrtl_read XC");
    // The mean of x, 0.125: 1.125 x CONSTANT_1 (1/9 in binary32) rounds to it exactly.
    check(xc == 32'h3E00_0000, "XC = the mean of x");
    rc = nrtl_read(unit, "LOAD_XC", load);
    check(rc == 0 && load == 0, "LOAD_XC low after edge 104");
    check(nrtl_tick(unit, 64'(cycles) - 105) == 0, "nrtl_tick");
    check(nrtl_is_done(unit) == 0, "not DONE one edge early");
    check(nrtl_tick(unit, 1) == 0, "nrtl_tick");
    check(nrtl_is_done(unit) == 1, "DONE after the model's cycles, counted from START");
    rc = nrtl_read(unit, "NZ", nz);
    check(rc == 0 && nz == nrtl_vhpi_result(h, 2), "NZ as the transaction's");
    // An error: a code and a message.
    rc = nrtl_unit_new("--n-maks 64", bad);
    check(rc == 2, "NRTL_ERR_CONFIG");
    $display("tb_dpi: the expected error: %s", nrtl_last_error());
    nrtl_unit_free(unit);
    if (failures == 0) $display("tb_dpi: every check passed");
    else $display("tb_dpi: %0d checks failed", failures);
    $finish;
  end
endmodule
