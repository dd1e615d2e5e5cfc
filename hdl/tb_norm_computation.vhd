-- Test bench of the generated NORM_COMPUTATION block (hdl/gen/norm_computation.vhd) on
-- its own: runs every case of vectors/norm_vectors.vhd, the standalone model's results
-- (src/norm.rs), one after another, and checks NORM bit for bit and the rising edge
-- after which DONE first reads high, counted from the first edge with START high. After
-- each case START is held low for two edges (back to S0, registers cleared), as the
-- model's cases were made.
--
-- Run from the repository root: bash hdl/cosim.sh

library ieee;
use ieee.std_logic_1164.all;

use work.norm_vectors.all;
use work.tb_pkg.all;

entity tb_norm_computation is
end entity tb_norm_computation;

architecture sim of tb_norm_computation is
  constant PERIOD : time := 5 ns;
  signal CLOCK    : std_logic := '0';
  signal RESET    : std_logic := '1';
  signal START    : std_logic := '0';
  signal V1, V2, V3 : std_logic_vector(31 downto 0) := (others => '0');
  signal NORM     : std_logic_vector(31 downto 0);
  signal DONE     : std_logic;
  signal FINISHED : boolean := false;
begin

  -- Rising edges at PERIOD, 2 * PERIOD, ...: edge 1 is the first after RESET falls.
  CLOCK_GENERATOR : clock_until(CLOCK, FINISHED, PERIOD);
  RESET <= '0' after PERIOD / 2;

  NORM_COMPUTATION_1 : entity work.NORM_COMPUTATION
    port map (
      CLOCK => CLOCK,
      RESET => RESET,
      START => START,
      V1    => V1,
      V2    => V2,
      V3    => V3,
      NORM  => NORM,
      DONE  => DONE);

  CHECK : process
    variable edges : natural;
    variable failures : natural := 0;
  begin
    wait until RESET = '0';
    for c in NORM_CASES'range loop
      V1 <= NORM_CASES(c).X;
      V2 <= NORM_CASES(c).Y;
      V3 <= NORM_CASES(c).Z;
      START <= '1';
      edges := 0;
      loop
        wait until rising_edge(CLOCK);
        edges := edges + 1;
        wait for 1 ns;
        exit when DONE = '1' or edges > NORM_CASES(c).EDGES;
      end loop;
      if DONE /= '1' or edges /= NORM_CASES(c).EDGES or NORM /= NORM_CASES(c).NORM then
        report "case " & integer'image(c) & " (" & to_hstring(NORM_CASES(c).X) & ", "
          & to_hstring(NORM_CASES(c).Y) & ", " & to_hstring(NORM_CASES(c).Z) & "): NORM "
          & to_hstring(NORM) & " after edge " & integer'image(edges) & ", the model "
          & to_hstring(NORM_CASES(c).NORM) & " after edge "
          & integer'image(NORM_CASES(c).EDGES) severity error;
        failures := failures + 1;
      end if;
      START <= '0';
      wait until rising_edge(CLOCK);
      wait until rising_edge(CLOCK);
      wait for 1 ns;
    end loop;
    report "tb_norm_computation: " & integer'image(NORM_CASE_COUNT - failures) & " of "
      & integer'image(NORM_CASE_COUNT) & " cases matched the model, "
      & integer'image(failures) & " failed";
    FINISHED <= true;
    assert failures = 0 report "tb_norm_computation: FAILED" severity failure;
    wait;
  end process CHECK;

end architecture sim;
