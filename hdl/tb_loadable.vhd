-- Co-simulation test bench of the loadable unit (`normal-rtl vhdl --rom-ports`): one
-- instance of normal_estimation runs the test vectors FIRST to LAST of
-- vectors/rom_vectors.vhd one after another, with no RESET between them, as a system
-- would use it. For each vector it writes the nine words of ROMx, ROMy and ROMz through
-- ROM_WE, ROM_ADDR, ROM_X, ROM_Y, ROM_Z (nine edges), raises START for one edge, and
-- checks against the model's expected results: DONE low after the edge that sampled
-- START, DONE first high after edge CYCLES counted from that edge (the model's
-- cycles.total, the same as the generics unit's), NX, NY, NZ bit for bit, K and N_ITER;
-- and, while the next vector is written, that DONE and the outputs hold.
--
-- Timing: the clock of tb_pkg (edge n at n * 5 ns, RESET falling at 2.5 ns); the bench
-- drives its inputs 1 ns after a rising edge, for the next one.
--
-- Run from the repository root: bash hdl/cosim.sh

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

use work.normal_rtl_types.all;
use work.rom_vectors.all;
use work.tb_pkg.all;

entity tb_loadable is
  generic (
    FIRST : natural := 0;
    -- The last vector to run; a negative value means the last of the package.
    LAST  : integer := -1);
end entity tb_loadable;

architecture sim of tb_loadable is

  constant PERIOD : time := 5 ns;

  function last_vector return natural is
  begin
    if LAST < 0 then
      return VECTOR_COUNT - 1;
    end if;
    return LAST;
  end function last_vector;

  constant LAST_V : natural := last_vector;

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
      CLOCK    => CLOCK,
      RESET    => RESET,
      DONE     => DONE,
      NX       => NX,
      NY       => NY,
      NZ       => NZ,
      K        => K,
      N_ITER   => N_ITER,
      ROM_WE   => ROM_WE,
      ROM_ADDR => ROM_ADDR,
      ROM_X    => ROM_X,
      ROM_Y    => ROM_Y,
      ROM_Z    => ROM_Z,
      START    => START);

  DRIVE : process
    variable edges : natural := 0;
    variable start_edge : natural := 0;
    variable bad : boolean := false;
    variable failures : natural := 0;

    -- One rising edge, then 1 ns for the outputs to settle and the inputs to change.
    procedure edge is
    begin
      wait until rising_edge(CLOCK);
      edges := edges + 1;
      wait for 1 ns;
    end procedure edge;

    procedure expect(ok : boolean; name : string; what : string) is
    begin
      if not ok then
        report name & ": " & what severity error;
        bad := true;
      end if;
    end procedure expect;

    -- The outputs are vector i's expected results.
    procedure outputs_are(i : natural; name : string; moment : string) is
    begin
      expect(NX = EXPECTED_NX(i), name, moment & "NX " & to_hstring(NX) & ", the model "
             & to_hstring(EXPECTED_NX(i)));
      expect(NY = EXPECTED_NY(i), name, moment & "NY " & to_hstring(NY) & ", the model "
             & to_hstring(EXPECTED_NY(i)));
      expect(NZ = EXPECTED_NZ(i), name, moment & "NZ " & to_hstring(NZ) & ", the model "
             & to_hstring(EXPECTED_NZ(i)));
      expect(to_integer(unsigned(K)) = EXPECTED_K(i), name, moment & "K "
             & integer'image(to_integer(unsigned(K))) & ", the model "
             & integer'image(EXPECTED_K(i)));
      expect(to_integer(unsigned(N_ITER)) = EXPECTED_ITERATIONS(i), name, moment & "N_ITER "
             & integer'image(to_integer(unsigned(N_ITER))) & ", the model "
             & integer'image(EXPECTED_ITERATIONS(i)));
    end procedure outputs_are;

  begin
    wait until RESET = '0';
    for i in FIRST to LAST_V loop
      bad := false;
      -- Write the nine words of each ROM, one address an edge.
      for a in 0 to 8 loop
        ROM_WE   <= '1';
        ROM_ADDR <= std_logic_vector(to_unsigned(a, 4));
        ROM_X    <= X_ROMS(i)(a);
        ROM_Y    <= Y_ROMS(i)(a);
        ROM_Z    <= Z_ROMS(i)(a);
        edge;
        if i > FIRST then
          -- The previous run's results hold while the next neighbourhood is written.
          expect(DONE = '1', trimmed(VECTOR_NAMES(i - 1)),
                 "DONE low while the next vector is written");
          outputs_are(i - 1, trimmed(VECTOR_NAMES(i - 1)), "while the next is written: ");
        else
          expect(DONE = '0', trimmed(VECTOR_NAMES(i)), "DONE high before the first START");
        end if;
      end loop;
      ROM_WE <= '0';
      START  <= '1';
      edge;
      start_edge := edges;
      START <= '0';
      expect(DONE = '0', trimmed(VECTOR_NAMES(i)), "DONE still high after the edge that sampled START");
      loop
        edge;
        exit when DONE = '1';
        if edges - start_edge > EXPECTED_CYCLES(i) then
          expect(false, trimmed(VECTOR_NAMES(i)), "DONE still low "
                 & integer'image(edges - start_edge) & " edges after START, expected high after "
                 & integer'image(EXPECTED_CYCLES(i)));
          exit;
        end if;
      end loop;
      if DONE = '1' then
        expect(edges - start_edge = EXPECTED_CYCLES(i), trimmed(VECTOR_NAMES(i)),
               "DONE high " & integer'image(edges - start_edge)
               & " edges after START, the model after " & integer'image(EXPECTED_CYCLES(i)));
      end if;
      outputs_are(i, trimmed(VECTOR_NAMES(i)), "");
      if not bad then
        report trimmed(VECTOR_NAMES(i)) & ": ok, DONE " & integer'image(edges - start_edge)
          & " edges after START (edge " & integer'image(start_edge) & ")";
      else
        failures := failures + 1;
      end if;
    end loop;
    -- The last run's results hold too.
    for hold in 1 to 2 loop
      edge;
      outputs_are(LAST_V, trimmed(VECTOR_NAMES(LAST_V)), "after DONE: ");
    end loop;
    report "tb_loadable: " & integer'image(LAST_V - FIRST + 1 - failures) & " of "
      & integer'image(LAST_V - FIRST + 1) & " vectors matched the model, "
      & integer'image(failures) & " failed, at " & time'image(now);
    ALL_DONE <= true;
    assert failures = 0 report "tb_loadable: FAILED" severity failure;
    wait;
  end process DRIVE;

end architecture sim;
