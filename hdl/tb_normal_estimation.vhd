-- Co-simulation test bench of the generated unit (hdl/gen/normal_estimation.vhd): runs
-- normal_estimation on the test vectors FIRST to LAST of vectors/rom_vectors.vhd (every
-- vector by default, the thesis's regions among them), one instance per vector, all on
-- one clock, and checks each against the model's expected results: NX, NY, NZ bit for
-- bit, K, N_ITER, and the rising edge after which DONE first reads high, which must be
-- edge CYCLES (the model's cycles.total) counting from edge 1, the first rising edge
-- after RESET falls. DONE and the outputs must then hold for two more edges.
--
-- Timing (the model's VCD has the same): CLOCK is '0' at time 0 and rises every 5 ns,
-- edge n at n * 5 ns; RESET is '1' from time 0 and falls at 2.5 ns. Each instance's
-- clock stops once its vector is checked.
--
-- Run from the repository root: bash hdl/cosim.sh

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

use work.normal_rtl_types.all;
use work.rom_vectors.all;
use work.tb_pkg.all;

entity tb_normal_estimation is
  generic (
    FIRST : natural := 0;
    -- The last vector to run; a negative value means the last of the package.
    LAST  : integer := -1);
end entity tb_normal_estimation;

architecture sim of tb_normal_estimation is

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
  signal FINISHED : std_logic_vector(FIRST to LAST_V) := (others => '0');
  signal FAILED   : std_logic_vector(FIRST to LAST_V) := (others => '0');
  signal ALL_DONE : boolean := false;

begin

  -- Rising edges at PERIOD, 2 * PERIOD, ...: edge 1 is the first after RESET falls.
  CLOCK_GENERATOR : clock_until(CLOCK, ALL_DONE, PERIOD);
  RESET <= '0' after PERIOD / 2;

  VECTORS : for i in FIRST to LAST_V generate
    signal RUNNING : boolean := true;
    signal CLK     : std_logic;
    signal DONE    : std_logic;
    signal NX      : std_logic_vector(31 downto 0);
    signal NY      : std_logic_vector(31 downto 0);
    signal NZ      : std_logic_vector(31 downto 0);
    signal K       : std_logic_vector(3 downto 0);
    signal N_ITER  : std_logic_vector(8 downto 0);
  begin
    CLK <= CLOCK when RUNNING else '0';

    NE1 : entity work.normal_estimation
      generic map (ROMx => X_ROMS(i), ROMy => Y_ROMS(i), ROMz => Z_ROMS(i))
      port map (
        CLOCK  => CLK,
        RESET  => RESET,
        DONE   => DONE,
        NX     => NX,
        NY     => NY,
        NZ     => NZ,
        K      => K,
        N_ITER => N_ITER);

    CHECK : process
      constant NAME : string := trimmed(VECTOR_NAMES(i));
      variable edges : natural := 0;
      variable bad : boolean := false;

      procedure expect(ok : boolean; what : string) is
      begin
        if not ok then
          report NAME & ": " & what severity error;
          bad := true;
        end if;
      end procedure expect;

    begin
      wait until RESET = '0';
      loop
        wait until rising_edge(CLOCK);
        edges := edges + 1;
        -- Read the outputs once the edge has settled.
        wait for 1 ns;
        exit when DONE = '1';
        if edges > EXPECTED_CYCLES(i) then
          expect(false, "DONE still low after edge " & integer'image(edges)
                 & ", expected it high after edge " & integer'image(EXPECTED_CYCLES(i)));
          exit;
        end if;
      end loop;
      if DONE = '1' then
        expect(edges = EXPECTED_CYCLES(i), "DONE high after edge " & integer'image(edges)
               & ", the model after edge " & integer'image(EXPECTED_CYCLES(i)));
      end if;
      for hold in 0 to 2 loop
        expect(NX = EXPECTED_NX(i), "NX " & to_hstring(NX) & ", the model "
               & to_hstring(EXPECTED_NX(i)));
        expect(NY = EXPECTED_NY(i), "NY " & to_hstring(NY) & ", the model "
               & to_hstring(EXPECTED_NY(i)));
        expect(NZ = EXPECTED_NZ(i), "NZ " & to_hstring(NZ) & ", the model "
               & to_hstring(EXPECTED_NZ(i)));
        expect(to_integer(unsigned(K)) = EXPECTED_K(i), "K "
               & integer'image(to_integer(unsigned(K))) & ", the model "
               & integer'image(EXPECTED_K(i)));
        expect(to_integer(unsigned(N_ITER)) = EXPECTED_ITERATIONS(i), "N_ITER "
               & integer'image(to_integer(unsigned(N_ITER))) & ", the model "
               & integer'image(EXPECTED_ITERATIONS(i)));
        expect(DONE = '1', "DONE low " & integer'image(hold) & " edges after it rose");
        exit when bad or hold = 2;
        wait until rising_edge(CLOCK);
        wait for 1 ns;
      end loop;
      if not bad then
        report NAME & ": ok, DONE after edge " & integer'image(edges) & ", N = ("
          & to_hstring(NX) & ", " & to_hstring(NY) & ", " & to_hstring(NZ) & "), K = "
          & integer'image(to_integer(unsigned(K))) & ", N_ITER = "
          & integer'image(to_integer(unsigned(N_ITER)));
      end if;
      RUNNING <= false;
      if bad then
        FAILED(i) <= '1';
      end if;
      FINISHED(i) <= '1';
      wait;
    end process CHECK;
  end generate VECTORS;

  SUMMARY : process
    variable failures : natural := 0;
  begin
    wait until FINISHED = (FINISHED'range => '1');
    for i in FAILED'range loop
      if FAILED(i) = '1' then
        failures := failures + 1;
      end if;
    end loop;
    report "tb_normal_estimation: " & integer'image(FINISHED'length - failures) & " of "
      & integer'image(FINISHED'length) & " vectors matched the model, "
      & integer'image(failures) & " failed, at " & time'image(now);
    ALL_DONE <= true;
    assert failures = 0 report "tb_normal_estimation: FAILED" severity failure;
    wait;
  end process SUMMARY;

end architecture sim;
