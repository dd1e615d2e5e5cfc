-- Counter3, Counter4, Counter5, Counter8 (thesis 4.3.1.2): up counters of 3, 4, 5 and 8
-- bits. On a rising edge of Clk, Rst (synchronous, priority) clears the count and
-- otherwise Ld adds one, wrapping at 2^N; the count CURRENT_I drives the output I.
-- CounterN is the common body, a RegN that loads its count plus one; the four thesis-named
-- entities, which only fix N, follow it in the emitted file (src/vhdl/blocks.rs writes
-- them). A wait counter whose configured IP latency does not fit the thesis's width is
-- instantiated as a wider CounterN directly.

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity CounterN is
  generic (N : positive := 4);
  port (
    Clk : in  std_logic;
    Rst : in  std_logic;
    Ld  : in  std_logic;
    I   : out std_logic_vector(N - 1 downto 0) := (others => '0'));
end entity CounterN;

architecture rtl of CounterN is
  signal CURRENT_I : std_logic_vector(N - 1 downto 0) := (others => '0');
begin
  COUNT_REG : entity work.RegN generic map (N => N)
    port map (Clk => Clk, Rst => Rst, Ld => Ld,
              D => std_logic_vector(unsigned(CURRENT_I) + 1), Q => CURRENT_I);
  I <= CURRENT_I;
end architecture rtl;
