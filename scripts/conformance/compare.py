"""Image metrics and contact sheets for the conformance harness (numpy + PIL)."""
import math

import numpy as np
from PIL import Image, ImageDraw


def load_rgb(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.uint8)


def psnr(a, b):
    """PSNR in dB over all pixels, 8-bit RGB; inf for identical images."""
    mse = np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2)
    return math.inf if mse == 0 else 10.0 * math.log10(255.0 ** 2 / mse)


def yiq_delta(a, b):
    """pixelmatch's colorDelta (Kotsarenko & Ramos YIQ metric) per pixel, opaque RGB 0..255."""
    a = a.astype(np.float64)
    b = b.astype(np.float64)

    def yiq(c):
        r, g, bl = c[..., 0], c[..., 1], c[..., 2]
        return (r * 0.29889531 + g * 0.58662247 + bl * 0.11448223,
                r * 0.59597799 - g * 0.27417610 - bl * 0.32180189,
                r * 0.21147017 - g * 0.52261711 + bl * 0.31114694)

    y1, i1, q1 = yiq(a)
    y2, i2, q2 = yiq(b)
    return 0.5053 * (y1 - y2) ** 2 + 0.299 * (i1 - i2) ** 2 + 0.1957 * (q1 - q2) ** 2


def mismatch(a, b, threshold=0.1):
    """Share of pixels whose YIQ delta exceeds pixelmatch's threshold (default 0.1, as in
    pixelmatch and model-viewer's render fidelity tools); no anti-aliasing detection."""
    d = yiq_delta(a, b)
    return d > 35215.0 * threshold * threshold


def coverage(a, b, clear):
    """Pixels where either image is not the flat background colour (within 2 levels)."""
    c = np.asarray(clear, dtype=np.int16)
    fa = np.any(np.abs(a.astype(np.int16) - c) > 2, axis=-1)
    fb = np.any(np.abs(b.astype(np.int16) - c) > 2, axis=-1)
    return fa | fb


def metrics(a, b, clear):
    mm = mismatch(a, b)
    cov = coverage(a, b, clear)
    ncov = int(cov.sum())
    return {
        "psnr": psnr(a, b),
        "psnr_model": psnr(a[cov], b[cov]) if ncov else math.inf,
        "mismatch": float(mm.mean()),
        "mismatch_model": float(mm[cov].mean()) if ncov else 0.0,
        "coverage": ncov / cov.size,
    }


def label(img, text):
    d = ImageDraw.Draw(img)
    d.rectangle([0, 0, 7 * len(text) + 6, 13], fill=(0, 0, 0))
    d.text((3, 1), text, fill=(255, 255, 255))


def sheet(facet, khronos, title, out_path):
    """Facet | Khronos | |difference| x 4, one row, labelled."""
    h, w = facet.shape[:2]
    diff = np.clip(np.abs(facet.astype(np.int16) - khronos.astype(np.int16)) * 4, 0, 255).astype(np.uint8)
    canvas = Image.new("RGB", (w * 3, h + 16), (24, 24, 24))
    for k, (img, name) in enumerate([(facet, "Facet"), (khronos, "Khronos"), (diff, "|diff| x4")]):
        tile = Image.fromarray(img)
        label(tile, name)
        canvas.paste(tile, (k * w, 16))
    ImageDraw.Draw(canvas).text((4, 2), title, fill=(230, 230, 230))
    canvas.save(out_path, quality=85)


def placeholder(w, h, text):
    img = Image.new("RGB", (w, h), (60, 0, 0))
    ImageDraw.Draw(img).text((6, h // 2 - 6), text[:44], fill=(255, 220, 220))
    return np.asarray(img)
