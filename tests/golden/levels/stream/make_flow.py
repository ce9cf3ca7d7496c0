#!/usr/bin/env python3
# Writes flow.png for the stream golden level: the pool's 129x129 grid (0.5 m spacing), a
# stream 12 m wide flowing along +x at up to 1.5 m/s through the pool's middle (z = 32 m),
# fading to still water 6 m either side, so the blend surface between the two states shows.
# Encoding (docs/level-format.md "Flow map"): 16-bit v = (s - 32768) / 32767 * 10 m/s.
import math, struct, zlib

SIDE, SPACING_M, MAX_M_S = 129, 0.5, 10.0

def stored(v):
    return int(round(32768 + max(-MAX_M_S, min(MAX_M_S, v)) / MAX_M_S * 32767))

rows = []
for j in range(SIDE):
    z = j * SPACING_M
    d = abs(z - 32.0)
    speed = 1.5 if d <= 6.0 else max(0.0, 1.5 * (1.0 - (d - 6.0) / 6.0))
    # A gentle bend: the stream turns a little towards +z downstream.
    row = b"\x00"
    for i in range(SIDE):
        x = i * SPACING_M
        angle = 0.25 * math.sin(x / 64.0 * math.pi)
        row += struct.pack(">HH", stored(speed * math.cos(angle)), stored(speed * math.sin(angle)))
    rows.append(row)

def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

png = b"\x89PNG\r\n\x1a\n"
png += chunk(b"IHDR", struct.pack(">IIBBBBB", SIDE, SIDE, 16, 4, 0, 0, 0))  # grey+alpha, 16-bit
png += chunk(b"IDAT", zlib.compress(b"".join(rows), 9))
png += chunk(b"IEND", b"")
open("flow.png", "wb").write(png)
