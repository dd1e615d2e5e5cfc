-- fp_core_check: checks one behavioural model of a floating-point core (hdl/cores/)
-- against the vectors that `cargo run --release --example core_vectors -- DIR` writes
-- from the crate's arithmetic, bit for bit and cycle for cycle. The bench tb_fp_cores
-- (tb_fp_cores.vhd, generated with the models) wires every core to one;
-- hdl/run_cores.sh runs it.
--
-- It drives the core's entity through its ports, so the pipeline itself is tested:
--   1. the cycle check (DIR/<core>.cycles.txt): one line per clock cycle with areset
--      pulses, areset held across an edge, and en toggling; q must equal IpCore::q after
--      every edge, and read 0 while areset is high;
--   2. the arithmetic (DIR/<core>.txt): a new operand pair on every enabled edge, q
--      compared with the expected word LATENCY edges later.
-- Inputs change on the falling edge and q is read there, half a cycle after the rising
-- edge that moved it. A comparator's one-bit q is compared as the word 0 or 1, the form
-- the Rust model gives it.

library ieee;
use ieee.std_logic_1164.all;
use std.textio.all;

entity fp_core_check is
    generic (
        KIND    : string;      -- entity name of the core, also the vector files' name
        LATENCY : positive;    -- the latency the cycle vectors were written for
        DIR     : string       -- directory of the vector files
    );
    port (
        clk    : in  std_logic;
        -- The core's inputs and its q (a comparator's bit at q(0), the rest 0).
        areset : out std_logic := '0';
        en     : out std_logic := '0';
        a, b   : out std_logic_vector(31 downto 0) := (others => '0');
        q      : in  std_logic_vector(31 downto 0);
        done   : out boolean := false
    );
end entity;

architecture bench of fp_core_check is
    constant PERIOD : time := 10 ns;
    constant SHOWN : natural := 10;        -- mismatches reported in full per check
    subtype word is std_logic_vector(31 downto 0);
    type word_ring is array (0 to LATENCY - 1) of word;
begin
    process
        file f : text;
        variable l : line;
        variable rst, ven : integer;
        variable va, vb, vr : word;
        variable ra, rb, rr : word_ring;     -- pairs in flight, by index mod LATENCY
        variable n, k, total, matched, bad, cycles : natural;

        procedure mismatch(what : string; x, y, want, got : word) is
        begin
            bad := bad + 1;
            if bad <= SHOWN then
                report "tb_fp_cores: " & KIND & " mismatch (" & what & "): a="
                    & to_hstring(x) & " b=" & to_hstring(y) & " expected "
                    & to_hstring(want) & " got " & to_hstring(got) severity error;
            end if;
        end procedure;
    begin
        -- 1. The cycle check, from the first falling edge.
        file_open(f, DIR & "/" & KIND & ".cycles.txt", read_mode);
        cycles := 0;
        matched := 0;
        bad := 0;
        wait until falling_edge(clk);
        while not endfile(f) loop
            readline(f, l);
            read(l, rst);
            read(l, ven);
            hread(l, va);
            hread(l, vb);
            hread(l, vr);
            a <= va;
            b <= vb;
            if ven = 1 then
                en <= '1';
            else
                en <= '0';
            end if;
            if rst /= 0 then
                -- Within the low half of the cycle: q must clear without a clock edge.
                wait for PERIOD / 5;
                areset <= '1';
                wait for PERIOD / 10;
                if q /= x"00000000" then
                    mismatch("q during areset, cycle " & integer'image(cycles), va, vb,
                             x"00000000", q);
                end if;
                if rst = 1 then
                    areset <= '0';           -- released before the rising edge
                end if;
            end if;
            wait until falling_edge(clk);
            areset <= '0';                   -- rst = 2: held across the rising edge
            cycles := cycles + 1;
            if q = vr then
                matched := matched + 1;
            else
                mismatch("q after cycle " & integer'image(cycles), va, vb, vr, q);
            end if;
        end loop;
        file_close(f);
        report "tb_fp_cores: " & KIND & " cycle check " & integer'image(matched) & " of "
            & integer'image(cycles) & " cycles matched, " & integer'image(bad)
            & " mismatches";

        -- 2. The arithmetic: after n enabled edges, q holds pair n - LATENCY.
        file_open(f, DIR & "/" & KIND & ".txt", read_mode);
        en <= '1';
        n := 0;
        total := 0;
        matched := 0;
        bad := 0;
        loop
            if n >= LATENCY and n - LATENCY < total then
                k := (n - LATENCY) mod LATENCY;
                if q = rr(k) then
                    matched := matched + 1;
                else
                    mismatch("pair " & integer'image(n - LATENCY), ra(k), rb(k), rr(k), q);
                end if;
            end if;
            exit when endfile(f) and n + 1 >= total + LATENCY;
            if not endfile(f) then
                readline(f, l);
                hread(l, va);
                hread(l, vb);
                hread(l, vr);
                ra(n mod LATENCY) := va;
                rb(n mod LATENCY) := vb;
                rr(n mod LATENCY) := vr;
                a <= va;
                b <= vb;
                total := total + 1;
            else
                a <= (others => '0');        -- draining the pipeline
                b <= (others => '0');
            end if;
            wait until falling_edge(clk);
            n := n + 1;
        end loop;
        file_close(f);
        report "tb_fp_cores: " & KIND & " " & integer'image(matched) & " of "
            & integer'image(total) & " matched, " & integer'image(bad) & " mismatches";
        done <= true;
        wait;
    end process;
end architecture;
