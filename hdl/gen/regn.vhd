-- RegN (thesis 4.3.1.1): an N-bit register. On a rising edge of Clk, Rst (synchronous,
-- priority) clears it and otherwise Ld stores D. It powers up cleared, as the model's
-- registers do, so that a waveform holds no undefined words before S0 has run. The other
-- blocks' outputs start at zero too: a port without a default drives 'U' until its first
-- assignment, and numeric_std warns of the metavalue at 0 ms where it is read.

library ieee;
use ieee.std_logic_1164.all;

entity RegN is
  generic (N : positive := 32);
  port (
    Clk : in  std_logic;
    Rst : in  std_logic;
    Ld  : in  std_logic;
    D   : in  std_logic_vector(N - 1 downto 0);
    Q   : out std_logic_vector(N - 1 downto 0) := (others => '0'));
end entity RegN;

architecture rtl of RegN is
begin
  process (Clk)
  begin
    if rising_edge(Clk) then
      if Rst = '1' then
        Q <= (others => '0');
      elsif Ld = '1' then
        Q <= D;
      end if;
    end if;
  end process;
end architecture rtl;
