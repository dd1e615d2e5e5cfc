-- The arithmetic of the Intel floating-point IP cores (ALTERA_FP_FUNCTIONS, binary32) as
-- VHDL-2008 functions, bit-exact with normal-rtl's Arith::op in the thesis's configuration
-- (docs/arithmetic.md):
--   * round to nearest, ties to even, the only rounding the cores offer;
--   * a subnormal operand is read as a zero of its sign;
--   * the result is rounded as IEEE 754 rounds it, subnormal range included (so a value
--     just below 2^-126 can round up to the smallest normal), and a result that is then
--     subnormal becomes a zero of its sign;
--   * every NaN result is x"7FC00000"; abs only clears the sign bit (a NaN keeps its
--     payload); the comparators give '0' when an operand is a NaN.
-- Integer arithmetic on numeric_std unsigned: each operation forms its exact result, or
-- enough of it plus a sticky bit, and one routine (round_pack) rounds and encodes it.
-- Behavioural only: these are simulation models, not the cores' implementation.

library ieee;
use ieee.std_logic_1164.all;
use ieee.numeric_std.all;

package fp_pkg is
    subtype fp_word is std_logic_vector(31 downto 0);

    -- The one NaN every NaN-producing core emits.
    constant FP_NAN : fp_word := x"7FC00000";

    function fp32_add(a, b : fp_word) return fp_word;
    function fp32_sub(a, b : fp_word) return fp_word;
    function fp32_mul(a, b : fp_word) return fp_word;
    function fp32_div(a, b : fp_word) return fp_word;
    function fp32_sqrt(a : fp_word) return fp_word;
    function fp32_abs(a : fp_word) return fp_word;
    function fp32_lt(a, b : fp_word) return std_logic;
    function fp32_le(a, b : fp_word) return std_logic;
end package;

package body fp_pkg is
    type fp_class is (FP_ZERO, FP_NORMAL, FP_INF, FP_NAN_CLASS);

    -- An operand after input conditioning. A normal number is m * 2^(e - 150), with m
    -- carrying the hidden bit and e the biased exponent field.
    type fp_unpacked is record
        sign : std_logic;
        cls  : fp_class;
        e    : integer;
        m    : unsigned(23 downto 0);
    end record;

    function unpack(x : fp_word) return fp_unpacked is
        variable u : fp_unpacked;
    begin
        u.sign := x(31);
        u.e := to_integer(unsigned(x(30 downto 23)));
        u.m := unsigned('1' & x(22 downto 0));
        if u.e = 0 then
            -- Zero or subnormal: a subnormal input is forced to zero (Intel user guide,
            -- section 1.4).
            u.cls := FP_ZERO;
        elsif u.e = 255 then
            if unsigned(x(22 downto 0)) = 0 then
                u.cls := FP_INF;
            else
                u.cls := FP_NAN_CLASS;
            end if;
        else
            u.cls := FP_NORMAL;
        end if;
        return u;
    end function;

    function zero(sign : std_logic) return fp_word is
    begin
        return sign & "000" & x"0000000";
    end function;

    function inf(sign : std_logic) return fp_word is
    begin
        return sign & "111" & x"F800000";
    end function;

    -- Rounds (s + eps) * 2^x to binary32, nearest even, where s > 0 and eps, present
    -- when sticky, is strictly between 0 and s's last place. Subnormal results are
    -- rounded on the subnormal grid first, as IEEE 754 does, and flushed afterwards.
    function round_pack(sign : std_logic; s : unsigned; x : integer; sticky : boolean)
        return fp_word is
        constant W : natural := s'length;
        alias sig : unsigned(W - 1 downto 0) is s;
        variable lead : integer := -1;   -- position of sig's leading one
        variable q    : integer;         -- biased exponent of the result's binade
        variable sh   : integer;         -- bits of sig below the result's last place
        variable t    : unsigned(24 downto 0);
        variable rbit, rest : boolean;
        variable enc  : unsigned(33 downto 0);
    begin
        for i in W - 1 downto 0 loop
            if sig(i) = '1' then
                lead := i;
                exit;
            end if;
        end loop;
        -- Normal: the leading one's exponent plus the bias. Below 2^-126 the grid stays
        -- that of the smallest binade (biased exponent 1), which is the subnormal grid.
        q := maximum(lead + x + 127, 1);
        sh := (q - 150) - x;
        if sh <= 0 then
            -- Exact: sig has no more significant bits than the result holds.
            t := shift_left(resize(sig, 25), -sh);
        elsif sh > W then
            t := (others => '0');
            rbit := false;
            rest := true;
        else
            t := resize(shift_right(sig, sh), 25);
            rbit := sig(sh - 1) = '1';
            -- The bits below the round bit, moved to the top.
            rest := sticky or shift_left(sig, W - sh + 1) /= 0;
            if rbit and (rest or t(0) = '1') then
                t := t + 1;
            end if;
        end if;
        -- t carries the hidden bit of a normal result, so adding it to the exponent field
        -- of the binade below moves it up by one; a rounding carry (t = 2^24), or a
        -- subnormal rounding up to 2^23, moves it up once more, to the next binade.
        enc := shift_left(to_unsigned(q - 1, 34), 23) + t;
        if enc >= 255 * 2**23 then
            return inf(sign);                    -- overflow: nearest even goes to infinity
        elsif enc(30 downto 23) = 0 then
            return zero(sign);                   -- subnormal (or zero) result: flushed
        end if;
        return sign & std_logic_vector(enc(30 downto 0));
    end function;

    function fp32_add(a, b : fp_word) return fp_word is
        constant SHIFT : natural := 26;     -- guard bits below the larger significand
        variable ua, ub, big, small : fp_unpacked;
        variable d : integer;
        variable mb, ms, r : unsigned(50 downto 0);
        variable sticky : boolean;
    begin
        ua := unpack(a);
        ub := unpack(b);
        if ua.cls = FP_NAN_CLASS or ub.cls = FP_NAN_CLASS then
            return FP_NAN;
        elsif ua.cls = FP_INF and ub.cls = FP_INF then
            if ua.sign /= ub.sign then
                return FP_NAN;                   -- inf - inf
            end if;
            return inf(ua.sign);
        elsif ua.cls = FP_INF then
            return inf(ua.sign);
        elsif ub.cls = FP_INF then
            return inf(ub.sign);
        elsif ua.cls = FP_ZERO and ub.cls = FP_ZERO then
            return zero(ua.sign and ub.sign);    -- -0 only for (-0) + (-0)
        elsif ua.cls = FP_ZERO then
            return b;                            -- b is normal: exact
        elsif ub.cls = FP_ZERO then
            return a;
        end if;
        -- Both normal: align the smaller on the larger.
        if ua.e > ub.e or (ua.e = ub.e and ua.m >= ub.m) then
            big := ua;
            small := ub;
        else
            big := ub;
            small := ua;
        end if;
        d := big.e - small.e;
        mb := shift_left(resize(big.m, 51), SHIFT);
        ms := shift_left(resize(small.m, 51), SHIFT);
        if d > 50 then
            sticky := true;
            ms := (others => '0');
        else
            sticky := shift_left(shift_right(ms, d), d) /= ms;
            ms := shift_right(ms, d);
        end if;
        if big.sign = small.sign then
            r := mb + ms;
        else
            r := mb - ms;
            if sticky then
                -- mb - (ms + eps) = (r - 1) + (1 - eps): borrow from the last place.
                r := r - 1;
            end if;
            if r = 0 then
                return zero('0');                -- x - x is +0 when rounding to nearest
            end if;
        end if;
        -- Alignment loses bits only when d > SHIFT, and then the result keeps at least
        -- 48 significant bits, so sticky never meets an exact (sh <= 0) result.
        return round_pack(big.sign, r, big.e - 150 - SHIFT, sticky);
    end function;

    function fp32_sub(a, b : fp_word) return fp_word is
    begin
        -- a - b = a + (-b), also for zeros: (+0) - (+0) = (+0) + (-0) = +0.
        return fp32_add(a, (not b(31)) & b(30 downto 0));
    end function;

    -- The class of 1 / x for the class of x: an infinity for a zero, a zero for an
    -- infinity, so that a / b has the special cases of a * (1 / b).
    function reciprocal(u : fp_unpacked) return fp_unpacked is
        variable r : fp_unpacked := u;
    begin
        if u.cls = FP_ZERO then
            r.cls := FP_INF;
        elsif u.cls = FP_INF then
            r.cls := FP_ZERO;
        end if;
        return r;
    end function;

    -- a * b when an operand is not normal (a NaN, an infinity or a zero): a NaN for a NaN
    -- operand or inf * 0 (also with a flushed subnormal), else an infinity or a zero of
    -- the product's sign.
    function special_product(ua, ub : fp_unpacked) return fp_word is
        constant sign : std_logic := ua.sign xor ub.sign;
    begin
        if ua.cls = FP_NAN_CLASS or ub.cls = FP_NAN_CLASS then
            return FP_NAN;
        elsif (ua.cls = FP_INF and ub.cls = FP_ZERO)
            or (ua.cls = FP_ZERO and ub.cls = FP_INF) then
            return FP_NAN;
        elsif ua.cls = FP_INF or ub.cls = FP_INF then
            return inf(sign);
        end if;
        return zero(sign);
    end function;

    function fp32_mul(a, b : fp_word) return fp_word is
        constant ua : fp_unpacked := unpack(a);
        constant ub : fp_unpacked := unpack(b);
    begin
        if ua.cls /= FP_NORMAL or ub.cls /= FP_NORMAL then
            return special_product(ua, ub);
        end if;
        -- The 48-bit product is exact.
        return round_pack(ua.sign xor ub.sign, ua.m * ub.m, (ua.e - 150) + (ub.e - 150),
                          false);
    end function;

    function fp32_div(a, b : fp_word) return fp_word is
        constant ua : fp_unpacked := unpack(a);
        constant ub : fp_unpacked := unpack(b);
        variable r : unsigned(24 downto 0);
        variable quo : unsigned(26 downto 0);
    begin
        if ua.cls /= FP_NORMAL or ub.cls /= FP_NORMAL then
            -- 0 / 0 and inf / inf are NaNs, x / 0 an infinity, not a NaN, x / inf a zero.
            return special_product(ua, reciprocal(ub));
        end if;
        -- Restoring division: 27 quotient bits of ma / mb (in (1/2, 2)), the last of
        -- weight 2^-26, and the remainder as sticky: enough for any rounding.
        r := resize(ua.m, 25);
        quo := (others => '0');
        for i in 26 downto 0 loop
            if r >= ub.m then
                r := r - ub.m;
                quo(i) := '1';
            end if;
            r := shift_left(r, 1);               -- r < mb < 2^24: no bit is lost
        end loop;
        return round_pack(ua.sign xor ub.sign, quo, ua.e - ub.e - 26, r /= 0);
    end function;

    function fp32_sqrt(a : fp_word) return fp_word is
        variable ua : fp_unpacked;
        variable ex : integer;                   -- a = m * 2^ex, ex even
        variable rad : unsigned(51 downto 0);
        variable rem_v : unsigned(28 downto 0);
        variable trial : unsigned(28 downto 0);
        variable root : unsigned(25 downto 0);
    begin
        ua := unpack(a);
        if ua.cls = FP_NAN_CLASS then
            return FP_NAN;
        elsif ua.cls = FP_ZERO then
            return zero(ua.sign);                -- sqrt(-0) = -0, as IEEE 754 says
        elsif ua.sign = '1' then
            return FP_NAN;                       -- negative, -inf included
        elsif ua.cls = FP_INF then
            return a;
        end if;
        ex := ua.e - 150;
        rad := shift_left(resize(ua.m, 52), 26);
        if ex mod 2 /= 0 then
            rad := shift_left(rad, 1);
            ex := ex - 1;
        end if;
        -- Restoring square root, two radicand bits per step: 26 root bits of a radicand
        -- in [2^49, 2^51), the remainder as sticky. A square root is never a tie.
        rem_v := (others => '0');
        root := (others => '0');
        for i in 25 downto 0 loop
            rem_v := shift_left(rem_v, 2);
            rem_v(1 downto 0) := rad(2 * i + 1 downto 2 * i);
            trial := shift_left(resize(root, 29), 2) + 1;
            root := shift_left(root, 1);
            if rem_v >= trial then
                rem_v := rem_v - trial;
                root(0) := '1';
            end if;
        end loop;
        return round_pack('0', root, (ex - 26) / 2, rem_v /= 0);
    end function;

    function fp32_abs(a : fp_word) return fp_word is
    begin
        if a(30 downto 23) = x"00" then
            return zero('0');                    -- a subnormal is flushed first
        end if;
        return '0' & a(30 downto 0);             -- no NaN replacement: only the sign bit
    end function;

    -- Magnitude of a non-NaN operand after input conditioning (subnormals read as 0).
    function magnitude(u : fp_unpacked; x : fp_word) return unsigned is
    begin
        if u.cls = FP_ZERO then
            return to_unsigned(0, 31);
        end if;
        return unsigned(x(30 downto 0));
    end function;

    -- a < b on conditioned operands, neither a NaN; -0 and +0 are equal.
    function less(ua, ub : fp_unpacked; a, b : fp_word) return boolean is
        constant ma : unsigned(30 downto 0) := magnitude(ua, a);
        constant mb : unsigned(30 downto 0) := magnitude(ub, b);
    begin
        if ma = 0 and mb = 0 then
            return false;
        elsif ua.sign = '0' and ub.sign = '0' then
            return ma < mb;
        elsif ua.sign = '1' and ub.sign = '1' then
            return ma > mb;
        end if;
        return ua.sign = '1';                    -- opposite signs, not both zero
    end function;

    -- '1' when neither operand is a NaN and the comparison holds, else '0' (unordered:
    -- false).
    function ordered_and(a, b : fp_word; holds : boolean) return std_logic is
    begin
        if unpack(a).cls /= FP_NAN_CLASS and unpack(b).cls /= FP_NAN_CLASS and holds then
            return '1';
        end if;
        return '0';
    end function;

    -- less is called on NaN operands too, where it compares payloads; ordered_and
    -- discards that answer.
    function fp32_lt(a, b : fp_word) return std_logic is
    begin
        return ordered_and(a, b, less(unpack(a), unpack(b), a, b));
    end function;

    function fp32_le(a, b : fp_word) return std_logic is
    begin
        return ordered_and(a, b, not less(unpack(b), unpack(a), b, a));   -- not b < a
    end function;
end package body;
