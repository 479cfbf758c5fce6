#!/usr/bin/env python3
"""Writes interlaced_rgba16.png: 1024 x 1024 RGBA, 16 bits a channel, Adam7-interlaced. Texel (x, y), y from the
top: R = (x // 128) * 0x2000, G = (y // 128) * 0x2000, B = 0x8080, A = 0xFFFF. Interlaced rows carry a filter byte
per pass, so its inflated data is longer than the plain image's and stb's inflate grows its buffer once, to twice
the image: the largest allocation a real PNG asks of apex's bounded decoder (tests/test_track_library.cpp)."""
import struct, zlib

W = H = 1024
PASSES = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]

def texel(x, y):
    return struct.pack('>HHHH', (x // 128) * 0x2000, (y // 128) * 0x2000, 0x8080, 0xFFFF)

raw = bytearray()
for x0, y0, dx, dy in PASSES:
    for y in range(y0, H, dy):
        xs = range(x0, W, dx)
        if len(xs) == 0:
            continue
        raw += b'\0' + b''.join(texel(x, y) for x in xs)

def chunk(kind, data):
    return struct.pack('>I', len(data)) + kind + data + struct.pack('>I', zlib.crc32(kind + data) & 0xFFFFFFFF)

png = (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', struct.pack('>IIBBBBB', W, H, 16, 6, 0, 0, 1)) +
       chunk(b'IDAT', zlib.compress(bytes(raw), 9)) + chunk(b'IEND', b''))
open(__file__.replace('.py', '.png'), 'wb').write(png)
