-- fp_pipe: the pipeline of every core model, normal-rtl's IpCore: LATENCY stages of WIDTH
-- bits that advance together on a rising edge of clk with en = '1', q the oldest; with
-- en = '0' nothing moves and q holds; areset (asynchronous, active high) clears every
-- stage, so q reads 0 at once. d is sampled on the enabled edge, as the core samples its
-- operands.

library ieee;
use ieee.std_logic_1164.all;

entity fp_pipe is
    generic (
        LATENCY : positive;
        WIDTH   : positive
    );
    port (
        clk    : in  std_logic;
        areset : in  std_logic;
        en     : in  std_logic;
        d      : in  std_logic_vector(WIDTH - 1 downto 0);
        q      : out std_logic_vector(WIDTH - 1 downto 0) := (others => '0')
    );
end entity;

architecture behavioural of fp_pipe is
    type stage_array is array (1 to LATENCY) of std_logic_vector(WIDTH - 1 downto 0);
    -- Registers power up cleared, as after areset (IpCore::new).
    signal stages : stage_array := (others => (others => '0'));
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
                stages(1) <= d;
            end if;
        end if;
    end process;
    q <= stages(LATENCY);
end architecture;
