#!/usr/bin/env python3
"""Writes the example textures: a wooden floor, a crate's diffuse and specular maps, and a checker.

    wood-floor.png        256x256 colour map (sRGB): boards running along u, four boards a tile
                          high, staggered joints, grain from tileable value noise
    crate-diffuse.png     256x256 colour map (sRGB): four vertical pine boards in a steel frame
                          with rivets, like the crate of LearnOpenGL's lighting-maps chapter
    crate-specular.png    256x256 data map (linear, grey): the frame and rivets bright, the wood
                          nearly black, so only the metal shines
    checker.png           256x256 colour map (sRGB): 8x8 light and dark squares and a red line
                          along u = 0, which shows where a sphere's seam runs

Every texture tiles seamlessly (the noise lattices wrap at the tile size), so a repeat wrap with a
uv_scale above 1 shows no edges. The colour maps are palette PNGs: each colour comes from a few
ramps of at most 256 entries in all, which keeps every file small (<= 64 KiB); the specular map is
an 8-bit grey PNG. Rows are written top row first, as PNG stores them: v = 1 is the top of each
picture.

Only the standard library is used (zlib and struct write the PNGs).
Usage: python3 make_textures.py [OUT_DIR]   (default: the folder of this script)
Deterministic: the same script always writes the same bytes.
"""
import math
import os
import struct
import sys
import zlib

SIZE = 256


# --- PNG ---------------------------------------------------------------------------------------

def _chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def _filtered_rows(rows, bytes_per_pixel):
    """Each row with the PNG filter (0..4) that gives the smallest sum of |signed bytes|."""
    out = bytearray()
    previous = bytes(len(rows[0]))
    for row in rows:
        candidates = []
        for kind in range(5):
            f = bytearray(len(row))
            for i, x in enumerate(row):
                a = row[i - bytes_per_pixel] if i >= bytes_per_pixel else 0
                b = previous[i]
                c = previous[i - bytes_per_pixel] if i >= bytes_per_pixel else 0
                if kind == 0:
                    p = 0
                elif kind == 1:
                    p = a
                elif kind == 2:
                    p = b
                elif kind == 3:
                    p = (a + b) // 2
                else:
                    pa, pb, pc = abs(b - c), abs(a - c), abs(a + b - 2 * c)
                    p = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                f[i] = (x - p) & 0xFF
            cost = sum(v if v < 128 else 256 - v for v in f)
            candidates.append((cost, kind, f))
        _, kind, f = min(candidates, key=lambda t: (t[0], t[1]))
        out.append(kind)
        out += f
        previous = row
    return bytes(out)


def write_png(path, width, height, rows, colour_type, palette=None):
    """rows: `height` byte strings, top row first; colour_type 0 (grey) or 3 (palette)."""
    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    png = b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header)
    if colour_type == 3:
        png += _chunk(b"PLTE", b"".join(bytes(c) for c in palette))
        data = b"".join(b"\x00" + bytes(r) for r in rows)  # palette images: no filter works best
    else:
        data = _filtered_rows([bytes(r) for r in rows], 1)
    png += _chunk(b"IDAT", zlib.compress(data, 9)) + _chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)
    return len(png)


# --- noise -------------------------------------------------------------------------------------

def _hash(ix, iy, seed):
    h = (ix * 374761393 + iy * 668265263 + seed * 2147483647) & 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    return ((h ^ (h >> 16)) & 0xFFFF) / 65535.0


def value_noise(x, y, cell_x, cell_y, seed):
    """Smooth value noise in [0, 1] on a lattice of cell_x x cell_y pixels that wraps at SIZE."""
    period_x, period_y = SIZE // cell_x, SIZE // cell_y
    fx, fy = x / cell_x, y / cell_y
    ix, iy = math.floor(fx), math.floor(fy)
    tx, ty = fx - ix, fy - iy
    sx, sy = tx * tx * (3 - 2 * tx), ty * ty * (3 - 2 * ty)

    def corner(dx, dy):
        return _hash((ix + dx) % period_x, (iy + dy) % period_y, seed)

    top = corner(0, 0) + (corner(1, 0) - corner(0, 0)) * sx
    bottom = corner(0, 1) + (corner(1, 1) - corner(0, 1)) * sx
    return top + (bottom - top) * sy


# --- palettes ----------------------------------------------------------------------------------

class Palette:
    """Ramps of colours; shade(ramp, t) is the index of the ramp's entry nearest t in [0, 1]."""

    def __init__(self):
        self.colours = []
        self.ramps = {}

    def add_ramp(self, name, dark, light, entries):
        self.ramps[name] = (len(self.colours), entries)
        for k in range(entries):
            t = k / (entries - 1)
            self.colours.append(tuple(round(d + (l - d) * t) for d, l in zip(dark, light)))
        assert len(self.colours) <= 256

    def shade(self, name, t):
        first, entries = self.ramps[name]
        t = min(max(t, 0.0), 1.0)
        return first + round(t * (entries - 1))


def clamp01(t):
    return min(max(t, 0.0), 1.0)


# --- the wooden floor --------------------------------------------------------------------------

def wood_grain(x, y, board, board_height, seed):
    """Brightness in [0, 1] of wood grain running along x, for a board `board_height` px high."""
    local = (y % board_height) / board_height
    warp = value_noise(x, y, 64, 8, seed) * 2.2 + value_noise(x, y, 16, 4, seed + 1) * 0.4
    rings = 0.5 + 0.5 * math.sin(2 * math.pi * (local * 2.5 + warp + board * 0.37))
    rings = rings ** 3
    streaks = value_noise(x, y, 32, 2, seed + 2)
    return 0.22 * (rings - 0.5) + 0.10 * (streaks - 0.5)


def make_wood_floor():
    palette = Palette()
    palette.add_ramp("wood", (34, 19, 9), (214, 158, 98), 160)
    board_height = SIZE // 4
    rows = []
    for row in range(SIZE):
        y = row
        board = y // board_height
        # Joints: each board is half a tile long, the rows staggered.
        joint = (board * 83) % (SIZE // 2)
        tone = 0.52 + 0.16 * (_hash(board, 0, 11) - 0.5)
        local = y % board_height
        line = []
        for x in range(SIZE):
            length_index = ((x - joint) % SIZE) // (SIZE // 2)
            piece_tone = tone + 0.10 * (_hash(board, length_index, 12) - 0.5)
            t = piece_tone + wood_grain(x + 37 * length_index, y, board * 2 + length_index, board_height, 5)
            if local < 2 or (x - joint) % (SIZE // 2) < 2:
                t = 0.02 + 0.03 * value_noise(x, y, 8, 8, 9)  # the dark gap between boards
            elif local < 4:
                t -= 0.08  # a worn edge beside the gap
            line.append(palette.shade("wood", t))
        rows.append(line)
    return palette, rows


# --- the crate ---------------------------------------------------------------------------------

FRAME = 22          # width of the steel frame, px
RIVET_RADIUS = 4.5
RIVETS = [(FRAME / 2, FRAME / 2), (SIZE / 2, FRAME / 2), (SIZE - FRAME / 2, FRAME / 2),
          (FRAME / 2, SIZE / 2), (SIZE - FRAME / 2, SIZE / 2),
          (FRAME / 2, SIZE - FRAME / 2), (SIZE / 2, SIZE - FRAME / 2), (SIZE - FRAME / 2, SIZE - FRAME / 2)]


def crate_part(x, y):
    """('rivet', r), ('frame', edge_distance) or ('wood', None) for pixel centre (x + 0.5, y + 0.5)."""
    cx, cy = x + 0.5, y + 0.5
    for rx, ry in RIVETS:
        r = math.hypot(cx - rx, cy - ry)
        if r <= RIVET_RADIUS:
            return "rivet", r / RIVET_RADIUS
    edge = min(cx, cy, SIZE - cx, SIZE - cy)
    if edge < FRAME:
        return "frame", edge
    return "wood", None


def brushed(x, y, edge):
    """Brushed steel: streaks along the frame's direction, darker bevels at its two borders."""
    horizontal = min(y + 0.5, SIZE - y - 0.5) < min(x + 0.5, SIZE - x - 0.5)
    streak = value_noise(x, y, 32, 1, 21) if horizontal else value_noise(x, y, 1, 32, 21)
    bevel = 1.0 - 0.35 * math.exp(-edge / 1.5) - 0.30 * math.exp(-(FRAME - edge) / 1.5)
    return clamp01((0.55 + 0.25 * (streak - 0.5)) * bevel + 0.05)


def make_crate():
    palette = Palette()
    palette.add_ramp("wood", (48, 28, 12), (222, 170, 104), 128)
    palette.add_ramp("metal", (38, 40, 44), (214, 218, 224), 112)
    board_width = (SIZE - 2 * FRAME) / 4
    diffuse, specular = [], []
    for y in range(SIZE):
        colour_row, specular_row = [], []
        for x in range(SIZE):
            part, value = crate_part(x, y)
            if part == "rivet":
                light = 0.85 - 0.45 * value * value  # a dome: bright in the middle
                colour_row.append(palette.shade("metal", light))
                specular_row.append(round(255 * clamp01(1.0 - 0.25 * value)))
            elif part == "frame":
                b = brushed(x, y, value)
                colour_row.append(palette.shade("metal", b))
                specular_row.append(round(255 * clamp01(0.55 + 0.45 * b)))
            else:
                # Vertical boards: grain runs along v (swap the axes of wood_grain).
                u = x - FRAME
                board = int(u // board_width)
                local = u - board * board_width
                tone = 0.55 + 0.14 * (_hash(board, 3, 31) - 0.5)
                t = tone + wood_grain(y, int(local * SIZE / board_width) % SIZE, board, SIZE, 41 + board)
                shine = 14
                if local < 2 or local > board_width - 1.5:
                    t, shine = 0.03, 2  # gaps between the boards
                elif min(x, y, SIZE - 1 - x, SIZE - 1 - y) < FRAME + 3:
                    t -= 0.18  # the frame's shadow on the wood
                    shine = 6
                colour_row.append(palette.shade("wood", t))
                specular_row.append(shine)
        diffuse.append(colour_row)
        specular.append(specular_row)
    return palette, diffuse, specular


# --- the checker -------------------------------------------------------------------------------

def make_checker():
    palette = Palette()
    palette.colours = [(232, 230, 224), (44, 46, 52), (200, 30, 30)]
    square = SIZE // 8
    rows = []
    for y in range(SIZE):
        line = []
        for x in range(SIZE):
            if x < 2:
                line.append(2)  # the red line along u = 0
            else:
                line.append(((x // square) + (y // square)) % 2)
        rows.append(line)
    return palette, rows


def main():
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    sizes = {}
    palette, rows = make_wood_floor()
    sizes["wood-floor.png"] = write_png(os.path.join(out_dir, "wood-floor.png"), SIZE, SIZE, rows, 3, palette.colours)
    palette, diffuse, specular = make_crate()
    sizes["crate-diffuse.png"] = write_png(os.path.join(out_dir, "crate-diffuse.png"), SIZE, SIZE, diffuse, 3,
                                           palette.colours)
    sizes["crate-specular.png"] = write_png(os.path.join(out_dir, "crate-specular.png"), SIZE, SIZE, specular, 0)
    palette, rows = make_checker()
    sizes["checker.png"] = write_png(os.path.join(out_dir, "checker.png"), SIZE, SIZE, rows, 3, palette.colours)
    for name, size in sizes.items():
        print(f"{name}: {size} bytes")
        if size > 64 * 1024:
            sys.exit(f"{name} is {size} bytes, over the 64 KiB the examples allow")


if __name__ == "__main__":
    main()
