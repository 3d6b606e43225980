#!/usr/bin/env python3
"""Writes the env_image fuzz target's seeds: tiny Radiance HDR and OpenEXR files.

Run from the repository's root: python3 fuzz/make_env_seeds.py
The files are written by hand from the formats' specifications (Radiance's "Real Pixels"
RGBE encoding, Ward 1991; OpenEXR's file layout document), so that the seeds depend on no
renderer or library, and each is a few hundred bytes: small enough to mutate quickly.
"""
import math
import os
import struct

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "seeds", "env_image")

# a 4 x 2 sky: bright near the top, dim below, one hot texel
W, H = 4, 2
TEXELS = [
    [(1.0, 1.0, 1.2), (2.0, 2.0, 2.5), (40.0, 38.0, 30.0), (1.5, 1.5, 1.8)],
    [(0.2, 0.15, 0.1), (0.25, 0.2, 0.1), (0.3, 0.2, 0.1), (0.0, 0.0, 0.0)],
]


def rgbe(r, g, b):
    """Radiance's shared-exponent encoding of one texel."""
    m = max(r, g, b)
    if m < 1e-32:
        return bytes([0, 0, 0, 0])
    f, e = math.frexp(m)
    s = f * 256.0 / m
    return bytes([int(r * s), int(g * s), int(b * s), e + 128])


def hdr(signature):
    head = f"{signature}\nFORMAT=32-bit_rle_rgbe\n\n-Y {H} +X {W}\n".encode()
    # rows narrower than 8 texels are stored flat (no run-length encoding)
    body = b"".join(rgbe(*t) for row in TEXELS for t in row)
    return head + body


def hdr_rle():
    """An 8 x 1 image in the new run-length encoding: per channel, one run and one literal."""
    width = 8
    head = f"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 1 +X {width}\n".encode()
    line = bytes([2, 2, width >> 8, width & 0xFF])
    for value in (120, 110, 90, 129):  # r, g, b, exponent
        line += bytes([128 + 4, value])  # a run of 4
        line += bytes([4, value, value // 2, value // 3, value // 4])  # 4 literals
    # the exponent channel must stay meaningful: rewrite its literal bytes as 129
    return head + line[:-5] + bytes([4, 129, 129, 129, 129])


def attribute(name, kind, value):
    return name.encode() + b"\0" + kind.encode() + b"\0" + struct.pack("<i", len(value)) + value


def exr(pixel_type):
    """A scanline, uncompressed OpenEXR file of B, G, R channels (0 = u32, 1 = half, 2 = f32)."""
    size = {0: 4, 1: 2, 2: 4}[pixel_type]
    channels = b"".join(
        c.encode() + b"\0" + struct.pack("<iBBBBii", pixel_type, 0, 0, 0, 0, 1, 1) for c in "BGR"
    ) + b"\0"
    box = struct.pack("<iiii", 0, 0, W - 1, H - 1)
    header = (
        attribute("channels", "chlist", channels)
        + attribute("compression", "compression", bytes([0]))
        + attribute("dataWindow", "box2i", box)
        + attribute("displayWindow", "box2i", box)
        + attribute("lineOrder", "lineOrder", bytes([0]))
        + attribute("pixelAspectRatio", "float", struct.pack("<f", 1.0))
        + attribute("screenWindowCenter", "v2f", struct.pack("<ff", 0.0, 0.0))
        + attribute("screenWindowWidth", "float", struct.pack("<f", 1.0))
        + b"\0"
    )
    magic = struct.pack("<ii", 20000630, 2)
    chunks = []
    for y, row in enumerate(TEXELS):
        data = b""
        for c in (2, 1, 0):  # B, G, R: channels in alphabetical order
            for t in row:
                v = t[c]
                if pixel_type == 1:
                    data += struct.pack("<e", v)
                elif pixel_type == 2:
                    data += struct.pack("<f", v)
                else:
                    data += struct.pack("<I", int(v))
        assert len(data) == W * 3 * size
        chunks.append(struct.pack("<ii", y, len(data)) + data)
    start = len(magic) + len(header) + 8 * H
    offsets, at = [], start
    for c in chunks:
        offsets.append(at)
        at += len(c)
    table = b"".join(struct.pack("<Q", o) for o in offsets)
    return magic + header + table + b"".join(chunks)


def main():
    os.makedirs(HERE, exist_ok=True)
    files = {
        "sky.hdr": hdr("#?RADIANCE"),
        "sky-rgbe.hdr": hdr("#?RGBE"),
        "line-rle.hdr": hdr_rle(),
        "sky-half.exr": exr(1),
        "sky-float.exr": exr(2),
        "sky-uint.exr": exr(0),
    }
    for name, data in files.items():
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(data)
        print(f"{name}: {len(data)} bytes")


if __name__ == "__main__":
    main()
