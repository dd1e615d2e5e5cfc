-- Multiplexers (thesis 4.3.1.4). MUX_2TO1 gives D1 when SEL is '0' and D2 when it is
-- '1', on N bits; MUX_4TO1 gives D1 to D4 for SEL = "00" to "11". The thesis's
-- MUX_2TO1_1BIT is not here: no part of the unit uses it.

library ieee;
use ieee.std_logic_1164.all;

entity MUX_2TO1 is
  generic (N : positive := 32);
  port (
    SEL : in  std_logic;
    D1  : in  std_logic_vector(N - 1 downto 0);
    D2  : in  std_logic_vector(N - 1 downto 0);
    Q   : out std_logic_vector(N - 1 downto 0) := (others => '0'));
end entity MUX_2TO1;

architecture rtl of MUX_2TO1 is
begin
  Q <= D2 when SEL = '1' else D1;
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;

entity MUX_4TO1 is
  generic (N : positive := 32);
  port (
    SEL : in  std_logic_vector(1 downto 0);
    D1  : in  std_logic_vector(N - 1 downto 0);
    D2  : in  std_logic_vector(N - 1 downto 0);
    D3  : in  std_logic_vector(N - 1 downto 0);
    D4  : in  std_logic_vector(N - 1 downto 0);
    Q   : out std_logic_vector(N - 1 downto 0) := (others => '0'));
end entity MUX_4TO1;

architecture rtl of MUX_4TO1 is
begin
  with SEL select Q <=
    D1 when "00",
    D2 when "01",
    D3 when "10",
    D4 when others;
end architecture rtl;
