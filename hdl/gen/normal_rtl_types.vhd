-- Types shared by the unit and its test benches: a ROM word and the nine words of X_ROM,
-- Y_ROM and Z_ROM (thesis 4.3.1.5), ROM order 3*row+column.

library ieee;
use ieee.std_logic_1164.all;

package normal_rtl_types is
  subtype ROM_WORD is std_logic_vector(31 downto 0);
  type ROM_ARRAY is array (0 to 8) of ROM_WORD;
end package normal_rtl_types;
