-- CHANGE_K (thesis 4.3.1.6): the point count k of 7, 8 or 9 on 4 bits (D_4) as a binary32
-- word (D_16). Every other input gives +0.0, as the model's `others` choice does: the unit
-- reads it only when K_GT_6.

library ieee;
use ieee.std_logic_1164.all;

entity CHANGE_K is
  port (
    D_4  : in  std_logic_vector(3 downto 0);
    D_16 : out std_logic_vector(31 downto 0) := (others => '0'));
end entity CHANGE_K;

architecture rtl of CHANGE_K is
begin
  with D_4 select D_16 <=
    x"40E00000" when "0111",
    x"41000000" when "1000",
    x"41100000" when "1001",
    x"00000000" when others;
end architecture rtl;
