-- tb_pkg: what the benches of the unit share (tb_normal_estimation, tb_norm_computation,
-- tb_rom_vectors): the clock of the cycle convention (hdl/README.md) and the names of the
-- test vectors without their padding.

library ieee;
use ieee.std_logic_1164.all;

package tb_pkg is
  -- Drives CLOCK: low from time 0, rising at PERIOD, 2 * PERIOD, ... while STOP is false
  -- (edge 1, at PERIOD, is the first after RESET falls at PERIOD / 2), then low for good.
  -- It never returns, so that it can be a concurrent procedure call.
  procedure clock_until(signal CLOCK : out std_logic; signal STOP : in boolean;
                        PERIOD : time);

  -- s up to its first space: a name of VECTOR_NAMES without its padding.
  function trimmed(s : string) return string;
end package tb_pkg;

package body tb_pkg is
  procedure clock_until(signal CLOCK : out std_logic; signal STOP : in boolean;
                        PERIOD : time) is
  begin
    wait for PERIOD;
    while not STOP loop
      CLOCK <= '1';
      wait for PERIOD / 2;
      CLOCK <= '0';
      wait for PERIOD / 2;
    end loop;
    wait;
  end procedure clock_until;

  function trimmed(s : string) return string is
  begin
    for i in s'range loop
      if s(i) = ' ' then
        return s(s'left to i - 1);
      end if;
    end loop;
    return s;
  end function trimmed;
end package body tb_pkg;
