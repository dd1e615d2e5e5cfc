-- tb_recipe: the smallest complete bench of the generated unit, the recipe of
-- vectors/README.md. It runs normal_estimation (hdl/gen/) on vector V of
-- vectors/rom_vectors.vhd (its line in vectors/index.txt, from 0) and stops with a
-- failure unless DONE first reads high after edge EXPECTED_CYCLES(V) and NX, NY, NZ, K and
-- N_ITER are the model's. The unit has no status port: EXPECTED_STATUS says what the
-- outputs mean, and a too_few_points vector must give K <= 6 and the zero normal.
--
-- Cycle convention (hdl/README.md): CLOCK is '0' at time 0 and rises every 5 ns, edge n
-- at n * 5 ns; RESET is '1' from time 0 and falls at 2.5 ns, so edge 1 executes S0.

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

use work.normal_rtl_types.all;
use work.rom_vectors.all;

entity tb_recipe is
  generic (V : natural := 0);
end entity tb_recipe;

architecture sim of tb_recipe is
  signal CLOCK  : std_logic := '0';
  signal RESET  : std_logic := '1';
  signal STOP   : boolean := false;
  signal DONE   : std_logic;
  signal NX     : std_logic_vector(31 downto 0);
  signal NY     : std_logic_vector(31 downto 0);
  signal NZ     : std_logic_vector(31 downto 0);
  signal K      : std_logic_vector(3 downto 0);
  signal N_ITER : std_logic_vector(8 downto 0);

  -- The package pads names with spaces to a fixed length.
  function trim(s : string) return string is
  begin
    for i in s'range loop
      if s(i) = ' ' then
        return s(s'left to i - 1);
      end if;
    end loop;
    return s;
  end function trim;
begin

  CLOCKING : process
  begin
    wait for 5 ns;
    while not STOP loop
      CLOCK <= '1';
      wait for 2.5 ns;
      CLOCK <= '0';
      wait for 2.5 ns;
    end loop;
    wait;
  end process CLOCKING;
  RESET <= '0' after 2.5 ns;

  -- The ROM contents are generics: one instance per neighbourhood.
  NE1 : entity work.normal_estimation
    generic map (ROMx => X_ROMS(V), ROMy => Y_ROMS(V), ROMz => Z_ROMS(V))
    port map (
      CLOCK  => CLOCK,
      RESET  => RESET,
      DONE   => DONE,
      NX     => NX,
      NY     => NY,
      NZ     => NZ,
      K      => K,
      N_ITER => N_ITER);

  CHECK : process
    constant NAME : string := trim(VECTOR_NAMES(V));
    variable edges : natural := 0;
  begin
    wait until RESET = '0';
    loop
      wait until rising_edge(CLOCK);
      edges := edges + 1;
      -- Read the outputs once the edge has settled.
      wait for 1 ns;
      exit when DONE = '1';
      assert edges < EXPECTED_CYCLES(V)
        report NAME & ": DONE still low after edge " & integer'image(edges)
        severity failure;
    end loop;
    assert edges = EXPECTED_CYCLES(V)
      report NAME & ": DONE after edge " & integer'image(edges) & ", the model after "
      & integer'image(EXPECTED_CYCLES(V)) severity failure;
    assert NX = EXPECTED_NX(V) and NY = EXPECTED_NY(V) and NZ = EXPECTED_NZ(V)
      report NAME & ": N = (" & to_hstring(NX) & ", " & to_hstring(NY) & ", "
      & to_hstring(NZ) & "), the model (" & to_hstring(EXPECTED_NX(V)) & ", "
      & to_hstring(EXPECTED_NY(V)) & ", " & to_hstring(EXPECTED_NZ(V)) & ")"
      severity failure;
    assert to_integer(unsigned(K)) = EXPECTED_K(V)
      and to_integer(unsigned(N_ITER)) = EXPECTED_ITERATIONS(V)
      report NAME & ": K = " & integer'image(to_integer(unsigned(K))) & ", N_ITER = "
      & integer'image(to_integer(unsigned(N_ITER))) & ", the model "
      & integer'image(EXPECTED_K(V)) & ", " & integer'image(EXPECTED_ITERATIONS(V))
      severity failure;
    if trim(EXPECTED_STATUS(V)) = "too_few_points" then
      assert to_integer(unsigned(K)) <= 6 and unsigned(NX) = 0 and unsigned(NY) = 0
        and unsigned(NZ) = 0
        report NAME & ": too_few_points, yet K > 6 or a normal" severity failure;
    end if;
    report "tb_recipe: " & NAME & " (" & trim(EXPECTED_STATUS(V)) & ") ok, DONE after edge "
      & integer'image(edges);
    STOP <= true;
    wait;
  end process CHECK;

end architecture sim;
