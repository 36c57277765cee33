#!/usr/bin/env python3
"""Writes the fuzzers' seed corpora: tiny handmade files, one per format feature the decoders
have (PNG colour types and interlacing, baseline and progressive JPEG, BMP, TGA raw and RLE,
Radiance HDR flat and RLE, PNM 8/16-bit, GIF, PSD raw and RLE, Softimage PIC; OBJ, glTF with
data: URIs, GLB with an embedded texture, lights, cameras, texture transforms).

Deterministic: running it again rewrites the same bytes. Pipeline seeds are pipelines/*.json
plus the hand-written cases in fuzz/corpus/fuzz_pipeline/ (not generated here).

Usage: python3 fuzz/make_seeds.py   (from anywhere)
"""
import base64
import json
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
CORPUS = os.path.join(HERE, "corpus")


def write(target, name, data):
    d = os.path.join(CORPUS, target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data)


# ---- PNG ------------------------------------------------------------------------------------

def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def png(width, height, color_type, bit_depth, rows, palette=None, trns=None, interlace=0):
    """rows: list of raw scanline bytes (without filter byte) for a non-interlaced image, or for
    interlace=1 the list of (pass rows) already split by Adam7."""
    raw = b""
    if interlace == 0:
        for r in rows:
            raw += b"\x00" + r
    else:
        for pass_rows in rows:
            for r in pass_rows:
                raw += b"\x00" + r
    out = b"\x89PNG\r\n\x1a\n"
    out += png_chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0,
                                          interlace))
    if palette:
        out += png_chunk(b"PLTE", palette)
    if trns:
        out += png_chunk(b"tRNS", trns)
    out += png_chunk(b"IDAT", zlib.compress(raw, 9))
    out += png_chunk(b"IEND", b"")
    return out


def png_filtered_rgba(width, height):
    """RGBA8 with every PNG filter type used once per row (sub, up, average, paeth)."""
    bpp = 4
    px = [[((x * 40 + y * 7) & 255, (y * 50) & 255, (x * y * 13) & 255, 200 + x)
           for x in range(width)] for y in range(height)]
    prev = bytes(width * bpp)
    raw = b""
    for y in range(height):
        cur = bytes(c for p in px[y] for c in p)
        f = y % 5
        line = bytearray()
        for i in range(len(cur)):
            a = cur[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 0:
                pred = 0
            elif f == 1:
                pred = a
            elif f == 2:
                pred = b
            elif f == 3:
                pred = (a + b) // 2
            else:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
            line.append((cur[i] - pred) & 255)
        raw += bytes([f]) + bytes(line)
        prev = cur
    out = b"\x89PNG\r\n\x1a\n"
    out += png_chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
    out += png_chunk(b"IDAT", zlib.compress(raw, 9))
    out += png_chunk(b"IEND", b"")
    return out


def adam7_passes(width, height, pixel_bytes_fn):
    starts = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2),
              (0, 1, 1, 2)]
    passes = []
    for x0, y0, dx, dy in starts:
        rows = []
        for y in range(y0, height, dy):
            xs = list(range(x0, width, dx))
            if xs:
                rows.append(b"".join(pixel_bytes_fn(x, y) for x in xs))
        passes.append(rows)
    return passes


# ---- JPEG (baseline and progressive, standard Huffman tables) -------------------------------

ZIGZAG = [0, 1, 8, 16, 9, 2, 3, 10, 17, 24, 32, 25, 18, 11, 4, 5, 12, 19, 26, 33, 40, 48, 41, 34,
          27, 20, 13, 6, 7, 14, 21, 28, 35, 42, 49, 56, 57, 50, 43, 36, 29, 22, 15, 23, 30, 37, 44,
          51, 58, 59, 52, 45, 38, 31, 39, 46, 53, 60, 61, 54, 47, 55, 62, 63]
QUANT = [16, 11, 10, 16, 24, 40, 51, 61, 12, 12, 14, 19, 26, 58, 60, 55, 14, 13, 16, 24, 40, 57,
         69, 56, 14, 17, 22, 29, 51, 87, 80, 62, 18, 22, 37, 56, 68, 109, 103, 77, 24, 35, 55, 64,
         81, 104, 113, 92, 49, 64, 78, 87, 103, 121, 120, 101, 72, 92, 95, 98, 112, 100, 103, 99]
DC_BITS = [0, 1, 5, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0]
DC_VALS = list(range(12))
AC_BITS = [0, 2, 1, 3, 3, 2, 4, 3, 5, 5, 4, 4, 0, 0, 1, 0x7D]
# Any order of the 162 (run, size) symbols with these counts is a valid table.
AC_VALS = [0x01, 0x02, 0x03, 0x00, 0x04, 0x11, 0x05, 0x12, 0x21, 0x31, 0x41, 0x06, 0x13, 0x51,
           0x61, 0x07, 0x22, 0x71, 0x14, 0x32, 0x81, 0x91, 0xA1, 0x08, 0x23, 0x42, 0xB1, 0xC1,
           0x15, 0x52, 0xD1, 0xF0, 0x24, 0x33, 0x62, 0x72, 0x82, 0x09, 0x0A]
AC_VALS += [(r << 4) | s for r in range(16) for s in range(1, 11) if ((r << 4) | s) not in AC_VALS]
assert len(AC_VALS) == 162 and len(set(AC_VALS)) == 162


def huff_codes(bits, vals):
    codes, code, k = {}, 0, 0
    for length in range(1, 17):
        for _ in range(bits[length - 1]):
            codes[vals[k]] = (code, length)
            code += 1
            k += 1
        code <<= 1
    return codes


DC_CODES, AC_CODES = huff_codes(DC_BITS, DC_VALS), huff_codes(AC_BITS, AC_VALS)


class BitWriter:
    def __init__(self):
        self.out, self.acc, self.n = bytearray(), 0, 0

    def put(self, value, length):
        for i in range(length - 1, -1, -1):
            self.acc = (self.acc << 1) | ((value >> i) & 1)
            self.n += 1
            if self.n == 8:
                self.out.append(self.acc)
                if self.acc == 0xFF:
                    self.out.append(0)
                self.acc, self.n = 0, 0

    def flush(self):
        while self.n:
            self.put(1, 1)
        return bytes(self.out)


def magnitude(v):
    size = 0 if v == 0 else int(abs(v)).bit_length()
    bits = v if v >= 0 else v + (1 << size) - 1
    return size, bits


def fdct_quant(block):
    out = [0] * 64
    for v in range(8):
        for u in range(8):
            s = 0.0
            for y in range(8):
                for x in range(8):
                    s += (block[y * 8 + x] - 128) * math.cos((2 * x + 1) * u * math.pi / 16) * \
                        math.cos((2 * y + 1) * v * math.pi / 16)
            cu = 1 / math.sqrt(2) if u == 0 else 1
            cv = 1 / math.sqrt(2) if v == 0 else 1
            out[v * 8 + u] = int(round(0.25 * cu * cv * s / QUANT[v * 8 + u]))
    return [out[ZIGZAG[i]] for i in range(64)]  # zigzag order


def plane_blocks(plane, w, h):
    """8x8 blocks of a plane (w, h multiples of 8), row-major block order."""
    blocks = {}
    for by in range(h // 8):
        for bx in range(w // 8):
            blocks[(bx, by)] = fdct_quant([plane[(by * 8 + y) * w + bx * 8 + x]
                                           for y in range(8) for x in range(8)])
    return blocks


def encode_ac(bw, coefs, lo, hi):
    run = 0
    for k in range(lo, hi + 1):
        c = coefs[k]
        if c == 0:
            run += 1
            continue
        while run > 15:
            bw.put(*AC_CODES[0xF0])
            run -= 16
        size, bits = magnitude(c)
        bw.put(*AC_CODES[(run << 4) | size])
        bw.put(bits, size)
        run = 0
    if run:
        bw.put(*AC_CODES[0x00])  # EOB (EOB0 in a progressive scan: a run of one block)


def encode_dc(bw, diff):
    size, bits = magnitude(diff)
    bw.put(*DC_CODES[size])
    bw.put(bits, size)


def jpeg_tables():
    dqt = b"\xFF\xDB" + struct.pack(">H", 67) + b"\x00" + bytes(QUANT[ZIGZAG[i]] for i in range(64))
    dht = b""
    for cls_id, bits, vals in ((0x00, DC_BITS, DC_VALS), (0x10, AC_BITS, AC_VALS)):
        body = bytes([cls_id]) + bytes(bits) + bytes(vals)
        dht += b"\xFF\xC4" + struct.pack(">H", 2 + len(body)) + body
    return dqt, dht


def jpeg_color_420(w=16, h=16, restart=0):
    """Baseline YCbCr 4:2:0, interleaved, optional restart interval (in MCUs)."""
    Y, Cb, Cr = [], [], []
    for y in range(h):
        for x in range(w):
            r, g, b = (x * 16) & 255, (y * 16) & 255, ((x + y) * 8) & 255
            Y.append(int(0.299 * r + 0.587 * g + 0.114 * b))
    for y in range(h // 2):
        for x in range(w // 2):
            Cb.append(128 + (x * 9) % 60)
            Cr.append(128 - (y * 7) % 50)
    yb, cbb, crb = plane_blocks(Y, w, h), plane_blocks(Cb, w // 2, h // 2), \
        plane_blocks(Cr, w // 2, h // 2)
    dqt, dht = jpeg_tables()
    sof = b"\xFF\xC0" + struct.pack(">HBHHB", 17, 8, h, w, 3) + bytes(
        [1, 0x22, 0, 2, 0x11, 0, 3, 0x11, 0])
    dri = b"\xFF\xDD" + struct.pack(">HH", 4, restart) if restart else b""
    sos = b"\xFF\xDA" + struct.pack(">HB", 12, 3) + bytes([1, 0x00, 2, 0x00, 3, 0x00, 0, 63, 0])
    segments = []
    bw, pred, mcu = BitWriter(), [0, 0, 0], 0
    for my in range(h // 16):
        for mx in range(w // 16):
            if restart and mcu and mcu % restart == 0:
                segments.append(bw.flush())
                bw, pred = BitWriter(), [0, 0, 0]
            for by in range(2):
                for bx in range(2):
                    c = yb[(mx * 2 + bx, my * 2 + by)]
                    encode_dc(bw, c[0] - pred[0])
                    pred[0] = c[0]
                    encode_ac(bw, c, 1, 63)
            for ci, blocks in ((1, cbb), (2, crb)):
                c = blocks[(mx, my)]
                encode_dc(bw, c[0] - pred[ci])
                pred[ci] = c[0]
                encode_ac(bw, c, 1, 63)
            mcu += 1
    segments.append(bw.flush())
    data = b""
    for i, s in enumerate(segments):
        data += s
        if i + 1 < len(segments):
            data += bytes([0xFF, 0xD0 + i % 8])
    return b"\xFF\xD8" + dqt + dht + sof + dri + sos + data + b"\xFF\xD9"


def jpeg_gray_progressive(w=16, h=16):
    """Progressive grayscale: a DC scan, then two AC spectral bands (no successive approx.)."""
    plane = [((x * 13) ^ (y * 29)) & 255 for y in range(h) for x in range(w)]
    blocks = plane_blocks(plane, w, h)
    order = [(bx, by) for by in range(h // 8) for bx in range(w // 8)]
    dqt, dht = jpeg_tables()
    sof = b"\xFF\xC2" + struct.pack(">HBHHB", 11, 8, h, w, 1) + bytes([1, 0x11, 0])
    scans = b""
    for ss, se in ((0, 0), (1, 5), (6, 63)):
        sos = b"\xFF\xDA" + struct.pack(">HB", 8, 1) + bytes([1, 0x00, ss, se, 0])
        bw, pred = BitWriter(), 0
        for key in order:
            c = blocks[key]
            if ss == 0:
                encode_dc(bw, c[0] - pred)
                pred = c[0]
            else:
                encode_ac(bw, c, ss, se)
        scans += sos + bw.flush()
    return b"\xFF\xD8" + dqt + dht + sof + scans + b"\xFF\xD9"


# ---- BMP / TGA / PNM / HDR / GIF / PSD / PIC -------------------------------------------------

def bmp24(w, h):
    row_bytes = (w * 3 + 3) & ~3
    pixels = b""
    for y in range(h):
        row = b"".join(bytes([(x * 60) & 255, (y * 90) & 255, 128]) for x in range(w))
        pixels += row + bytes(row_bytes - len(row))
    header = struct.pack("<2sIHHI", b"BM", 54 + len(pixels), 0, 0, 54)
    info = struct.pack("<IiiHHIIiiII", 40, w, h, 1, 24, 0, len(pixels), 2835, 2835, 0, 0)
    return header + info + pixels


def bmp32_bitfields(w, h, v4):
    """32-bit BI_BITFIELDS, top-down: a BITMAPINFOHEADER + 3 masks, or a V4 header (alpha mask)."""
    pixels = b"".join(struct.pack("<I", (x * 0x10203) ^ (y * 0x30201) | 0xFF000000)
                      for y in range(h) for x in range(w))
    info = struct.pack("<IiiHHIIiiII", 108 if v4 else 40, w, -h, 1, 32, 3, len(pixels), 0, 0, 0, 0)
    info += struct.pack("<III", 0x00FF0000, 0x0000FF00, 0x000000FF)
    if v4:
        info += struct.pack("<I4s", 0xFF000000, b"BGRs") + bytes(36 + 12)
    off = 14 + len(info)
    return struct.pack("<2sIHHI", b"BM", off + len(pixels), 0, 0, off) + info + pixels


def bmp8_palette(w, h):
    palette = b"".join(bytes([i * 60 & 255, i * 20 & 255, 255 - i * 40 & 255, 0]) for i in range(4))
    row_bytes = (w + 3) & ~3
    pixels = b"".join(bytes([(x + y) % 4 for x in range(w)]) + bytes(row_bytes - w) for y in range(h))
    info = struct.pack("<IiiHHIIiiII", 40, w, h, 1, 8, 0, len(pixels), 0, 0, 4, 0)
    off = 14 + len(info) + len(palette)
    return struct.pack("<2sIHHI", b"BM", off + len(pixels), 0, 0, off) + info + palette + pixels


def tga(w, h, kind, bpp):
    header = struct.pack("<BBBHHBHHHHBB", 0, 0, kind, 0, 0, 0, 0, 0, w, h, bpp, 0x20 if bpp == 32 else 0)
    px = [bytes([(x * 70) & 255, (y * 70) & 255, 50] + ([255] if bpp == 32 else []))
          for y in range(h) for x in range(w)]
    if kind == 2:
        return header + b"".join(px)
    # RLE (type 10): one run packet, then raw packets
    body = bytes([0x80 | 1]) + px[0] + b"".join(bytes([0]) + p for p in px[2:])
    return header + body


def tga_colormapped(w, h):
    cmap = b"".join(bytes([i * 80 & 255, 255 - i * 60 & 255, 30]) for i in range(4))
    header = struct.pack("<BBBHHBHHHHBB", 0, 1, 1, 0, 4, 24, 0, 0, w, h, 8, 0)
    return header + cmap + bytes((x + y) % 4 for y in range(h) for x in range(w))


def pnm(kind, w, h, maxval):
    head = f"{kind}\n# facet seed\n{w} {h}\n{maxval}\n".encode()
    comps = 3 if kind == "P6" else 1
    if maxval > 255:
        data = b"".join(struct.pack(">H", (i * 4099) & 0xFFFF) for i in range(w * h * comps))
    else:
        data = bytes((i * 37) & 255 for i in range(w * h * comps))
    return head + data


def hdr_flat(w, h):
    head = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1.0\n\n" + f"-Y {h} +X {w}\n".encode()
    return head + b"".join(bytes([128 + x, 64 + y, 32, 129 + (x % 2)]) for y in range(h) for x in range(w))


def hdr_rle(w, h):
    """New-style RLE: each scanline 2,2,hi,lo then 4 channels of runs / dumps."""
    head = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n" + f"-Y {h} +X {w}\n".encode()
    body = b""
    for y in range(h):
        body += bytes([2, 2, w >> 8, w & 255])
        for ch in range(4):
            if ch == 3:
                body += bytes([128 + w, 130])  # one run of the exponent
            else:
                half = w // 2
                body += bytes([128 + half, 100 + ch * 20 + y])  # a run...
                body += bytes([w - half]) + bytes((x * 9 + ch) & 255 for x in range(w - half))  # a dump
    return head + body


def gif(w, h):
    """GIF89a, 4-colour global palette, LZW codes kept at 3 bits by clearing every two pixels."""
    pixels = [(x + y) % 4 for y in range(h) for x in range(w)]
    codes = []
    for i in range(0, len(pixels), 2):
        codes.append(4)  # clear
        codes.extend(pixels[i:i + 2])
    codes.append(5)  # end
    acc, n, data = 0, 0, bytearray()
    for c in codes:
        acc |= c << n
        n += 3
        while n >= 8:
            data.append(acc & 255)
            acc >>= 8
            n -= 8
    if n:
        data.append(acc & 255)
    palette = bytes([0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255])
    out = b"GIF89a" + struct.pack("<HHBBB", w, h, 0x81, 0, 0) + palette
    out += b"\x21\xF9\x04\x01\x00\x00\x03\x00"  # graphic control: transparent index 3
    out += b"\x2C" + struct.pack("<HHHHB", 0, 0, w, h, 0) + b"\x02"
    out += bytes([len(data)]) + bytes(data) + b"\x00\x3B"
    return out


def psd(w, h, rle):
    head = b"8BPS" + struct.pack(">H6xHIIHH", 1, 3, h, w, 8, 3)
    head += struct.pack(">I", 0) * 3  # colour mode, resources, layers: empty
    planes = [bytes(((x * 50 + y * 20 + c * 80) & 255) for y in range(h) for x in range(w))
              for c in range(3)]
    if not rle:
        return head + struct.pack(">H", 0) + b"".join(planes)
    # PackBits: per row one literal packet; byte counts table first
    rows = []
    for p in planes:
        for y in range(h):
            row = p[y * w:(y + 1) * w]
            rows.append(bytes([len(row) - 1]) + row)
    counts = b"".join(struct.pack(">H", len(r)) for r in rows)
    return head + struct.pack(">H", 1) + counts + b"".join(rows)


def pic(w, h):
    out = b"\x53\x80\xF6\x34" + b"facet seed".ljust(84, b"\0") + b"PICT"
    out += struct.pack(">HHIHH", w, h, 0x3F800000, 3, 0)
    out += bytes([1, 8, 0, 0xE0])  # chained: RGB uncompressed
    out += bytes([0, 8, 2, 0x10])  # alpha, mixed RLE
    for y in range(h):
        out += b"".join(bytes([(x * 40) & 255, (y * 40) & 255, 99]) for x in range(w))
        out += bytes([127 + w, 255])  # alpha: one repeated run over the row
    return out


def image_seeds():
    T = "fuzz_image"
    g = lambda x, y: bytes([(x * 30 + y * 50) & 255])
    rgb = lambda x, y: bytes([(x * 60) & 255, (y * 60) & 255, 77])
    rgba = lambda x, y: rgb(x, y) + bytes([255 - x * 20])
    # The first byte is the call: desired channels (low bits mod 5), 0x80 = force float.
    mode = {"ch0": b"\x00", "ch3": b"\x03", "ch4": b"\x04", "f4": b"\x84", "f0": b"\x80"}
    rows = lambda w, h, f: [b"".join(f(x, y) for x in range(w)) for y in range(h)]
    write(T, "png_gray8.bin", mode["ch0"] + png(3, 2, 0, 8, rows(3, 2, g)))
    write(T, "png_gray1.bin", mode["ch4"] + png(9, 2, 0, 1, [b"\xA5\x80", b"\x5A\x00"]))
    write(T, "png_gray16.bin", mode["ch3"] + png(2, 2, 0, 16, [b"\x12\x34\xFF\xFF", b"\x00\x01\x80\x00"]))
    write(T, "png_rgb8.bin", mode["ch0"] + png(4, 3, 2, 8, rows(4, 3, rgb)))
    write(T, "png_rgba8_filters.bin", mode["ch4"] + png_filtered_rgba(5, 5))
    write(T, "png_palette_trns.bin", mode["ch0"] + png(4, 2, 3, 2, [b"\x1B", b"\xE4"],
                                                        palette=bytes(range(12)), trns=b"\x00\x80"))
    write(T, "png_gray_alpha.bin", mode["f4"] + png(2, 2, 4, 8, [b"\x10\xFF\x20\x80", b"\x30\x00\x40\x40"]))
    write(T, "png_adam7.bin", mode["ch0"] + png(9, 9, 6, 8, adam7_passes(9, 9, rgba), interlace=1))
    write(T, "jpeg_420.bin", mode["ch0"] + jpeg_color_420())
    write(T, "jpeg_420_restart.bin", mode["ch4"] + jpeg_color_420(32, 16, restart=1))
    write(T, "jpeg_progressive.bin", mode["ch0"] + jpeg_gray_progressive())
    write(T, "bmp24.bin", mode["ch0"] + bmp24(3, 2))
    write(T, "bmp32_bitfields.bin", mode["ch4"] + bmp32_bitfields(2, 2, False))
    write(T, "bmp32_v4.bin", mode["ch0"] + bmp32_bitfields(3, 2, True))
    write(T, "bmp8_palette.bin", mode["ch3"] + bmp8_palette(5, 3))
    write(T, "tga24.bin", mode["ch0"] + tga(3, 2, 2, 24))
    write(T, "tga32_rle.bin", mode["ch4"] + tga(3, 2, 10, 32))
    write(T, "tga_colormap.bin", mode["ch0"] + tga_colormapped(3, 2))
    write(T, "pgm8.bin", mode["ch0"] + pnm("P5", 3, 2, 255))
    write(T, "ppm8.bin", mode["ch4"] + pnm("P6", 2, 2, 255))
    write(T, "pgm16.bin", mode["ch0"] + pnm("P5", 2, 2, 65535))
    write(T, "hdr_flat.bin", mode["f0"] + hdr_flat(3, 2))
    write(T, "hdr_rle.bin", mode["ch0"] + hdr_rle(10, 2))
    write(T, "hdr_rle_ch3.bin", mode["ch3"] + hdr_rle(12, 3))
    write(T, "gif.bin", mode["ch0"] + gif(3, 2))
    write(T, "psd_raw.bin", mode["ch0"] + psd(2, 2, False))
    write(T, "psd_rle.bin", mode["ch4"] + psd(3, 2, True))
    write(T, "pic.bin", mode["ch0"] + pic(2, 2))


# ---- models ---------------------------------------------------------------------------------

def f32s(values):
    return b"".join(struct.pack("<f", v) for v in values)


def tiny_gltf_parts(texture_png=None):
    """A quad (two triangles) with positions, normals, uvs, tangents and u16 indices; one
    material using every texture slot; a directional light; a perspective camera."""
    pos = f32s([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0])
    nrm = f32s([0, 0, 1] * 4)
    uv = f32s([0, 1, 1, 1, 1, 0, 0, 0])
    tan = f32s([1, 0, 0, 1] * 4)
    idx = struct.pack("<6H", 0, 1, 2, 0, 2, 3) + b"\0\0"
    blob = pos + nrm + uv + tan + idx
    views = [
        {"buffer": 0, "byteOffset": 0, "byteLength": 48, "target": 34962},
        {"buffer": 0, "byteOffset": 48, "byteLength": 48, "target": 34962},
        {"buffer": 0, "byteOffset": 96, "byteLength": 32, "target": 34962},
        {"buffer": 0, "byteOffset": 128, "byteLength": 64, "target": 34962},
        {"buffer": 0, "byteOffset": 192, "byteLength": 12, "target": 34963},
    ]
    if texture_png is not None:
        views.append({"buffer": 0, "byteOffset": len(blob), "byteLength": len(texture_png)})
        blob += texture_png
        blob += bytes((-len(blob)) % 4)
    accessors = [
        {"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC3"},
        {"bufferView": 2, "componentType": 5126, "count": 4, "type": "VEC2"},
        {"bufferView": 3, "componentType": 5126, "count": 4, "type": "VEC4"},
        {"bufferView": 4, "componentType": 5123, "count": 6, "type": "SCALAR"},
    ]
    tex = {"index": 0, "texCoord": 0,
           "extensions": {"KHR_texture_transform": {"offset": [0.5, 0], "rotation": 0.3, "scale": [2, 2]}}}
    material = {
        "name": "seed",
        "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.2, 0.1, 1], "metallicFactor": 0.5,
                                 "roughnessFactor": 0.4, "baseColorTexture": tex,
                                 "metallicRoughnessTexture": {"index": 0}},
        "normalTexture": {"index": 0, "scale": 0.7},
        "occlusionTexture": {"index": 0, "strength": 0.5},
        "emissiveTexture": {"index": 0}, "emissiveFactor": [1, 1, 0],
        "alphaMode": "MASK", "alphaCutoff": 0.3, "doubleSided": True,
        "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 2.0}},
    }
    doc = {
        "asset": {"version": "2.0", "generator": "facet fuzz seed"},
        "extensionsUsed": ["KHR_lights_punctual", "KHR_texture_transform", "KHR_materials_emissive_strength"],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"type": "directional", "color": [1, 0.9, 0.8], "intensity": 4.0, "name": "sun"}]}},
        "scene": 0,
        "scenes": [{"nodes": [0, 1, 2]}],
        "nodes": [
            {"mesh": 0, "name": "quad", "translation": [0, 0, -1], "rotation": [0, 0.3826834, 0, 0.9238795],
             "children": [3]},
            {"camera": 0, "translation": [0, 0.5, 3]},
            {"extensions": {"KHR_lights_punctual": {"light": 0}}, "rotation": [-0.3826834, 0, 0, 0.9238795]},
            {"mesh": 0, "scale": [0.5, 0.5, 0.5]},
        ],
        "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.05, "zfar": 50, "aspectRatio": 1.5}}],
        "meshes": [{"name": "quad", "primitives": [{
            "attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2, "TANGENT": 3},
            "indices": 4, "material": 0, "mode": 4}]}],
        "materials": [material],
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(blob)}],
    }
    if texture_png is not None:
        doc["images"] = [{"bufferView": 5, "mimeType": "image/png"}]
        doc["samplers"] = [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 33648}]
        doc["textures"] = [{"source": 0, "sampler": 0}]
    else:
        for key in ("baseColorTexture", "metallicRoughnessTexture"):
            del material["pbrMetallicRoughness"][key]
        for key in ("normalTexture", "occlusionTexture", "emissiveTexture"):
            del material[key]
    return doc, blob


def glb(doc, blob):
    js = json.dumps(doc, separators=(",", ":")).encode()
    js += b" " * ((-len(js)) % 4)
    body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(blob), 0x004E4942) + blob
    return struct.pack("<4sII", b"glTF", 2, 12 + len(body)) + body


def model_seeds():
    T = "fuzz_scene"
    tex = png(2, 2, 6, 8, [b"\xFF\x00\x00\xFF\x00\xFF\x00\xFF", b"\x00\x00\xFF\xFF\xFF\xFF\xFF\x80"])
    doc, blob = tiny_gltf_parts(tex)
    write(T, "quad_textured.glb", glb(doc, blob))
    doc, blob = tiny_gltf_parts(None)
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    write(T, "quad_datauri.gltf", json.dumps(doc, indent=1).encode())
    # Textured glTF: the image as a data: URI too.
    doc, blob = tiny_gltf_parts(tex)
    del doc["images"][0]["bufferView"]
    doc["images"][0]["uri"] = "data:image/png;base64," + base64.b64encode(tex).decode()
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(blob).decode()
    write(T, "quad_texture_datauri.gltf", json.dumps(doc, separators=(",", ":")).encode())
    # Minimal: one triangle, no indices, no material, float positions only.
    tri = f32s([0, 0, 0, 1, 0, 0, 0, 1, 0])
    mini = {"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                           "min": [0, 0, 0], "max": [1, 1, 0]}],
            "bufferViews": [{"buffer": 0, "byteLength": 36}],
            "buffers": [{"byteLength": 36}]}
    write(T, "triangle_min.glb", glb(mini, tri))
    write(T, "cube.obj", b"""# facet fuzz seed: a cube with normals, uvs, groups and a material reference
mtllib cube.mtl
o cube
v -1 -1 -1
v 1 -1 -1
v 1 1 -1
v -1 1 -1
v -1 -1 1
v 1 -1 1
v 1 1 1
v -1 1 1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 -1
vn 0 0 1
vn 0 -1 0
vn 0 1 0
vn -1 0 0
vn 1 0 0
g front
usemtl red
f 1/1/1 4/4/1 3/3/1 2/2/1
f 5/1/2 6/2/2 7/3/2 8/4/2
g sides
usemtl blue
s 1
f 1/1/3 2/2/3 6/3/3 5/4/3
f 4/1/4 8/2/4 7/3/4 3/4/4
f 1//5 5//5 8//5 4//5
f -7//6 -6//6 -2//6 -3//6
""")
    write(T, "triangle.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    write(T, "polyline_points.obj", b"v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 1\nl 1 2 3\np 4\nf 1 2 3 4\n")


def main():
    image_seeds()
    model_seeds()


if __name__ == "__main__":
    main()
