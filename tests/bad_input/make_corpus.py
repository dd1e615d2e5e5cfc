#!/usr/bin/env python3
"""Writes the bad-input corpus and its manifest, expected.txt.

Each case is a broken file, the subcommand that reads it, where the error must point
(the file as a whole, a 1-based line or a byte offset, worked out here from how the file
is built) and a substring the message must contain. tests/bad_input.rs runs the binary on
every case. Run from anywhere: python3 tests/bad_input/make_corpus.py
"""

import os
import random
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
CASES = []


def case(name, cmd, where, expect, data):
    """data None: the file must not exist."""
    assert "\t" not in expect and "\n" not in expect
    CASES.append((name, cmd, where, expect, data))


def line(n):
    return f"line {n}"


def byte(n):
    return f"byte {n}"


FILE = "file"

# ---------------------------------------------------------------- neighbourhood text
NB = "neighbourhood"


def points(n, start=0):
    return "".join(f"{i * 0.1:.1f} {i * 0.2:.1f} {i % 3}\n" for i in range(start, start + n))


case("n_missing.txt", NB, FILE, "cannot read", None)
case("n_empty.txt", NB, FILE, "no points (the file is empty", b"")
case("n_comments_only.txt", NB, FILE, "no points", b"# x y z\n\n   # nothing here\n")
case("n_eight_points.txt", NB, line(8), "8 points is not a multiple of 9", points(8).encode())
# 9 + 8 points with a comment and a blank line in between: the 17th point is on line 19.
case(
    "n_seventeen_points.txt",
    NB,
    line(19),
    "17 points is not a multiple of 9: the last neighbourhood has only 8",
    (points(9) + "# second\n\n" + points(8)).encode(),
)
case(
    "n_two_columns.txt",
    NB,
    line(3),
    'expected 3 coordinates "x y z", found 2 fields',
    (points(2) + "1 2\n" + points(6)).encode(),
)
case(
    "n_four_columns.txt",
    NB,
    line(5),
    "found 4 fields",
    (points(4) + "1 2 3 4\n" + points(4)).encode(),
)
case(
    "n_non_numeric.txt",
    NB,
    line(2),
    'y coordinate "abc" is not a number',
    (points(1) + "1 abc 3\n" + points(7)).encode(),
)
case(
    "n_hex_number.txt",
    NB,
    line(1),
    'x coordinate "0x10" is not a number',
    ("0x10 0 0\n" + points(8)).encode(),
)
# 1e40 overflows binary32: read silently it would become infinity.
case(
    "n_out_of_range.txt",
    NB,
    line(4),
    'z coordinate "-1e40" is outside the range of a 32-bit float',
    (points(3) + "1 2 -1e40\n" + points(5)).encode(),
)
# Truncated in the middle of the last line.
case(
    "n_truncated.txt",
    NB,
    line(9),
    "found 2 fields",
    (points(8) + "0.8 1.").encode(),
)
case(
    "n_latin1.txt",
    NB,
    line(5),
    "not UTF-8 text",
    points(4).encode() + "# caf\xe9\n".encode("latin-1") + points(5).encode(),
)
case(
    "n_utf16.txt",
    NB,
    line(1),
    "not UTF-8 text",
    b"\xff\xfe" + points(9).encode("utf-16-le"),
)
rng = random.Random(1)
case(
    "n_binary_garbage.txt",
    NB,
    line(1),
    "not UTF-8 text",
    b"\x80" + bytes(rng.randrange(256) for _ in range(300)),
)
case(
    "n_nul_bytes.txt",
    NB,
    line(1),
    "is not a number",
    b"\x00\x00\x00 1 2\n" + points(8).encode(),
)

# ---------------------------------------------------------------- PCD
CL = "cloud"


def pcd_header(
    data,
    n=3,
    fields="x y z",
    size="4 4 4",
    type_="F F F",
    count="1 1 1",
    width=None,
    height=1,
    points=None,
    version="0.7",
    extra="",
):
    width = n if width is None else width
    points = n if points is None else points
    h = f"# .PCD v0.7 - Point Cloud Data file format\nVERSION {version}\n"
    h += f"FIELDS {fields}\nSIZE {size}\nTYPE {type_}\nCOUNT {count}\n"
    h += f"WIDTH {width}\nHEIGHT {height}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {points}\n"
    h += extra
    h += f"DATA {data}\n"
    return h.encode()


# Lines of pcd_header: 1 comment, 2 VERSION, 3 FIELDS, 4 SIZE, 5 TYPE, 6 COUNT, 7 WIDTH,
# 8 HEIGHT, 9 VIEWPOINT, 10 POINTS, 11 DATA; data from line 12.
PCD_DATA_LINE = 12


def pcd_rows(n):
    return "".join(f"{i}.5 {i}.25 -{i}\n" for i in range(n)).encode()


def f32s(vals):
    return struct.pack(f"<{len(vals)}f", *vals)


def lzf_literals(data):
    """An LZF stream of literal runs only (at most 32 bytes each): valid, uncompressed."""
    out = bytearray()
    for i in range(0, len(data), 32):
        chunk = data[i : i + 32]
        out.append(len(chunk) - 1)
        out += chunk
    return bytes(out)


case("p_missing.pcd", CL, FILE, "cannot read", None)
case("p_empty.pcd", CL, FILE, "the file is empty", b"")
case(
    "p_points_not_width_height.pcd",
    CL,
    line(10),
    "POINTS 7 is not WIDTH 4 x HEIGHT 2",
    pcd_header("ascii", width=4, height=2, points=7) + pcd_rows(7),
)
case(
    "p_ascii_fewer_lines.pcd",
    CL,
    line(PCD_DATA_LINE + 3),
    "the file ends after 3 of 5 points",
    pcd_header("ascii", n=5) + pcd_rows(3),
)
case(
    "p_ascii_more_lines.pcd",
    CL,
    line(PCD_DATA_LINE + 2),
    "more data than POINTS 2",
    pcd_header("ascii", n=2) + pcd_rows(4),
)
case(
    "p_ascii_non_numeric.pcd",
    CL,
    line(PCD_DATA_LINE + 1),
    'field "z" value "abc" is not a floating-point number',
    pcd_header("ascii", n=3) + b"1 2 3\n1 2 abc\n4 5 6\n",
)
case(
    "p_ascii_too_few_columns.pcd",
    CL,
    line(PCD_DATA_LINE + 2),
    "expected 3 values (fields x y z), found 2",
    pcd_header("ascii", n=3) + b"1 2 3\n1 2 3\n4 5\n",
)
case(
    "p_ascii_too_many_columns.pcd",
    CL,
    line(PCD_DATA_LINE),
    "expected 3 values (fields x y z), found 4",
    pcd_header("ascii", n=3) + b"1 2 3 4\n1 2 3\n4 5 6\n",
)
case(
    "p_ascii_out_of_range.pcd",
    CL,
    line(PCD_DATA_LINE + 1),
    'field "x" value 1e300 is outside the range of a 32-bit float',
    pcd_header("ascii", n=2, size="8 8 8") + b"1 2 3\n1e300 2 3\n",
)
case(
    "p_ascii_f4_out_of_range.pcd",
    CL,
    line(PCD_DATA_LINE + 2),
    'field "y" value "4e38" is outside the range of a 32-bit float',
    pcd_header("ascii", n=3) + b"1 2 3\n1 inf 3\n1 4e38 3\n",
)
body = f32s([1, 2, 3] * 4)[:30]
f = pcd_header("binary", n=4) + body
case(
    "p_binary_truncated.pcd",
    CL,
    byte(len(f)),
    "truncated: 4 points of 12 bytes need 48 bytes of data, the file has 30",
    f,
)
f = pcd_header("binary", n=10**12) + f32s([1, 2, 3] * 2)
case(
    "p_binary_1e12_points.pcd",
    CL,
    byte(len(f)),
    "truncated: 1000000000000 points of 12 bytes need 12000000000000 bytes",
    f,
)
case(
    "p_ascii_1e12_points.pcd",
    CL,
    line(PCD_DATA_LINE + 2),
    "the file ends after 2 of 1000000000000 points",
    pcd_header("ascii", n=10**12) + pcd_rows(2),
)
# An extra field of 10^9 values: the record alone would be 4 GB.
f = pcd_header(
    "binary", n=2, fields="x y z h", size="4 4 4 4", type_="F F F U", count="1 1 1 1000000000"
) + f32s([1] * 8)
case(
    "p_binary_huge_count.pcd",
    CL,
    byte(len(f)),
    "truncated: 2 points of 4000000012 bytes",
    f,
)
raw = f32s([1, 2, 3, 4, 5, 6])  # two points, column-major is irrelevant to the sizes
h = pcd_header("binary_compressed", n=2)
lz = lzf_literals(raw)
f = h + struct.pack("<II", 0xFFFFFFF0, len(raw)) + lz
case(
    "p_compressed_size_huge.pcd",
    CL,
    byte(len(f)),
    f"truncated: 4294967280 compressed bytes declared, the file has {len(lz)}",
    f,
)
f = h + struct.pack("<II", len(lz), 999) + lz
case(
    "p_compressed_wrong_uncompressed.pcd",
    CL,
    byte(len(h) + 4),
    "the uncompressed size 999 is not 2 points x 12 bytes",
    f,
)
bad = bytes([0xE0, 0xFF]) + b"\x00" * (len(lz) - 2)
f = h + struct.pack("<II", len(bad), len(raw)) + bad
case(
    "p_compressed_bad_lzf.pcd",
    CL,
    byte(len(h) + 8),
    "bad compressed data: LZF decompression error: invalid back reference",
    f,
)
h = pcd_header("binary_compressed", n=10**8)
f = h + struct.pack("<II", 10, 12 * 10**8) + b"\x00" * 10
case(
    "p_compressed_impossible_ratio.pcd",
    CL,
    byte(len(h)),
    "10 LZF bytes cannot expand to 1200000000 bytes",
    f,
)
h = pcd_header("binary_compressed", n=2)
f = h + struct.pack("<I", 20)
case(
    "p_compressed_truncated_sizes.pcd",
    CL,
    byte(len(f)),
    "truncated: binary_compressed data starts with two 4-byte sizes",
    f,
)
case(
    "p_compressed_old_version.pcd",
    CL,
    line(11),
    "binary_compressed data needs VERSION 0.7, not 0.6",
    pcd_header("binary_compressed", n=2, version="0.6") + struct.pack("<II", 0, 0),
)
case(
    "p_unsupported_type.pcd",
    CL,
    line(5),
    'TYPE "Q" is not I, U or F',
    pcd_header("ascii", type_="F F Q") + pcd_rows(3),
)
case(
    "p_half_float.pcd",
    CL,
    line(4),
    'field "z" is F of size 2: floats are 4 or 8 bytes',
    pcd_header("binary", size="4 4 2") + b"\x00" * 30,
)
case(
    "p_size_3.pcd",
    CL,
    line(4),
    'SIZE "3" is not 1, 2, 4 or 8 bytes',
    pcd_header("binary", size="4 4 3") + b"\x00" * 33,
)
case(
    "p_integer_x.pcd",
    CL,
    line(3),
    'field "x" is U 4 x1: coordinates must be one F value',
    pcd_header("ascii", type_="U F F") + pcd_rows(3),
)
case(
    "p_no_z.pcd",
    CL,
    line(3),
    'no field "z": a cloud needs x, y and z',
    pcd_header("ascii", fields="x y rgb") + pcd_rows(3),
)
case(
    "p_type_count_mismatch.pcd",
    CL,
    line(5),
    "TYPE has 2 entries for 3 fields",
    pcd_header("ascii", type_="F F") + pcd_rows(3),
)
case(
    "p_no_data_line.pcd",
    CL,
    line(10),
    "the header ends without a DATA line",
    pcd_header("ascii").rsplit(b"DATA", 1)[0],
)
case(
    "p_unknown_data.pcd",
    CL,
    line(11),
    "DATA must be ascii, binary or binary_compressed",
    pcd_header("binary_lzma") + b"\x00" * 36,
)
case(
    "p_version.pcd",
    CL,
    line(2),
    'unsupported PCD version "0.9"',
    pcd_header("ascii", version="0.9") + pcd_rows(3),
)
case(
    "p_negative_width.pcd",
    CL,
    line(7),
    'WIDTH "-3" is not a non-negative integer',
    pcd_header("ascii", width=-3) + pcd_rows(3),
)
case(
    "p_second_width.pcd",
    CL,
    line(11),
    "a second WIDTH line (the first is line 7)",
    pcd_header("ascii", extra="WIDTH 3\n") + pcd_rows(3),
)
case(
    "p_no_points_line.pcd",
    CL,
    line(10),
    "the header has no POINTS line",
    pcd_header("ascii").replace(b"POINTS 3\n", b"") + pcd_rows(3),
)
case(
    "p_latin1_header.pcd",
    CL,
    line(3),
    "not UTF-8 text",
    pcd_header("ascii").replace(b"FIELDS x y z", b"FIELDS x y z \xe9") + pcd_rows(3),
)
case(
    "p_binary_garbage.pcd",
    CL,
    line(1),
    "not UTF-8 text",
    b"\xff\xd8\xff\xe0" + bytes(rng.randrange(256) for _ in range(500)),
)
case(
    "p_ply_renamed.pcd",
    CL,
    FILE,
    "not a PCD file",
    b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
    b"property float z\nend_header\n1 2 3\n",
)

# ---------------------------------------------------------------- PLY


def ply_header(fmt, n, props=("float x", "float y", "float z"), extra_elements=""):
    h = f"ply\nformat {fmt} 1.0\ncomment corpus\nelement vertex {n}\n"
    h += "".join(f"property {p}\n" for p in props)
    h += extra_elements
    h += "end_header\n"
    return h.encode()


# Lines of ply_header with three properties: 1 ply, 2 format, 3 comment, 4 element,
# 5-7 properties, 8 end_header; data from line 9.
PLY_DATA_LINE = 9


def ply_rows(n):
    return "".join(f"{i}.5 {i}.25 -{i}\n" for i in range(n)).encode()


case("y_missing.ply", CL, FILE, "cannot read", None)
case("y_empty.ply", CL, FILE, "the file is empty", b"")
case(
    "y_zip_renamed.ply",
    CL,
    line(1),
    'not a PLY file: it must start with "ply"',
    b"PK\x03\x04" + bytes(rng.randrange(256) for _ in range(200)),
)
case(
    "y_ascii_fewer_lines.ply",
    CL,
    line(PLY_DATA_LINE + 2),
    'the file ends after 3 of 5 "vertex" elements',
    ply_header("ascii", 5) + ply_rows(3),
)
case(
    "y_ascii_more_lines.ply",
    CL,
    line(PLY_DATA_LINE + 2),
    "more data than the header declares",
    ply_header("ascii", 2) + ply_rows(4),
)
case(
    "y_ascii_non_numeric.ply",
    CL,
    line(PLY_DATA_LINE + 1),
    'property "y" value "two" is not a float',
    ply_header("ascii", 2) + b"1 2 3\n1 two 3\n",
)
case(
    "y_ascii_too_few_values.ply",
    CL,
    line(PLY_DATA_LINE),
    'no value for property "z"',
    ply_header("ascii", 2) + b"1 2\n1 2 3\n",
)
case(
    "y_ascii_too_many_values.ply",
    CL,
    line(PLY_DATA_LINE + 1),
    'more values than properties (from "4")',
    ply_header("ascii", 2) + b"1 2 3\n1 2 3 4\n",
)
case(
    "y_ascii_out_of_range.ply",
    CL,
    line(PLY_DATA_LINE),
    'property "x" value "-1e39" is outside the range of a 32-bit float',
    ply_header("ascii", 1, props=("double x", "double y", "double z")) + b"-1e39 2 3\n",
)
case(
    "y_ascii_latin1.ply",
    CL,
    line(PLY_DATA_LINE + 1),
    "not UTF-8 text",
    ply_header("ascii", 2) + b"1 2 3\n1 2 \xb3\n",
)
f = ply_header("binary_little_endian", 4) + f32s([1, 2, 3] * 4)[:40]
case(
    "y_binary_truncated.ply",
    CL,
    byte(len(f)),
    "truncated: the elements up to vertex need 48 bytes of data, the file has 40",
    f,
)
f = ply_header("binary_big_endian", 10**12) + f32s([1, 2, 3] * 2)
case(
    "y_binary_1e12_vertices.ply",
    CL,
    byte(len(f)),
    "need 12000000000000 bytes of data",
    f,
)
case(
    "y_ascii_1e12_vertices.ply",
    CL,
    line(PLY_DATA_LINE + 1),
    'the file ends after 2 of 1000000000000 "vertex" elements',
    ply_header("ascii", 10**12) + ply_rows(2),
)
# A list property makes the size unknowable before reading; the reader must still stop
# at the end of the file instead of allocating 10^12 vertices or a 4-billion-long list.
f = ply_header(
    "binary_little_endian",
    10**12,
    props=("float x", "float y", "float z", "list uint float extra"),
) + f32s([1, 2, 3]) + struct.pack("<I", 0xFFFFFFFF) + f32s([0, 0])
case(
    "y_binary_huge_list.ply",
    CL,
    byte(len(f)),
    'element "vertex"',
    f,
)
# An element without properties takes no bytes, and a list makes the vertex size
# unknowable before reading: 10^12 empty elements must not take forever.
f = (
    b"ply\nformat binary_little_endian 1.0\nelement nothing 1000000000000\n"
    b"element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    b"property list uchar float extra\nend_header\n"
    + (f32s([1, 2, 3]) + b"\x00") * 2
)
case(
    "y_binary_empty_elements.ply",
    CL,
    byte(len(f)),
    'element "vertex"',
    f,
)
case(
    "y_integer_x.ply",
    CL,
    line(5),
    'vertex property "x" must be float or double',
    ply_header("ascii", 1, props=("int x", "float y", "float z")) + b"1 2 3\n",
)
case(
    "y_no_z.ply",
    CL,
    line(4),
    'element vertex has no float property "z"',
    ply_header("ascii", 1, props=("float x", "float y", "float w")) + b"1 2 3\n",
)
case(
    "y_no_vertex.ply",
    CL,
    FILE,
    'no element "vertex" in the header',
    b"ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
    b"end_header\n3 0 1 2\n",
)
case(
    "y_bad_format.ply",
    CL,
    line(2),
    'bad PLY header: cannot parse "format binary_middle_endian 1.0"',
    b"ply\nformat binary_middle_endian 1.0\nelement vertex 1\nproperty float x\n"
    b"property float y\nproperty float z\nend_header\n" + f32s([1, 2, 3]),
)
case(
    "y_no_end_header.ply",
    CL,
    line(7),
    "bad PLY header",
    b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
    b"property float z\n",
)
case(
    "y_unknown_type.ply",
    CL,
    line(5),
    'bad PLY header: cannot parse "property float16 x"',
    ply_header("ascii", 1, props=("float16 x", "float y", "float z")) + b"1 2 3\n",
)

# ---------------------------------------------------------------- CSV / XYZ
case("c_missing.csv", CL, FILE, "cannot read", None)
case("c_empty.csv", CL, FILE, "no points (the file is empty", b"")
case("c_header_only.csv", CL, FILE, "only a header", b"x,y,z\n")
case(
    "c_two_columns.xyz",
    CL,
    line(1),
    'expected at least 3 fields "x y z", found 2',
    b"1 2\n3 4\n",
)
case(
    "c_ragged.csv",
    CL,
    line(3),
    "expected 3 fields like the first line, found 4",
    b"1,2,3\n4,5,6\n7,8,9,10\n",
)
case(
    "c_short_row.xyz",
    CL,
    line(4),
    "expected 3 fields like the first line, found 2",
    b"# x y z\n1 2 3\n4 5 6\n7 8\n",
)
case(
    "c_non_numeric.csv",
    CL,
    line(3),
    'y value "foo" is not a number',
    b"x,y,z\n1,2,3\n1,foo,3\n",
)
case(
    "c_out_of_range.csv",
    CL,
    line(2),
    'x value "3.5e38" is outside the range of a 32-bit float',
    b"x,y,z\n3.5e38,0,0\n",
)
case(
    "c_header_no_x.csv",
    CL,
    line(1),
    'the header names no column "x"',
    b"a,b,c\n1,2,3\n",
)
case(
    "c_bad_status.csv",
    CL,
    line(2),
    'unknown status "maybe"',
    b"x,y,z,status\n1,2,3,maybe\n",
)
case(
    "c_latin1.csv",
    CL,
    line(3),
    "not UTF-8 text",
    b"x,y,z\n1,2,3\n4,5,\xb5\n",
)
case(
    "c_binary_garbage.xyz",
    CL,
    line(1),
    "not UTF-8 text",
    b"\x89\x00\xff" + bytes(rng.randrange(256) for _ in range(400)),
)
case(
    "c_width_does_not_divide.csv",
    CL + " --width 4",
    FILE,
    "6 points do not fill rows of --width 4",
    b"x,y,z\n" + b"".join(f"{i},{i},{i}\n".encode() for i in range(6)),
)
case(
    "c_unknown_extension.obj",
    CL,
    FILE,
    "unknown point cloud format",
    b"v 1 2 3\n",
)

# ---------------------------------------------------------------- depth PNG


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


SIG = b"\x89PNG\r\n\x1a\n"


def png(w, h, depth=16, colour=0, rows=None):
    ihdr = struct.pack(">IIBBBBB", w, h, depth, colour, 0, 0, 0)
    if rows is None:
        rows = b"".join(b"\x00" + b"\x03\xe8" * w for _ in range(h))
    return SIG + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b"")


case("d_missing.png", CL, FILE, "cannot read", None)
case("d_empty.png", CL, FILE, "the file is empty", b"")
case("d_gif_renamed.png", CL, byte(0), "not a PNG file (no PNG signature)", b"GIF89a\x01\x00")
good = png(8, 6)
cut = good[: len(good) - 20]
case("d_truncated.png", CL, byte(len(cut)), "truncated PNG", cut)
case(
    "d_rgb8.png",
    CL,
    FILE,
    "expected a 16-bit greyscale depth image, found Rgb of 8 bits",
    png(4, 4, depth=8, colour=2, rows=b"".join(b"\x00" + b"\x10\x20\x30" * 4 for _ in range(4))),
)
case(
    "d_grey8.png",
    CL,
    FILE,
    "expected a 16-bit greyscale depth image, found Grayscale of 8 bits",
    png(4, 4, depth=8, rows=b"".join(b"\x00" + b"\x10" * 4 for _ in range(4))),
)
# 100000 x 100000 16-bit pixels is 20 GB; the file has a few dozen bytes of IDAT.
f = png(100000, 100000, rows=b"\x00" + b"\x00\x00" * 16)
case(
    "d_huge_declared_size.png",
    CL,
    byte(16),
    "the image declares 100000 x 100000 pixels",
    f,
)
# 4000 x 4000 is within the pixel limit, but 32 MB of samples cannot come from 40 bytes.
f = png(4000, 4000, rows=b"\x00" + b"\x00\x00" * 16)
case(
    "d_size_exceeds_data.png",
    CL,
    byte(16),
    "the image declares 4000 x 4000 pixels: 32004000 bytes of samples cannot come from",
    f,
)
b = bytearray(good)
b[29] ^= 0xFF  # the last byte of IHDR's CRC (8 signature + 4 + 4 + 13 data)
case("d_bad_crc.png", CL, byte(8), 'chunk "IHDR": CRC mismatch', bytes(b))
case(
    "d_zero_width.png",
    CL,
    byte(16),
    "the image declares 0 x 4 pixels",
    png(0, 4, rows=b"\x00" * 4),
)
case(
    "d_garbage_after_signature.png",
    CL,
    byte(8),
    'the first chunk is "IHDX", not IHDR',
    SIG + b"\x00\x00\x00\x0dIHDX" + bytes(rng.randrange(256) for _ in range(100)),
)
# Fewer rows in IDAT than IHDR declares.
case(
    "d_short_image_data.png",
    CL,
    FILE,
    "bad PNG",
    png(8, 6, rows=b"".join(b"\x00" + b"\x03\xe8" * 8 for _ in range(3))),
)


def main():
    for name in os.listdir(HERE):
        if name not in ("make_corpus.py", "expected.txt", "README.md"):
            os.remove(os.path.join(HERE, name))
    names = set()
    rows = []
    for name, cmd, where, expect, data in CASES:
        assert name not in names, name
        names.add(name)
        if data is not None:
            with open(os.path.join(HERE, name), "wb") as fh:
                fh.write(data)
        rows.append(f"{name}\t{cmd}\t{where}\t{expect}\n")
    with open(os.path.join(HERE, "expected.txt"), "w") as fh:
        fh.write(
            "# Bad input corpus: FILE<TAB>SUBCOMMAND<TAB>WHERE<TAB>MESSAGE SUBSTRING.\n"
            "# WHERE is file, line N or byte N. Written by make_corpus.py; a file named\n"
            "# here but absent is the missing-file case.\n"
        )
        fh.writelines(rows)
    print(f"{len(rows)} cases")


main()
