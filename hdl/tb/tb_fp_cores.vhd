-- tb_fp_cores: every core model of hdl/cores/ at the thesis's latency (4.3.2,
-- normal_rtl::ip::thesis_latency), each driven and checked by an fp_core_check
-- (fp_core_check.vhd), all on one clock, which stops when every check is done.
-- hdl/run_cores.sh runs it.
-- Generated from the core list of src/vhdl/cores.rs; do not edit. Rewritten by
--   cargo xtask regen

library ieee;
use ieee.std_logic_1164.all;

entity tb_fp_cores is
    generic (DIR : string := ".");
end entity;

architecture bench of tb_fp_cores is
    subtype word is std_logic_vector(31 downto 0);
    type word_array is array (1 to 8) of word;
    signal clk : std_logic := '0';
    signal done : boolean_vector(1 to 8);
    signal areset, en : std_logic_vector(1 to 8);
    -- A comparator's one-bit q is q(i)(0), the rest of its word 0.
    signal a, b, q : word_array;
begin
    check_fp_add : entity work.fp_core_check generic map ("fp_add", 7, DIR)
        port map (clk, areset(1), en(1), a(1), b(1), q(1), done(1));
    core_fp_add : entity work.fp_add generic map (LATENCY => 7)
        port map (clk => clk, areset => areset(1), en => en(1), a => a(1), b => b(1),
                  q => q(1));
    check_fp_sub : entity work.fp_core_check generic map ("fp_sub", 10, DIR)
        port map (clk, areset(2), en(2), a(2), b(2), q(2), done(2));
    core_fp_sub : entity work.fp_sub generic map (LATENCY => 10)
        port map (clk => clk, areset => areset(2), en => en(2), a => a(2), b => b(2),
                  q => q(2));
    check_fp_mul : entity work.fp_core_check generic map ("fp_mul", 9, DIR)
        port map (clk, areset(3), en(3), a(3), b(3), q(3), done(3));
    core_fp_mul : entity work.fp_mul generic map (LATENCY => 9)
        port map (clk => clk, areset => areset(3), en => en(3), a => a(3), b => b(3),
                  q => q(3));
    check_fp_div : entity work.fp_core_check generic map ("fp_div", 16, DIR)
        port map (clk, areset(4), en(4), a(4), b(4), q(4), done(4));
    core_fp_div : entity work.fp_div generic map (LATENCY => 16)
        port map (clk => clk, areset => areset(4), en => en(4), a => a(4), b => b(4),
                  q => q(4));
    check_fp_sqrt : entity work.fp_core_check generic map ("fp_sqrt", 9, DIR)
        port map (clk, areset(5), en(5), a(5), b(5), q(5), done(5));
    core_fp_sqrt : entity work.fp_sqrt generic map (LATENCY => 9)
        port map (clk => clk, areset => areset(5), en => en(5), a => a(5),
                  q => q(5));
    check_fp_abs : entity work.fp_core_check generic map ("fp_abs", 1, DIR)
        port map (clk, areset(6), en(6), a(6), b(6), q(6), done(6));
    core_fp_abs : entity work.fp_abs generic map (LATENCY => 1)
        port map (clk => clk, areset => areset(6), en => en(6), a => a(6),
                  q => q(6));
    check_fp_lt : entity work.fp_core_check generic map ("fp_lt", 2, DIR)
        port map (clk, areset(7), en(7), a(7), b(7), q(7), done(7));
    core_fp_lt : entity work.fp_lt generic map (LATENCY => 2)
        port map (clk => clk, areset => areset(7), en => en(7), a => a(7), b => b(7),
                  q => q(7)(0 downto 0));
    q(7)(31 downto 1) <= (others => '0');
    check_fp_le : entity work.fp_core_check generic map ("fp_le", 2, DIR)
        port map (clk, areset(8), en(8), a(8), b(8), q(8), done(8));
    core_fp_le : entity work.fp_le generic map (LATENCY => 2)
        port map (clk => clk, areset => areset(8), en => en(8), a => a(8), b => b(8),
                  q => q(8)(0 downto 0));
    q(8)(31 downto 1) <= (others => '0');

    process
    begin
        while done /= (done'range => true) loop
            clk <= '0';
            wait for 5 ns;
            clk <= '1';
            wait for 5 ns;
        end loop;
        report "tb_fp_cores: done";
        wait;
    end process;
end architecture;
