-- fp_abs: the ALTERA_FP_FUNCTIONS absolute value (|a|), binary32.
-- Generated from the core list of src/vhdl/cores.rs; do not edit. Rewritten by
--   cargo xtask regen
-- A behavioural model for simulation: in Quartus, the ALTERA_FP_FUNCTIONS core generated
-- under this entity name with the same ports (and the same latency) replaces this file.
--
-- The arithmetic is fp_pkg's (fp32_abs, bit-exact with normal-rtl's Arith::op), the
-- timing fp_pipe's (normal-rtl's IpCore): the result enters a LATENCY-stage pipeline on
-- each rising edge of clk with en = '1'; areset clears it.

library ieee;
use ieee.std_logic_1164.all;
use work.fp_pkg.all;

entity fp_abs is
    generic (LATENCY : positive);
    port (
        clk    : in  std_logic;
        areset : in  std_logic;
        en     : in  std_logic;
        a      : in  std_logic_vector(31 downto 0);
        q      : out std_logic_vector(31 downto 0) := (others => '0')
    );
end entity;

architecture behavioural of fp_abs is
begin
    pipe : entity work.fp_pipe
        generic map (LATENCY => LATENCY, WIDTH => 32)
        port map (clk => clk, areset => areset, en => en, d => fp32_abs(a), q => q);
end architecture;
