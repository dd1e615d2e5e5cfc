-- fp_sub: the ALTERA_FP_FUNCTIONS subtractor (a - b), binary32.
-- A behavioural model for simulation: in Quartus, the ALTERA_FP_FUNCTIONS core generated
-- under this entity name with the same ports (and the same latency) replaces this file.
--
-- The arithmetic is fp_pkg's (fp32_sub, bit-exact with normal-rtl's Arith::op); the timing
-- is normal-rtl's IpCore: LATENCY stages that advance together on a rising edge of clk
-- with en = '1', q the oldest; with en = '0' nothing moves and q holds; areset
-- (asynchronous, active high) clears every stage, so q reads 0 at once.

library ieee;
use ieee.std_logic_1164.all;
use work.fp_pkg.all;

entity fp_sub is
    generic (LATENCY : positive);
    port (
        clk    : in  std_logic;
        areset : in  std_logic;
        en     : in  std_logic;
        a      : in  std_logic_vector(31 downto 0);
        b      : in  std_logic_vector(31 downto 0);
        q      : out std_logic_vector(31 downto 0)
    );
end entity;

architecture behavioural of fp_sub is
    -- Registers power up cleared, as after areset (IpCore::new).
    signal stages : fp_word_array(1 to LATENCY) := (others => (others => '0'));
begin
    process (clk, areset)
    begin
        if areset = '1' then
            stages <= (others => (others => '0'));
        elsif rising_edge(clk) then
            if en = '1' then
                for i in LATENCY downto 2 loop
                    stages(i) <= stages(i - 1);
                end loop;
                stages(1) <= fp32_sub(a, b);
            end if;
        end if;
    end process;
    q <= stages(LATENCY);
end architecture;
