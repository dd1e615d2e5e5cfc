-- X_ROM, Y_ROM, Z_ROM (thesis 4.3.1.5): nine 32-bit words, the constant ROMx, ROMy or
-- ROMz, read at the 4-bit Address. The constants are generics, so that one entity serves
-- every neighbourhood of a test bench. Addresses 9 to 15 lie outside the array and read
-- as zero (the unit never uses them: I_CNT stops at 9 and the state that sees I_EQS_9
-- does not read the word). ROM9 is the common body, its words the generic WORDS; the
-- three thesis-named entities, which pass their constant on as WORDS, follow it in the
-- emitted file (src/vhdl/blocks.rs writes them).

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.normal_rtl_types.all;

entity ROM9 is
  generic (WORDS : ROM_ARRAY);
  port (
    Address : in  std_logic_vector(3 downto 0);
    Q       : out ROM_WORD := (others => '0'));
end entity ROM9;

architecture rtl of ROM9 is
begin
  Q <= WORDS(to_integer(unsigned(Address))) when unsigned(Address) <= 8
       else (others => '0');
end architecture rtl;

-- ROM9_PORTS: a ROM made a memory (--rom-ports, beyond the thesis), the same nine words
-- read the same way at Address, written on a rising edge of Clk while We is high: the
-- word at WAddress takes D (addresses 9 to 15 write nothing). A read on that edge sees
-- the old word. RESET does not clear it; the words start at zero.

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;
use work.normal_rtl_types.all;

entity ROM9_PORTS is
  port (
    Clk      : in  std_logic;
    We       : in  std_logic;
    WAddress : in  std_logic_vector(3 downto 0);
    D        : in  ROM_WORD;
    Address  : in  std_logic_vector(3 downto 0);
    Q        : out ROM_WORD := (others => '0'));
end entity ROM9_PORTS;

architecture rtl of ROM9_PORTS is
  signal WORDS : ROM_ARRAY := (others => (others => '0'));
begin
  WRITE_PORT : process (Clk)
  begin
    if rising_edge(Clk) then
      if We = '1' and unsigned(WAddress) <= 8 then
        WORDS(to_integer(unsigned(WAddress))) <= D;
      end if;
    end if;
  end process WRITE_PORT;
  Q <= WORDS(to_integer(unsigned(Address))) when unsigned(Address) <= 8
       else (others => '0');
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use work.normal_rtl_types.all;

entity X_ROM is
  generic (ROMx : ROM_ARRAY);
  port (
    Address : in  std_logic_vector(3 downto 0);
    Q       : out ROM_WORD := (others => '0'));
end entity X_ROM;

architecture rtl of X_ROM is
begin
  ROM : entity work.ROM9 generic map (WORDS => ROMx) port map (Address, Q);
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use work.normal_rtl_types.all;

entity Y_ROM is
  generic (ROMy : ROM_ARRAY);
  port (
    Address : in  std_logic_vector(3 downto 0);
    Q       : out ROM_WORD := (others => '0'));
end entity Y_ROM;

architecture rtl of Y_ROM is
begin
  ROM : entity work.ROM9 generic map (WORDS => ROMy) port map (Address, Q);
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use work.normal_rtl_types.all;

entity Z_ROM is
  generic (ROMz : ROM_ARRAY);
  port (
    Address : in  std_logic_vector(3 downto 0);
    Q       : out ROM_WORD := (others => '0'));
end entity Z_ROM;

architecture rtl of Z_ROM is
begin
  ROM : entity work.ROM9 generic map (WORDS => ROMz) port map (Address, Q);
end architecture rtl;
