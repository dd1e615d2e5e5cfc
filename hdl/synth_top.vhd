-- synth_top: normal_estimation with region 1's ROM contents (vectors/rom_vectors.vhd), a
-- top entity without generics for synthesis (hdl/synth.sh).
library ieee;
use ieee.std_logic_1164.all;
use work.normal_rtl_types.all;
use work.rom_vectors.all;

entity synth_top is
  port (
    CLOCK  : in  std_logic;
    RESET  : in  std_logic;
    DONE   : out std_logic;
    NX     : out std_logic_vector(31 downto 0);
    NY     : out std_logic_vector(31 downto 0);
    NZ     : out std_logic_vector(31 downto 0);
    K      : out std_logic_vector(3 downto 0);
    N_ITER : out std_logic_vector(8 downto 0)
  );
end entity synth_top;

architecture structure of synth_top is
begin
  NE1 : entity work.normal_estimation
    generic map (ROMx => X_ROM_region_1, ROMy => Y_ROM_region_1, ROMz => Z_ROM_region_1)
    port map (CLOCK => CLOCK, RESET => RESET, DONE => DONE, NX => NX, NY => NY, NZ => NZ,
              K => K, N_ITER => N_ITER);
end architecture structure;
