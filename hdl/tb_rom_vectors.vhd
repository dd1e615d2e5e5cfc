-- Test bench for the test vectors in vectors/: reads every ROM image in
-- vectors/hex/<name>_ROMx.hex (and _ROMy, _ROMz), the files a $readmemh or a VHDL ROM
-- model loads, and checks each word against the constants of the package rom_vectors
-- (vectors/rom_vectors.vhd), vector by vector in the order of vectors/index.txt.
-- Each mismatch is reported with severity error; the last line reports how many words
-- matched, and a failure ends the run if any did not.
--
-- Run from the repository root (the paths are relative to it): bash hdl/run_ghdl.sh

library ieee;
use ieee.std_logic_1164.all;
use ieee.std_logic_textio.all;
use std.textio.all;

use work.normal_rtl_types.all;
use work.rom_vectors.all;
use work.tb_pkg.all;

entity tb_rom_vectors is
  generic (DIR : string := "vectors");
end entity tb_rom_vectors;

architecture sim of tb_rom_vectors is

  -- A word in hexadecimal, for messages (to_hstring is VHDL-2008 only).
  function hex(w : ROM_WORD) return string is
    constant DIGITS : string(1 to 16) := "0123456789ABCDEF";
    variable s : string(1 to w'length / 4);
    variable nibble : natural;
  begin
    for i in s'range loop
      nibble := 0;
      for b in 0 to 3 loop
        nibble := nibble * 2;
        if w(w'length - 4 * (i - 1) - 1 - b) = '1' then
          nibble := nibble + 1;
        end if;
      end loop;
      s(i) := DIGITS(nibble + 1);
    end loop;
    return s;
  end function hex;

begin

  check : process
    file index_file : text;
    variable status : file_open_status;
    variable index_line : line;
    variable vector : natural := 0;
    variable matched : natural := 0;
    variable failed : natural := 0;

    -- Reads one .hex file and compares its nine words with a ROM constant.
    procedure check_rom(name : string; rom : string; expected : ROM_ARRAY) is
      file hex_file : text;
      variable st : file_open_status;
      variable l : line;
      variable word : ROM_WORD;
      variable good : boolean;
      constant PATH : string := DIR & "/hex/" & name & "_" & rom & ".hex";
    begin
      file_open(st, hex_file, PATH, read_mode);
      if st /= open_ok then
        report PATH & ": cannot open" severity error;
        failed := failed + expected'length;
        return;
      end if;
      for a in expected'range loop
        if endfile(hex_file) then
          report PATH & ": ends after " & integer'image(a) & " words" severity error;
          failed := failed + expected'high + 1 - a;
          exit;
        else
          readline(hex_file, l);
          hread(l, word, good);
          if not good then
            report PATH & ":" & integer'image(a + 1) & ": not a hexadecimal word"
              severity error;
            failed := failed + 1;
          elsif word /= expected(a) then
            report PATH & ":" & integer'image(a + 1) & ": " & hex(word) & ", the package has "
              & hex(expected(a)) severity error;
            failed := failed + 1;
          else
            matched := matched + 1;
          end if;
        end if;
      end loop;
      if not endfile(hex_file) then
        report PATH & ": more than " & integer'image(expected'length) & " words"
          severity error;
        failed := failed + 1;
      end if;
      file_close(hex_file);
    end procedure check_rom;

  begin
    file_open(status, index_file, DIR & "/index.txt", read_mode);
    assert status = open_ok report DIR & "/index.txt: cannot open" severity failure;
    while not endfile(index_file) loop
      readline(index_file, index_line);
      if vector >= VECTOR_COUNT then
        report DIR & "/index.txt: more than " & integer'image(VECTOR_COUNT)
          & " vectors, the package has " & integer'image(VECTOR_COUNT) severity error;
        failed := failed + 1;
        exit;
      end if;
      if index_line.all /= trimmed(VECTOR_NAMES(vector)) then
        report DIR & "/index.txt:" & integer'image(vector + 1) & ": " & index_line.all
          & ", the package has " & trimmed(VECTOR_NAMES(vector)) severity error;
        failed := failed + 1;
      end if;
      check_rom(index_line.all, "ROMx", X_ROMS(vector));
      check_rom(index_line.all, "ROMy", Y_ROMS(vector));
      check_rom(index_line.all, "ROMz", Z_ROMS(vector));
      vector := vector + 1;
    end loop;
    file_close(index_file);
    if vector /= VECTOR_COUNT then
      report DIR & "/index.txt: " & integer'image(vector) & " vectors, the package has "
        & integer'image(VECTOR_COUNT) severity error;
      failed := failed + 1;
    end if;
    report "tb_rom_vectors: " & integer'image(matched) & " of "
      & integer'image(27 * VECTOR_COUNT) & " ROM words matched in "
      & integer'image(vector) & " vectors, " & integer'image(failed) & " failures";
    assert failed = 0 and matched = 27 * VECTOR_COUNT
      report "tb_rom_vectors: FAILED" severity failure;
    wait;
  end process check;

end architecture sim;
