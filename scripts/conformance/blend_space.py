#!/usr/bin/python3
"""Which colour space a BLEND material is composited in: a measurement against the reference.

The Khronos renderer tone-maps and encodes in each draw's fragment shader and blends BLEND
materials over that encoded output; Facet blends in linear radiance and encodes once. This
script tells how much of a model's difference that is. It renders, with Facet and the harness's
punctual-mode settings, three copies of a prepared model (a harness work dir's
`punctual/models/NAME/model.gltf`): as it is (F), with the BLEND material made OPAQUE (the
surface's own colour, O) and without the nodes drawing only that material (what is behind, B).
Per pixel where O and B differ, Facet's alpha follows from its linear blend,
dec(F) = a·dec(O) + (1 − a)·dec(B) (dec = x^2.2); the reference's blend of the encoded values is
then predicted as a·O + (1 − a)·B. It prints the PSNR and mean difference of F and of that
prediction against the reference image, over those pixels and over the whole image.

  scripts/conformance/blend_space.py --gltf WORK/punctual/models/AlphaBlendModeTest/model.gltf \\
      --khronos WORK/punctual/AlphaBlendModeTest.khronos.png --material 1 [--facet build/bin/facet]
"""
import argparse
import copy
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import compare  # noqa: E402
import conformance  # noqa: E402


def render(facet, gltf, out, size):
    cmd = [facet, "render", "--scene", gltf, "--camera", "0", "--size", size, "--allow-unsupported",
           "--pipeline", conformance.MODES["punctual"]["pipeline"], "--out", out] + \
        conformance.MODES["punctual"]["facet_args"]
    subprocess.run(cmd, check=True, capture_output=True, env={**os.environ, "FACET_LOG": "warn"})
    return compare.load_rgb(out).astype(np.float64)


def psnr(x, y, mask=None):
    e = (x - y) ** 2
    e = e[mask] if mask is not None else e
    return 10 * np.log10(255.0 ** 2 / e.mean())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--gltf", required=True)
    ap.add_argument("--khronos", required=True)
    ap.add_argument("--material", type=int, required=True, help="index of the BLEND material")
    ap.add_argument("--facet", default=os.path.join(conformance.REPO, "build", "bin", "facet"))
    ap.add_argument("--size", default="320x240")
    args = ap.parse_args()

    g = json.load(open(args.gltf))
    if g["materials"][args.material].get("alphaMode") != "BLEND":
        sys.exit(f"blend_space: material {args.material} of {args.gltf} is not BLEND")
    opaque = copy.deepcopy(g)
    opaque["materials"][args.material]["alphaMode"] = "OPAQUE"
    behind = copy.deepcopy(g)
    only = {i for i, m in enumerate(behind["meshes"])
            if all(p.get("material") == args.material for p in m["primitives"])}
    for n in behind["nodes"]:
        if n.get("mesh") in only:
            del n["mesh"]
    # The copies sit beside the file, which their buffers and images are relative to.
    d = os.path.dirname(os.path.abspath(args.gltf))
    with tempfile.TemporaryDirectory() as tmp:
        imgs = []
        for tag, doc in (("as_is", g), ("opaque", opaque), ("behind", behind)):
            path = os.path.join(d, f"blend_space_{tag}.gltf")
            with open(path, "w") as f:
                json.dump(doc, f)
            try:
                imgs.append(render(args.facet, path, os.path.join(tmp, f"{tag}.png"), args.size))
            finally:
                os.remove(path)
    F, O, B = imgs
    K = compare.load_rgb(args.khronos).astype(np.float64)

    def dec(x):
        return (x / 255.0) ** 2.2

    mask = np.abs(O - B).max(axis=2) > 20  # where the surface differs from what is behind it
    ch = np.argmax(np.abs(O - B), axis=2)  # the best-conditioned channel gives the alpha
    yy, xx = np.indices(ch.shape)
    num = (dec(F) - dec(B))[yy, xx, ch]
    den = (dec(O) - dec(B))[yy, xx, ch]
    a = np.clip(num / np.where(np.abs(den) > 1e-6, den, 1.0), 0.0, 1.0)[..., None]
    predicted = a * O + (1.0 - a) * B
    whole = F.copy()
    whole[mask] = np.round(predicted[mask])
    print(f"blended surface, {int(mask.sum())} px: Facet vs reference {psnr(F, K, mask):.2f} dB "
          f"(mean {(F - K)[mask].mean():+.2f}/255); blended in encoded space {psnr(predicted, K, mask):.2f} dB "
          f"(mean {(predicted - K)[mask].mean():+.2f}/255)")
    print(f"whole image: Facet {psnr(F, K):.2f} dB; with the surface blended in encoded space {psnr(whole, K):.2f} dB")


if __name__ == "__main__":
    main()
