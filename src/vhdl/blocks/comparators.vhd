-- Comparators (thesis 4.3.1.3). CMP_<K> compares an input D of N bits with the constant
-- K: D_EQS_<K> is '1' when they are equal. CMP_GT_6 tells whether a 4-bit input is
-- greater than six. CMP_EQ is the equality comparator for a constant the thesis has no
-- CMP_<K> for (an IP latency of another configuration). The thesis's CMP_1_D8BIT is not
-- here: no part of the unit uses it.

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity CMP_EQ is
  generic (N : positive := 8; K : natural := 0);
  port (
    D     : in  std_logic_vector(N - 1 downto 0);
    D_EQS : out std_logic := '0');
end entity CMP_EQ;

architecture rtl of CMP_EQ is
begin
  D_EQS <= '1' when unsigned(D) = K else '0';
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity CMP_0 is
  generic (N : positive := 8);
  port (
    D       : in  std_logic_vector(N - 1 downto 0);
    D_EQS_0 : out std_logic := '0');
end entity CMP_0;

architecture rtl of CMP_0 is
begin
  D_EQS_0 <= '1' when unsigned(D) = 0 else '0';
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity CMP_1 is
  generic (N : positive := 8);
  port (
    D       : in  std_logic_vector(N - 1 downto 0);
    D_EQS_1 : out std_logic := '0');
end entity CMP_1;

architecture rtl of CMP_1 is
begin
  D_EQS_1 <= '1' when unsigned(D) = 1 else '0';
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity CMP_2 is
  generic (N : positive := 8);
  port (
    D       : in  std_logic_vector(N - 1 downto 0);
    D_EQS_2 : out std_logic := '0');
end entity CMP_2;

architecture rtl of CMP_2 is
begin
  D_EQS_2 <= '1' when unsigned(D) = 2 else '0';
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity CMP_7 is
  generic (N : positive := 8);
  port (
    D       : in  std_logic_vector(N - 1 downto 0);
    D_EQS_7 : out std_logic := '0');
end entity CMP_7;

architecture rtl of CMP_7 is
begin
  D_EQS_7 <= '1' when unsigned(D) = 7 else '0';
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity CMP_8 is
  generic (N : positive := 8);
  port (
    D       : in  std_logic_vector(N - 1 downto 0);
    D_EQS_8 : out std_logic := '0');
end entity CMP_8;

architecture rtl of CMP_8 is
begin
  D_EQS_8 <= '1' when unsigned(D) = 8 else '0';
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity CMP_9 is
  generic (N : positive := 8);
  port (
    D       : in  std_logic_vector(N - 1 downto 0);
    D_EQS_9 : out std_logic := '0');
end entity CMP_9;

architecture rtl of CMP_9 is
begin
  D_EQS_9 <= '1' when unsigned(D) = 9 else '0';
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity CMP_10 is
  generic (N : positive := 8);
  port (
    D       : in  std_logic_vector(N - 1 downto 0);
    D_EQS_10 : out std_logic := '0');
end entity CMP_10;

architecture rtl of CMP_10 is
begin
  D_EQS_10 <= '1' when unsigned(D) = 10 else '0';
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity CMP_16 is
  generic (N : positive := 8);
  port (
    D       : in  std_logic_vector(N - 1 downto 0);
    D_EQS_16 : out std_logic := '0');
end entity CMP_16;

architecture rtl of CMP_16 is
begin
  D_EQS_16 <= '1' when unsigned(D) = 16 else '0';
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity CMP_255 is
  generic (N : positive := 8);
  port (
    D       : in  std_logic_vector(N - 1 downto 0);
    D_EQS_255 : out std_logic := '0');
end entity CMP_255;

architecture rtl of CMP_255 is
begin
  D_EQS_255 <= '1' when unsigned(D) = 255 else '0';
end architecture rtl;

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

entity CMP_GT_6 is
  port (
    D      : in  std_logic_vector(3 downto 0);
    D_GT_6 : out std_logic := '0');
end entity CMP_GT_6;

architecture rtl of CMP_GT_6 is
begin
  D_GT_6 <= '1' when unsigned(D) > 6 else '0';
end architecture rtl;
