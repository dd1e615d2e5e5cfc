-- A VHDL bench with the Rust model as its scoreboard, called through GHDL's VHPIDIRECT
-- (the C ABI's integer-only calls, crates/capi): the loadable unit (`normal-rtl vhdl
-- --rom-ports`) runs COUNT neighbourhoods this bench draws itself, one after another
-- without RESET; for each, the model's untimed run of the same nine binary32 words gives
-- NX, NY, NZ, K, N_ITER and the cycles, which the unit must match bit for bit, DONE
-- rising that many edges after the edge that sampled START.
--
-- The neighbourhoods: noisy planes of random orientation and spacing around a random
-- centre, one in four with an outlier pushed off the plane, one in eight with all nine
-- points equal (singular). hdl/vhpi.sh builds the library and runs it.

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use ieee.math_real.all;
use ieee.float_pkg.all;

-- The model's calls (crates/capi/src/lib.rs, nrtl_vhpi_*): a handle, nine points as
-- binary32 words (as integers), a run, the result's fields.
package normal_rtl_model is
  function nrtl_vhpi_new return integer;
  attribute foreign of nrtl_vhpi_new : function is "VHPIDIRECT nrtl_vhpi_new";
  function nrtl_vhpi_point(h, index, x, y, z : integer) return integer;
  attribute foreign of nrtl_vhpi_point : function is "VHPIDIRECT nrtl_vhpi_point";
  function nrtl_vhpi_run(h : integer) return integer;
  attribute foreign of nrtl_vhpi_run : function is "VHPIDIRECT nrtl_vhpi_run";
  -- Fields: 0 NX, 1 NY, 2 NZ, 3 K, 4 N, 5 status, 6 cycles.
  function nrtl_vhpi_result(h, field : integer) return integer;
  attribute foreign of nrtl_vhpi_result : function is "VHPIDIRECT nrtl_vhpi_result";
end package normal_rtl_model;

package body normal_rtl_model is
  -- The bodies are never run: the foreign attribute binds the names to the library.
  function nrtl_vhpi_new return integer is
  begin
    assert false report "VHPIDIRECT nrtl_vhpi_new not bound" severity failure;
    return -1;
  end function;
  function nrtl_vhpi_point(h, index, x, y, z : integer) return integer is
  begin
    assert false report "VHPIDIRECT nrtl_vhpi_point not bound" severity failure;
    return -1;
  end function;
  function nrtl_vhpi_run(h : integer) return integer is
  begin
    assert false report "VHPIDIRECT nrtl_vhpi_run not bound" severity failure;
    return -1;
  end function;
  function nrtl_vhpi_result(h, field : integer) return integer is
  begin
    assert false report "VHPIDIRECT nrtl_vhpi_result not bound" severity failure;
    return -1;
  end function;
end package body normal_rtl_model;

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use ieee.math_real.all;
use ieee.float_pkg.all;

use work.normal_rtl_model.all;
use work.tb_pkg.all;

entity tb_vhpi is
  generic (COUNT : positive := 60; SEED : positive := 24);
end entity tb_vhpi;

architecture sim of tb_vhpi is
  constant PERIOD : time := 5 ns;

  signal CLOCK    : std_logic := '0';
  signal RESET    : std_logic := '1';
  signal ALL_DONE : boolean := false;
  signal ROM_WE   : std_logic := '0';
  signal ROM_ADDR : std_logic_vector(3 downto 0) := (others => '0');
  signal ROM_X    : std_logic_vector(31 downto 0) := (others => '0');
  signal ROM_Y    : std_logic_vector(31 downto 0) := (others => '0');
  signal ROM_Z    : std_logic_vector(31 downto 0) := (others => '0');
  signal START    : std_logic := '0';
  signal DONE     : std_logic;
  signal NX       : std_logic_vector(31 downto 0);
  signal NY       : std_logic_vector(31 downto 0);
  signal NZ       : std_logic_vector(31 downto 0);
  signal K        : std_logic_vector(3 downto 0);
  signal N_ITER   : std_logic_vector(8 downto 0);
begin
  CLOCK_GENERATOR : clock_until(CLOCK, ALL_DONE, PERIOD);
  RESET <= '0' after PERIOD / 2;

  NE1 : entity work.normal_estimation
    port map (
      CLOCK => CLOCK, RESET => RESET, DONE => DONE, NX => NX, NY => NY, NZ => NZ, K => K,
      N_ITER => N_ITER, ROM_WE => ROM_WE, ROM_ADDR => ROM_ADDR, ROM_X => ROM_X,
      ROM_Y => ROM_Y, ROM_Z => ROM_Z, START => START);

  BENCH : process
    type WORDS is array (0 to 8, 0 to 2) of std_logic_vector(31 downto 0);
    variable s1 : positive := SEED;
    variable s2 : positive := 7;
    variable w : WORDS;
    variable h, status, edges, failures : integer := 0;
    variable bad : boolean;

    impure function rand(lo, hi : real) return real is
      variable r : real;
    begin
      uniform(s1, s2, r);
      return lo + (hi - lo) * r;
    end function;

    function word(r : real) return std_logic_vector is
    begin
      return to_slv(to_float(r, 8, 23));
    end function;

    procedure edge is
    begin
      wait until rising_edge(CLOCK);
      edges := edges + 1;
      wait for 1 ns;
    end procedure;

    procedure expect(ok : boolean; n : natural; what : string) is
    begin
      if not ok then
        report "neighbourhood " & integer'image(n) & ": " & what severity error;
        bad := true;
      end if;
    end procedure;

    -- Neighbourhood n: a plane through a random centre spanned by two random directions.
    procedure draw(n : natural) is
      variable c, u, v, p : real_vector(0 to 2);
      variable step, noise : real;
      variable outlier : integer := -1;
    begin
      for a in 0 to 2 loop
        c(a) := rand(-3.0, 3.0);
        u(a) := rand(-1.0, 1.0);
        v(a) := rand(-1.0, 1.0);
      end loop;
      step := rand(0.02, 0.1);
      noise := rand(0.0, 0.003);
      if n mod 4 = 1 then
        outlier := integer(floor(rand(0.0, 8.99)));
      end if;
      for i in 0 to 8 loop
        for a in 0 to 2 loop
          p(a) := c(a) + step * (real(i / 3 - 1) * u(a) + real(i mod 3 - 1) * v(a))
                  + noise * rand(-1.0, 1.0);
          if i = outlier then
            p(a) := p(a) + rand(0.5, 1.5);
          end if;
          if n mod 8 = 5 then
            p(a) := c(a);
          end if;
          w(i, a) := word(p(a));
        end loop;
      end loop;
    end procedure;

    function int(v : std_logic_vector) return integer is
    begin
      return to_integer(signed(v));
    end function;

    variable start_edge, kept, iterations, cycles : integer;
    -- How many runs ended in each status (ok, too_few_points, non_finite, not_converged,
    -- singular), for the summary.
    variable seen : integer_vector(0 to 4) := (others => 0);
  begin
    h := nrtl_vhpi_new;
    assert h >= 0 report "nrtl_vhpi_new failed" severity failure;
    wait until RESET = '0';
    for n in 0 to COUNT - 1 loop
      bad := false;
      draw(n);
      -- The scoreboard: the model on the same nine words.
      for i in 0 to 8 loop
        assert nrtl_vhpi_point(h, i, int(w(i, 0)), int(w(i, 1)), int(w(i, 2))) = 0
          severity failure;
      end loop;
      status := nrtl_vhpi_run(h);
      assert status >= 0 and status <= 4 report "nrtl_vhpi_run failed" severity failure;
      seen(status) := seen(status) + 1;
      kept := nrtl_vhpi_result(h, 3);
      iterations := nrtl_vhpi_result(h, 4);
      cycles := nrtl_vhpi_result(h, 6);
      -- The unit: nine writes, a START pulse, DONE.
      for a in 0 to 8 loop
        ROM_WE <= '1';
        ROM_ADDR <= std_logic_vector(to_unsigned(a, 4));
        ROM_X <= w(a, 0);
        ROM_Y <= w(a, 1);
        ROM_Z <= w(a, 2);
        edge;
      end loop;
      ROM_WE <= '0';
      START <= '1';
      edge;
      start_edge := edges;
      START <= '0';
      expect(DONE = '0', n, "DONE high after the edge that sampled START");
      loop
        edge;
        exit when DONE = '1' or edges - start_edge > cycles;
      end loop;
      expect(DONE = '1' and edges - start_edge = cycles, n, "DONE after "
             & integer'image(edges - start_edge) & " edges, the model after "
             & integer'image(cycles));
      expect(int(NX) = nrtl_vhpi_result(h, 0), n, "NX " & to_hstring(NX));
      expect(int(NY) = nrtl_vhpi_result(h, 1), n, "NY " & to_hstring(NY));
      expect(int(NZ) = nrtl_vhpi_result(h, 2), n, "NZ " & to_hstring(NZ));
      expect(to_integer(unsigned(K)) = kept, n, "K " & integer'image(to_integer(unsigned(K)))
             & ", the model " & integer'image(kept));
      expect(to_integer(unsigned(N_ITER)) = iterations, n, "N_ITER "
             & integer'image(to_integer(unsigned(N_ITER))) & ", the model "
             & integer'image(iterations));
      if bad then
        failures := failures + 1;
      end if;
    end loop;
    report "tb_vhpi: " & integer'image(COUNT - failures) & " of " & integer'image(COUNT)
      & " neighbourhoods matched the model called through VHPIDIRECT, "
      & integer'image(failures) & " failed; statuses: ok " & integer'image(seen(0))
      & ", too_few_points " & integer'image(seen(1)) & ", non_finite " & integer'image(seen(2))
      & ", not_converged " & integer'image(seen(3)) & ", singular " & integer'image(seen(4));
    ALL_DONE <= true;
    assert failures = 0 report "tb_vhpi: FAILED" severity failure;
    wait;
  end process BENCH;
end architecture sim;
