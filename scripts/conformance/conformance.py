#!/usr/bin/python3
"""Facet conformance harness: every shared glTF model rendered by Facet and by the Khronos glTF
Sample Renderer (headless Chromium) with the same camera and lights, compared per model.

Run it through scripts/conformance.sh (it checks the parts first). Writes
docs/conformance/results_<mode>.csv, docs/conformance/<mode>/<Model>.jpg (Facet | Khronos |
|diff| x4) and regenerates docs/conformance/README.md from every results_*.csv present.
"""
import argparse
import csv
import datetime
import fnmatch
import json
import math
import os
import shutil
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import compare  # noqa: E402
import prepare  # noqa: E402

REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
# Extensions Facet reads (core/scene/gltf_json.cpp); variants: both renderers draw the default.
FACET_EXTENSIONS = {"KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_texture_transform",
                    "KHR_materials_variants", "KHR_materials_unlit", "KHR_materials_pbrSpecularGlossiness",
                    "KHR_mesh_quantization", "KHR_materials_ior", "KHR_materials_specular",
                    "KHR_materials_clearcoat", "KHR_materials_sheen", "KHR_materials_transmission",
                    "KHR_materials_volume", "KHR_materials_iridescence", "KHR_materials_anisotropy"}
CLEAR_LINEAR = 0.2  # background, linear; both write it x^(1/2.2)-encoded: 123
CLEAR_8BIT = round(255 * CLEAR_LINEAR ** (1 / 2.2))
# The Khronos renderer clears its transmission framebuffer (linear HDR, what transmissive
# surfaces refract) with the same clearColor it gives the canvas, 123/255 as it is: Facet's
# `opaque` pass (the scene-colour PBRForward; culled without transmission) clears to that.
CLEAR_TRANSMISSION = CLEAR_8BIT / 255

# Fixes of the reference itself, applied in every mode: viewer 1.1.0 uploads
# KHR_materials_pbrSpecularGlossiness's diffuseTexture and specularGlossinessTexture as linear
# RGBA (its gltfTextureInfo default), which the extension defines as sRGB (RGB; the glossiness in
# A stays linear in an sRGB format). The glTF-Sample-Renderer's source/gltf/material.js sets
# `linear = false` on both since; the patch is that line. Without it SpecGlossVsMetalRough's
# spec-gloss bottle is lighter in the reference than the file says (27.8 dB against Facet).
REFERENCE_FIXES = {
    'diffuseTexture.samplerName = "u_DiffuseSampler";':
        'diffuseTexture.samplerName = "u_DiffuseSampler"; diffuseTexture.linear = false;',
    'specularGlossinessTexture.samplerName = "u_SpecularGlossinessSampler";':
        'specularGlossinessTexture.samplerName = "u_SpecularGlossinessSampler"; specularGlossinessTexture.linear = false;',
}

# --no-anisotropy: the reference then sets no TEXTURE_MAX_ANISOTROPY on any sampler.
NO_ANISOTROPY = {"this.context.supports_EXT_texture_filter_anisotropic = true;":
                 "this.context.supports_EXT_texture_filter_anisotropic = false;"}

MODES = {
    # Punctual: the file's (or the harness's) lights only, no ambient, no IBL, tone map none,
    # x^(1/2.2) output encoding (what the Khronos renderer's linearTosRGB does), no MSAA, no shadows.
    "punctual": {
        # IBL off, but the renderer binds an environment anyway: prefilter a token one.
        "viewerPatch": {"this.textureSize = 256;": "this.textureSize = 16;",
                        "this.ggxSampleCount = 1024;": "this.ggxSampleCount = 4;",
                        "this.lambertianSampleCount = 2048;": "this.lambertianSampleCount = 4;",
                        "this.sheenSamplCount = 64;": "this.sheenSamplCount = 4;",
                        "this.lutResolution = 1024;": "this.lutResolution = 16;",
                        "this.lowestMipLevel = 4;": "this.lowestMipLevel = 1;"},
        "pipeline": os.path.join(REPO, "pipelines", "forward_noshadow.json"),
        # `opaque` (the scene transmissive draws refract; culled without them) as `forward`.
        "facet_args": ["--set", "forward.ambient=0",
                       "--set", f"forward.clear_color={CLEAR_LINEAR},{CLEAR_LINEAR},{CLEAR_LINEAR}",
                       "--set", "opaque.ambient=0",
                       "--set", "opaque.clear_color={0},{0},{0}".format(CLEAR_TRANSMISSION),
                       "--set", "tonemap.operator=none", "--set", "tonemap.encoding=gamma",
                       "--set", "tonemap.exposure=1"],
        "toneMap": "NONE",
    },
    # IBL: the same lights plus image-based lighting from a shared HDR (no background drawn),
    # Khronos PBR Neutral tone mapping as the Khronos renderer does it (then x^(1/2.2)).
    "ibl": {
        # The Khronos renderer prefilters the environment in WebGL on every page load: at its
        # defaults (256 px cube, 1024 GGX / 2048 Lambertian samples, 1024 px LUTs) that takes
        # minutes on SwiftShader, so the LUTs are computed at 256 px (smooth tables).
        "viewerPatch": {"this.lutResolution = 1024;": "this.lutResolution = 256;"},
        "pipeline": os.path.join(HERE, "forward_ibl_nomsaa.json"),
        # Facet tone-maps its background, the Khronos renderer clears to the final value: linear
        # 0.24 is 0.2 after PBR Neutral (x - 0.04 below its knee), so both backgrounds are 123.
        # Environment: Facet's ibl_rotation 180 is the Khronos renderer's default rotation of 90
        # ("+Z is the front"): their equirectangular u differ by half a turn (measured on
        # DamagedHelmet: 31.7 dB at 180 against 20-21 dB at 0, 90, 270).
        "facet_args": ["--set", "forward.clear_color=0.24,0.24,0.24", "--set", "forward.ibl_rotation=180",
                       "--set", "opaque.clear_color={0},{0},{0}".format(CLEAR_TRANSMISSION),
                       "--set", "opaque.ibl_rotation=180",
                       "--set", "tonemap.operator=khronos_neutral", "--set", "tonemap.encoding=gamma",
                       "--set", "tonemap.exposure=1"],
        "toneMap": "KHR_PBR_NEUTRAL",
    },
}


def discover(assets):
    """(name, path) of every model: one file per model folder, .gltf preferred over .glb."""
    found = {}
    for root, dirs, files in os.walk(assets):
        dirs.sort()
        for f in sorted(files):
            if not f.lower().endswith((".gltf", ".glb")):
                continue
            path = os.path.join(root, f)
            rel = os.path.relpath(path, assets).split(os.sep)
            name = os.path.splitext(f)[0]
            if rel[0].startswith("sketchfab_"):
                name = rel[0]
            prev = found.get(name)
            if prev is None or (prev.lower().endswith(".glb") and f.lower().endswith(".gltf")):
                found[name] = path
    return sorted(found.items(), key=lambda kv: kv[0].lower())


def collection(path, assets):
    return os.path.relpath(path, assets).split(os.sep)[0]


def run_facet(facet, mode, gltf, out, size, timeout, env, extra_env=None):
    # --allow-unsupported: a file that requires an extension Facet lacks (UnlitTest, SpecGloss)
    # is still compared; the table's note names what is missing.
    cmd = [facet, "render", "--scene", gltf, "--camera", "0", "--size", size, "--allow-unsupported",
           "--pipeline", MODES[mode]["pipeline"], "--out", out] + MODES[mode]["facet_args"]
    if env:
        cmd += ["--env", env]
    t0 = time.time()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout,
                           env={**os.environ, "FACET_LOG": "warn", **(extra_env or {})})
    except subprocess.TimeoutExpired:
        return {"ok": False, "error": f"timed out after {timeout} s", "seconds": timeout, "warnings": []}
    warnings = [l.strip() for l in (p.stderr or "").splitlines() if l.strip()]
    ok = p.returncode == 0 and os.path.exists(out)
    return {"ok": ok, "error": "" if ok else f"exit {p.returncode}: " + " | ".join(warnings[-2:])[:300],
            "seconds": time.time() - t0, "warnings": warnings[:20]}


OBSERVATIONS = json.load(open(os.path.join(HERE, "observations.json")))


def note_for(name, info, facet_res, khr_res):
    notes = []
    missing = [e for e in info["extensions"] if e not in FACET_EXTENSIONS]
    if missing:
        notes.append("not in Facet: " + ", ".join(e.replace("KHR_materials_", "") for e in missing))
    notes += [f for f in info["features"]]
    if info["camera"] == "file":
        notes.append("file camera")
    if not facet_res["ok"]:
        notes.append("Facet failed: " + facet_res["error"])
    if not khr_res.get("ok"):
        notes.append("Khronos failed: " + khr_res.get("error", "no result"))
    if name in OBSERVATIONS:
        notes.append("seen: " + OBSERVATIONS[name])
    return "; ".join(notes)


def fmt_db(v):
    return "inf" if v == math.inf else f"{v:.2f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mode", choices=sorted(MODES), default="punctual")
    ap.add_argument("--models", default="*",
                    help="fnmatch patterns on model names, comma-separated (case-insensitive)")
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--assets", default=os.path.abspath(os.path.join(REPO, "..", "shared", "assets")))
    ap.add_argument("--facet", default=os.path.join(REPO, "build", "bin", "facet"))
    ap.add_argument("--env", default=None, help="HDR for --mode ibl (default: hdri/royal_esplanade_1k.hdr)")
    ap.add_argument("--work", default=os.path.join(REPO, "out", "conformance"))
    ap.add_argument("--docs", default=os.path.join(REPO, "docs", "conformance"))
    ap.add_argument("--timeout", type=int, default=None,
                    help="seconds per model and renderer (default 120; ibl 400: the Khronos renderer "
                         "prefilters the environment on SwiftShader for every model, ~2 min)")
    ap.add_argument("--reuse-khronos", action="store_true",
                    help="keep the Khronos images of the last run of this mode (only Facet renders again)")
    ap.add_argument("--no-anisotropy", action="store_true",
                    help="an experiment: anisotropic filtering off on both sides (the reference's "
                         "EXT_texture_filter_anisotropic unused, Facet with FACET_MAX_ANISOTROPY=1), to "
                         "tell the filter's share of a texture model's difference; write it to another --docs")
    ap.add_argument("--merge", action="store_true",
                    help="replace only the rows (and contact sheets) of the models run; keep the other rows of "
                         "results_<mode>.csv, and record the partial run in run_<mode>.json")
    args = ap.parse_args()

    w, h = (int(v) for v in args.size.lower().split("x"))
    mode = args.mode
    if args.timeout is None:
        args.timeout = 400 if mode == "ibl" else 120
    # The Khronos renderer needs an environment even without IBL (punctual mode loads it at
    # intensity 0); Facet gets it in ibl mode only.
    env = args.env or os.path.join(args.assets, "hdri", "royal_esplanade_1k.hdr")
    pats = [p.strip().lower() for p in args.models.split(",") if p.strip()]
    models = [(n, p) for n, p in discover(args.assets) if any(fnmatch.fnmatch(n.lower(), q) for q in pats)]
    if not models:
        sys.exit(f"conformance: no model matches {args.models!r} under {args.assets}")
    # A run of some models without --merge would write docs/ as if they were all of them (the
    # others' rows and contact sheets gone): refuse rather than lose them.
    if not args.merge and len(models) < len(discover(args.assets)):
        print(f"conformance: --models {args.models!r} picks {len(models)} of "
              f"{len(discover(args.assets))} models; add --merge to replace only their rows",
              file=sys.stderr)
        sys.exit(2)

    work = os.path.join(args.work, mode)
    models_dir = os.path.join(work, "models")
    old_khr = {}
    res_path = os.path.join(work, "khronos_results.json")
    if args.reuse_khronos and os.path.exists(res_path):
        old_khr = json.load(open(res_path))
    else:
        shutil.rmtree(work, ignore_errors=True)
    shutil.rmtree(models_dir, ignore_errors=True)
    os.makedirs(models_dir)
    infos, facet_results = {}, {}
    for name, path in models:
        try:
            infos[name] = prepare.prepare(path, os.path.join(models_dir, name))
        except Exception as e:  # a file the harness cannot read is a failed row, not a crash
            infos[name] = {"source": path, "error": f"prepare: {e}", "extensions": [], "features": [],
                           "lights": "", "camera": ""}

    # Khronos first (one browser for all models), then Facet.
    jobs = [{"name": n, "url": f"/models/{n}/model.gltf", "camera": 0,
             "out": os.path.join(work, f"{n}.khronos.png"), "env": "/hdr/" + os.path.basename(env) if env else None}
            for n, _ in models if "error" not in infos[n] 
            and not old_khr.get("results", {}).get(n, {}).get("ok")]
    spec = {"width": w, "height": h, "mode": mode, "toneMap": MODES[mode]["toneMap"],
            "clear": [CLEAR_8BIT] * 3, "timeout_s": args.timeout, "frames": 2,
            "viewerPatch": {**REFERENCE_FIXES, **MODES[mode]["viewerPatch"], **(NO_ANISOTROPY if args.no_anisotropy else {})},
            "roots": {"models": models_dir, "hdr": os.path.dirname(env)}, "jobs": jobs}
    with open(os.path.join(work, "jobs.json"), "w") as f:
        json.dump(spec, f, indent=1)
    print(f"conformance: {len(jobs)} models, Khronos glTF Sample Renderer in Chromium ...", flush=True)
    try:
        if jobs:
            subprocess.run(["node", os.path.join(HERE, "khronos_render.mjs"), "--jobs", os.path.join(work, "jobs.json"),
                        "--results", res_path], timeout=args.timeout * (len(jobs) + 2), check=False)
    except subprocess.TimeoutExpired:
        print("conformance: the Khronos run timed out as a whole", flush=True)
    khr = json.load(open(res_path)) if jobs and os.path.exists(res_path) else {"results": {}, "blocked": [], "webgl": None}
    if old_khr:
        khr["results"] = {**old_khr.get("results", {}), **khr["results"]}
        khr["blocked"] = old_khr.get("blocked", []) + khr.get("blocked", [])
        khr["webgl"] = khr.get("webgl") or old_khr.get("webgl")
        with open(res_path, "w") as f:
            json.dump(khr, f, indent=1)

    facet_env = {"FACET_MAX_ANISOTROPY": "1"} if args.no_anisotropy else {}
    print(f"conformance: Facet ({args.facet}) ...", flush=True)
    for name, _ in models:
        if "error" in infos[name]:
            facet_results[name] = {"ok": False, "error": infos[name]["error"], "seconds": 0, "warnings": []}
            continue
        facet_results[name] = run_facet(args.facet, mode, os.path.join(models_dir, name, "model.gltf"),
                                        os.path.join(work, f"{name}.facet.png"), args.size, args.timeout,
                                        env if mode == "ibl" else None, facet_env)
        r = facet_results[name]
        print(f"facet: {name}: {'ok' if r['ok'] else 'FAILED ' + r['error']} ({r['seconds']:.1f} s)", flush=True)

    sheets = os.path.join(args.docs, mode)
    if not args.merge:
        shutil.rmtree(sheets, ignore_errors=True)
    os.makedirs(sheets, exist_ok=True)
    rows = []
    for name, path in models:
        info, fr = infos[name], facet_results[name]
        kr = khr["results"].get(name, {"ok": False, "error": infos[name].get("error", "no result")})
        fpng, kpng = os.path.join(work, f"{name}.facet.png"), os.path.join(work, f"{name}.khronos.png")
        fa = compare.load_rgb(fpng) if fr["ok"] else compare.placeholder(w, h, "Facet failed")
        kb = compare.load_rgb(kpng) if kr.get("ok") else compare.placeholder(w, h, "Khronos failed")
        m = compare.metrics(fa, kb, [CLEAR_8BIT] * 3) if fr["ok"] and kr.get("ok") else None
        title = f"{name}: " + (f"PSNR {fmt_db(m['psnr'])} dB, mismatch {100 * m['mismatch']:.1f}%" if m else "failed")
        compare.sheet(fa, kb, title, os.path.join(sheets, f"{name}.jpg"))
        rows.append({
            "model": name, "collection": collection(path, args.assets),
            "status": "ok" if m else "failed",
            "psnr_db": fmt_db(m["psnr"]) if m else "",
            "psnr_model_db": fmt_db(m["psnr_model"]) if m else "",
            "mismatch_pct": f"{100 * m['mismatch']:.2f}" if m else "",
            "mismatch_model_pct": f"{100 * m['mismatch_model']:.2f}" if m else "",
            "coverage_pct": f"{100 * m['coverage']:.1f}" if m else "",
            "camera": info["camera"], "lights": info["lights"],
            "facet_s": f"{fr['seconds']:.1f}", "khronos_s": f"{kr.get('seconds', 0):.1f}",
            "note": note_for(name, info, fr, kr),
        })
    csv_path = os.path.join(args.docs, f"results_{mode}.csv")
    run_rows = rows
    if args.merge and os.path.exists(csv_path):
        # The other models' rows as they were; the models run now replace theirs (or are added).
        fresh = {r["model"]: r for r in rows}
        rows = [fresh.pop(r["model"], r) for r in csv.DictReader(open(csv_path))] + list(fresh.values())
        rows.sort(key=lambda r: r["model"].lower())
    with open(csv_path, "w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        wr.writeheader()
        wr.writerows(rows)
    meta = {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "size": args.size, "mode": mode, "env": os.path.basename(env) if mode == "ibl" else None,
            "webgl": khr.get("webgl"), "blocked_requests": khr.get("blocked", []),
            "khronos_console_errors": {n: r.get("console_errors", []) for n, r in khr["results"].items()
                                       if r.get("console_errors")},
            "facet_warnings": {n: r["warnings"] for n, r in facet_results.items() if r["warnings"]}}
    # Sanity: a Facet image against itself (must be inf / 0 %) and against a second Facet render
    # of the same copy (determinism: what the harness's noise floor is on Facet's side).
    ok_names = [r["model"] for r in run_rows if facet_results[r["model"]]["ok"]]
    if ok_names:
        n = "DamagedHelmet" if "DamagedHelmet" in ok_names else ok_names[0]
        a = compare.load_rgb(os.path.join(work, f"{n}.facet.png"))
        again = os.path.join(work, f"{n}.facet.again.png")
        r2 = run_facet(args.facet, mode, os.path.join(models_dir, n, "model.gltf"), again, args.size, args.timeout,
                       env if mode == "ibl" else None, facet_env)
        same = compare.metrics(a, a, [CLEAR_8BIT] * 3)
        meta["sanity"] = {"model": n, "facet_vs_itself_psnr": fmt_db(same["psnr"]),
                          "facet_vs_itself_mismatch_pct": 100 * same["mismatch"]}
        if r2["ok"]:
            m2 = compare.metrics(a, compare.load_rgb(again), [CLEAR_8BIT] * 3)
            meta["sanity"].update({"facet_vs_rerender_psnr": fmt_db(m2["psnr"]),
                                   "facet_vs_rerender_mismatch_pct": 100 * m2["mismatch"]})
    run_path = os.path.join(args.docs, f"run_{mode}.json")
    if args.merge and os.path.exists(run_path):
        # The full run's record stays; this partial run is listed beside it.
        full = json.load(open(run_path))
        part = {k: meta[k] for k in ("date", "size", "khronos_console_errors", "facet_warnings", "sanity") if k in meta}
        part["models"] = [r["model"] for r in run_rows]
        full["partial_runs"] = full.get("partial_runs", []) + [part]
        for n in part["models"]:
            full.get("facet_warnings", {}).pop(n, None)
        full.setdefault("facet_warnings", {}).update(meta["facet_warnings"])
        meta = full
    with open(run_path, "w") as f:
        json.dump(meta, f, indent=1)
    write_readme(args.docs)
    ok = [r for r in run_rows if r["status"] == "ok"]
    vals = [float(r["psnr_db"]) for r in ok if r["psnr_db"] != "inf"]
    print(f"conformance: {mode}: {len(ok)}/{len(run_rows)} compared, median PSNR "
          f"{statistics.median(vals) if vals else float('nan'):.2f} dB; blocked requests: {len(khr.get('blocked', []))}")


README_HEAD = """# Conformance: Facet vs the Khronos glTF Sample Renderer

Generated by `scripts/conformance.sh` (scripts/conformance/conformance.py); do not edit by hand.
Rerun: `scripts/install-deps.sh --conformance` once, then `scripts/conformance.sh` (punctual) and
`scripts/conformance.sh --mode ibl`.

Each shared glTF model (`../shared/assets`) is rendered by Facet (`facet render`, EGL) and by the
[Khronos glTF Sample Renderer](https://github.com/KhronosGroup/glTF-Sample-Renderer)
(`@khronosgroup/gltf-viewer` 1.1.0 from npm) in Debian's headless Chromium (WebGL2 on
SwiftShader, driven by playwright-core; the page comes from a loopback HTTP server and every
request to another host is aborted and logged in `run_<mode>.json`). Both read the same modified
copy of the file:

- **camera**: the file's first camera (its `aspectRatio` dropped, so both use the image's
  aspect), else one the harness adds that frames the bounds (POSITION min/max under the node
  transforms; yaw -25°, pitch 15°, yfov 45°);
- **lights**: the file's KHR_lights_punctual lights, else a key + fill pair of directional lights
  (Facet's own default pair: 3 lux from azimuth -40° / elevation 50°, 1 lux from 65° / 30°);
- **punctual mode**: no IBL, no ambient (`forward.ambient=0`), no shadows
  (`pipelines/forward_noshadow.json`), no MSAA, tone map none, exposure 1, output encoded
  x^(1/2.2) as the Khronos renderer does (`tonemap.encoding=gamma`), flat background
  linear 0.2 (8-bit 123) in both;
- **ibl mode**: the same plus image-based lighting from a shared HDR (no background drawn), Khronos PBR
  Neutral tone mapping, then x^(1/2.2).

Metrics, 8-bit RGB: **PSNR** over all pixels (and over the model's pixels only: those that are not
the background in either image), and the pixelmatch-style **mismatch**: share of pixels whose YIQ
colour difference exceeds pixelmatch's default threshold 0.1 (the metric of model-viewer's
render fidelity tools; without anti-aliasing detection), over all pixels and over the model's.
Sheets: Facet | Khronos | |difference| × 4. Notes name the glTF features Facet is known to lack,
which are expected to score low, and what a person saw on the sheets
(`scripts/conformance/observations.json`).

Conventions the harness had to match (found while building it):

- The Khronos renderer's output encoding is `pow(x, 1/2.2)`, not the piecewise sRGB curve
  (its textures are decoded exactly, as SRGB8_ALPHA8): Facet runs with `tonemap.encoding=gamma`.
- Light units agree without any scale: directional intensity in lux, Lambert = albedo / π in both.
  Facet draws directional lights only; a file with point / spot lights only (LightsPunctualLamp)
  gets Facet's default key + fill instead.
- A file camera's `aspectRatio` makes the Khronos renderer letterbox, while Facet always uses the
  image's aspect: the copy drops it. The Khronos renderer's user camera is never used.
- `renderingParameters.clearColor` is documented as ints 0..255 but handed to `gl.clearColor`
  as is (floats 0..1). It is written untone-mapped; Facet tone-maps its clear colour (in ibl
  mode the harness gives Facet linear 0.24, which PBR Neutral maps to 0.2).
- The renderer binds an environment's textures even with `useIBL = false` (it fails without
  one), so punctual mode loads a token environment (prefiltered at 16 px, intensity 0). Version
  1.1.0 adds no lights of its own (`useDirectionalLightsWithDisabledIBL` is false).
- Environment rotation: Facet's `forward.ibl_rotation=180` is the Khronos renderer's default
  `environmentRotation` 90 (their equirectangular longitudes differ by half a turn; measured).
- The npm package does not ship `lut_sheen_E.png` (the viewer app does): its request gets a
  loopback 404 (the "Failed to load resource" console error in `run_<mode>.json`); sheen's
  albedo scaling then reads an empty texture, i.e. the reference skips the base's
  1 − max(sheenColor)·E scaling that KHR_materials_sheen prescribes and Facet applies. Measured
  in punctual mode with a copy of Facet's shaders without that scaling (FACET_ROOT, not
  committed): SheenChair 32.1 → 42.3 dB, SheenCloth 34.1 → 35.0, GlamVelvetSofa 42.9 → 43.1.
- The reference's own bug fixed in the harness (`REFERENCE_FIXES`, every mode): viewer 1.1.0 uploads
  KHR_materials_pbrSpecularGlossiness's `diffuseTexture` and `specularGlossinessTexture` as linear,
  which the extension defines as sRGB (the renderer's later `source/gltf/material.js` sets
  `linear = false` on both; the patch is that line). SpecGlossVsMetalRough: 27.8 → 43.3 dB.
- A second one fixed in the model copy (`prepare.split_shared_textures`, every mode): viewer 1.1.0
  keeps one GL texture per glTF texture, uploaded in the colour space of the first slot that binds
  it, so a texture that an sRGB slot and a linear slot share is read in one space by both.
  SheenCloth's texture 3 is its sheenRoughnessTexture (alpha, linear, bound first) and its
  sheenColorTexture (sRGB): the reference read the sheen colour undecoded, brighter and pinker.
  The copy gives the linear slots a texture entry of their own (same image and sampler; Facet's
  image is bit-identical either way). SheenCloth: punctual 34.1 → 40.9 dB, ibl 30.8 → 37.9 (the
  only shared model, 2026-12-25). Found by emulating the bug in Facet's shader (a FACET_ROOT copy
  reading the sheen colour texture undecoded: ibl 30.8 → 37.0 dB against the unfixed reference).
- Texture filtering: the reference enables 16x anisotropy for LINEAR_MIPMAP_LINEAR and
  NEAREST_MIPMAP_LINEAR (a sampler's default is the first); Facet does for those and
  LINEAR_MIPMAP_NEAREST (`sampler_anisotropy`). What stays different on the texture test models
  (TextureSettingsTest, TextureTransformMultiTest, AlphaBlendModeTest's stripes) is how llvmpipe
  (Facet here) and SwiftShader (the reference) pick mip levels for a long anisotropic footprint,
  which GL and WebGL leave to the implementation. Measured with `--no-anisotropy` (anisotropy off
  on both sides; 2026-12-22): TextureSettingsTest 36.4 → 39.6 dB, AlphaBlendModeTest
  36.8 → 42.5, TextureTransformMultiTest 35.8 → 37.2.
- Where a file has no TANGENT, the reference builds a screen-space frame from uv derivatives and
  replaces a uv step under 0.01 a pixel by (1,0) / (0,1), so at 320x240 its tangent mostly follows
  the screen's x; Facet generates tangents per vertex as the spec asks (MaterialsVariantsShoe).
- The reference tone-maps and encodes in each draw's fragment shader and blends BLEND materials
  over that encoded output; Facet blends in linear HDR and encodes once (AlphaBlendModeTest's
  Blend panel: about 2/255 lighter in Facet). `blend_space.py` measures it: with anisotropy off,
  the panel is 33.8 dB from the reference, and Facet's own renders of the surface and of what is
  behind it, composited in encoded space with Facet's alpha, are 47.2 dB from it.
- The reference's image-based split sum (getIBLGGXFresnel) adds the multiple-scattering term
  of Fdez-Agüera (2019) and a roughness-dependent Fresnel to F0·A + B, and puts the dielectric's
  diffuse under 1 − F; Facet had the single-scatter term only, so a fully rough white metal
  reflected about half the environment the reference's does. Facet uses the same form since
  2026-12-22 (`ibl_ggx_fresnel`): BoxVertexColors 20.4 → 45.0 dB, SimpleSkin 18.5 → 45.5 in
  ibl mode.
- The prefiltered environment: the reference's is a 256-texel cube at roughness 0 with 5 roughness
  levels (textureSize 256, lowestMipLevel 4: level l at roughness l/4, read at lod roughness × 4),
  Facet's default 128 / 6; the harness's pipeline (`forward_ibl_nomsaa.json`) prefilters at 256 / 5.
  The face size is what counts (ToyCar's chrome and coat mirror it: 28.2 → 28.9 dB; 5 levels at
  128 px give 28.25, 256 px at 6 levels 28.86).
- Prefiltering runs in WebGL on SwiftShader for every model (about 2 minutes each in ibl mode,
  with the GGX / Charlie LUTs at 256 px instead of 1024 to keep it there), which is why the
  ibl mode's rows are added a few models at a time (`--merge`), and Facet-only reruns reuse the
  Khronos images (`--reuse-khronos`).
"""


def write_readme(docs):
    parts = [README_HEAD]
    for mode in ("punctual", "ibl"):
        path = os.path.join(docs, f"results_{mode}.csv")
        if not os.path.exists(path):
            continue
        rows = list(csv.DictReader(open(path)))
        meta = json.load(open(os.path.join(docs, f"run_{mode}.json")))
        ok = [r for r in rows if r["status"] == "ok"]
        vals = [float(r["psnr_db"]) for r in ok if r["psnr_db"] != "inf"]
        mm = [float(r["mismatch_model_pct"]) for r in ok]
        parts.append(f"\n## Mode `{mode}`\n\n"
                     f"Run {meta['date']}, {meta['size']}"
                     + (f", environment {meta['env']}" if meta.get("env") else "")
                     + f"; WebGL: {(meta.get('webgl') or {}).get('renderer', '?')}. "
                     f"{len(ok)} of {len(rows)} models compared; median PSNR "
                     f"{statistics.median(vals) if vals else float('nan'):.2f} dB, median mismatch on the "
                     f"model's pixels {statistics.median(mm) if mm else float('nan'):.1f} %; "
                     f"non-loopback requests blocked: {len(meta.get('blocked_requests', []))}. "
                     + (f"Sanity ({meta['sanity']['model']}): Facet vs the same image PSNR "
                        f"{meta['sanity']['facet_vs_itself_psnr']} dB; vs a second Facet render "
                        f"{meta['sanity'].get('facet_vs_rerender_psnr', '?')} dB. " if meta.get("sanity") else "")
                     + "".join(f"Rows of {', '.join(pr['models'])} re-run {pr['date']} (`--merge`). "
                               for pr in meta.get("partial_runs", []))
                     + f"Data: [results_{mode}.csv](results_{mode}.csv), [run_{mode}.json](run_{mode}.json).\n\n"
                     "| model | PSNR dB | PSNR model dB | mismatch % | mismatch model % | camera | lights | note |\n"
                     "|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            parts.append(f"| [{r['model']}]({mode}/{r['model']}.jpg) | {r['psnr_db'] or '-'} | "
                         f"{r['psnr_model_db'] or '-'} | {r['mismatch_pct'] or '-'} | "
                         f"{r['mismatch_model_pct'] or '-'} | {r['camera']} | {r['lights']} | "
                         f"{r['note'].replace('|', '/')} |\n")
    with open(os.path.join(docs, "README.md"), "w") as f:
        f.write("".join(parts))


if __name__ == "__main__":
    main()
