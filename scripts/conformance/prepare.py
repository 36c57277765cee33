"""Writes the copy of a glTF model that both renderers read: the same camera and lights.

The copy is DIR/model.gltf next to symlinks to every entry of the model's folder (so relative
URIs of buffers and images still resolve, for Facet's importer and for the HTTP server alike).
A .glb is split into model.gltf + model.bin (images in buffer views stay in the buffer).

Camera: the file's first camera that a node of the default scene uses (its aspectRatio dropped,
so both renderers use the image's aspect with the file's yfov), else one the harness adds that
frames the bounds. The copy then holds exactly one camera, glTF camera 0, on one node.
Lights: the file's KHR_lights_punctual lights when a node of the scene uses one, else a key +
fill pair of directional lights, the same pair Facet uses by default (core/scene/scene.cpp
default_lights()).
"""
import json
import math
import os
import struct

import numpy as np

# Facet's default_lights(): (name, azimuth about +Y from +Z, elevation, lux, linear colour).
KEY_FILL = [("harness_key", -40.0, 50.0, 3.0, [1.0, 0.96, 0.9]),
            ("harness_fill", 65.0, 30.0, 1.0, [0.9, 0.95, 1.0])]
CAMERA_YAW, CAMERA_PITCH, CAMERA_YFOV = -25.0, 15.0, math.radians(45.0)


def load(path):
    """(json, bin bytes or None) of a .gltf or .glb."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"glTF":
        return json.loads(data.decode("utf-8")), None
    _, _, length = struct.unpack_from("<III", data, 0)
    off, doc, binchunk = 12, None, None
    while off + 8 <= length:
        clen, ctype = struct.unpack_from("<II", data, off)
        chunk = data[off + 8: off + 8 + clen]
        if ctype == 0x4E4F534A:
            doc = json.loads(chunk.decode("utf-8"))
        elif ctype == 0x004E4942:
            binchunk = chunk
        off += 8 + clen
    return doc, binchunk


def node_matrix(n):
    if "matrix" in n:
        return np.array(n["matrix"], dtype=np.float64).reshape(4, 4).T
    t = np.array(n.get("translation", [0, 0, 0]), dtype=np.float64)
    x, y, z, w = n.get("rotation", [0, 0, 0, 1])
    s = np.array(n.get("scale", [1, 1, 1]), dtype=np.float64)
    r = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                  [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                  [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
    m = np.eye(4)
    m[:3, :3] = r * s[None, :]
    m[:3, 3] = t
    return m


def scene_nodes(doc):
    """(node index, world matrix) for every node of the default scene."""
    scenes = doc.get("scenes", [])
    if not scenes:
        roots = list(range(len(doc.get("nodes", []))))
    else:
        roots = scenes[doc.get("scene", 0)].get("nodes", [])
    out, stack = [], [(r, np.eye(4)) for r in roots]
    while stack:
        i, parent = stack.pop()
        n = doc["nodes"][i]
        world = parent @ node_matrix(n)
        out.append((i, world))
        stack.extend((c, world) for c in n.get("children", []))
    return out


def bounds(doc):
    lo, hi = np.full(3, np.inf), np.full(3, -np.inf)
    for i, world in scene_nodes(doc):
        n = doc["nodes"][i]
        if "mesh" not in n:
            continue
        for p in doc["meshes"][n["mesh"]]["primitives"]:
            a = p.get("attributes", {}).get("POSITION")
            if a is None:
                continue
            acc = doc["accessors"][a]
            if "min" not in acc or "max" not in acc:
                continue
            mn, mx = acc["min"], acc["max"]
            for c in range(8):
                corner = np.array([mx[0] if c & 1 else mn[0], mx[1] if c & 2 else mn[1],
                                   mx[2] if c & 4 else mn[2], 1.0])
                w = (world @ corner)[:3]
                lo, hi = np.minimum(lo, w), np.maximum(hi, w)
    if not np.all(np.isfinite(lo)):
        return np.array([-1.0, -1, -1]), np.array([1.0, 1, 1])
    return lo, hi


def look_matrix(eye, forward, up_hint=(0.0, 1.0, 0.0)):
    """Column-major glTF node matrix at `eye` whose -Z points along `forward`."""
    f = np.asarray(forward, dtype=np.float64)
    f /= np.linalg.norm(f)
    z = -f
    up = np.asarray(up_hint, dtype=np.float64)
    if abs(np.dot(up, z)) > 0.999:
        up = np.array([0.0, 0.0, 1.0])
    x = np.cross(up, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2], m[:3, 3] = x, y, z, eye
    return [float(v) for v in m.T.reshape(-1)]


# The texture slots glTF defines as sRGB; every other slot is linear.
SRGB_SLOTS = {"baseColorTexture", "emissiveTexture", "sheenColorTexture", "specularColorTexture",
              "diffuseTexture", "specularGlossinessTexture"}


def split_shared_textures(doc):
    """Gives the linear slots of a texture that an sRGB slot also uses a texture of their own.

    The Khronos renderer 1.1.0 keeps one GL texture per glTF texture, uploaded in the colour
    space of the first slot that binds it: SheenCloth's texture 3 is its sheenRoughnessTexture
    (alpha, linear) and its sheenColorTexture (rgb, sRGB), and the roughness binds first, so the
    reference reads the sheen colour undecoded (brighter, pinker). A copy of the texture entry
    (same image and sampler) for the linear slots lets it upload each once in its own space;
    Facet reads the copy as the original (its texture set keys images by colour space).
    Returns the indices split."""
    slots = {}

    def walk(o):
        if isinstance(o, dict):
            for k, v in o.items():
                if k.endswith("Texture") and isinstance(v, dict) and isinstance(v.get("index"), int):
                    slots.setdefault(v["index"], []).append((k, v))
                walk(v)
        elif isinstance(o, list):
            for v in o:
                walk(v)

    walk(doc.get("materials", []))
    textures = doc.get("textures", [])
    split = []
    for index, uses in sorted(slots.items()):
        kinds = {k in SRGB_SLOTS for k, _ in uses}
        if len(kinds) < 2 or not 0 <= index < len(textures):
            continue
        textures.append(json.loads(json.dumps(textures[index])))
        for k, ref in uses:
            if k not in SRGB_SLOTS:
                ref["index"] = len(textures) - 1
        split.append(index)
    return split


def prepare(src, outdir):
    """Writes outdir/model.gltf; returns a dict describing what the harness did."""
    doc, binchunk = load(src)
    os.makedirs(outdir, exist_ok=True)
    srcdir = os.path.dirname(os.path.abspath(src))
    for entry in os.listdir(srcdir):
        link = os.path.join(outdir, entry)
        if entry in ("model.gltf", "model.bin") or os.path.lexists(link):
            continue
        os.symlink(os.path.join(srcdir, entry), link)
    if binchunk is not None:
        with open(os.path.join(outdir, "model.bin"), "wb") as f:
            f.write(binchunk)
        doc["buffers"][0]["uri"] = "model.bin"

    info = {"source": src}
    nodes = doc.setdefault("nodes", [])
    if not doc.get("scenes"):
        doc["scenes"] = [{"nodes": list(range(len(nodes)))}]
        doc["scene"] = 0
    scene = doc["scenes"][doc.get("scene", 0)]
    scene.setdefault("nodes", [])
    in_scene = scene_nodes(doc)
    lo, hi = bounds(doc)
    center, radius = (lo + hi) / 2, max(float(np.linalg.norm(hi - lo)) / 2, 1e-4)
    info["bounds"] = [lo.tolist(), hi.tolist()]

    # Camera.
    cam_node = next((i for i, _ in sorted(in_scene) if "camera" in nodes[i]), None)
    if cam_node is not None and doc["cameras"][nodes[cam_node]["camera"]].get("type") == "perspective":
        cam = doc["cameras"][nodes[cam_node]["camera"]]
        cam["perspective"].pop("aspectRatio", None)
        doc["cameras"] = [cam]
        for i, n in enumerate(nodes):
            if "camera" in n and i != cam_node:
                del n["camera"]
        nodes[cam_node]["camera"] = 0
        info["camera"] = "file"
    else:
        for n in nodes:
            n.pop("camera", None)
        yaw, pitch = math.radians(CAMERA_YAW), math.radians(CAMERA_PITCH)
        to_eye = np.array([math.sin(yaw) * math.cos(pitch), math.sin(pitch),
                           math.cos(yaw) * math.cos(pitch)])
        # The bounding sphere of the box is loose: 0.8 of its framing distance gives the
        # comparison more pixels; tall models (WaterBottle) are then cropped at the top and
        # bottom, the same in both renderers.
        dist = radius / math.sin(CAMERA_YFOV / 2) * 0.8
        eye = center + to_eye * dist
        doc["cameras"] = [{"type": "perspective", "name": "harness_camera",
                           "perspective": {"yfov": CAMERA_YFOV, "znear": max(dist - radius * 1.5, dist * 0.02),
                                           "zfar": dist + radius * 1.5}}]
        nodes.append({"name": "harness_camera", "camera": 0, "matrix": look_matrix(eye, center - eye)})
        scene["nodes"].append(len(nodes) - 1)
        info["camera"] = "harness"

    # Lights.
    ext = doc.get("extensions", {}).get("KHR_lights_punctual", {})
    used = [i for i, _ in in_scene if "KHR_lights_punctual" in nodes[i].get("extensions", {})]
    if used and ext.get("lights"):
        types = sorted({ext["lights"][nodes[i]["extensions"]["KHR_lights_punctual"]["light"]]["type"] for i in used})
        info["lights"] = "file (" + ", ".join(types) + ")"
    else:
        for n in nodes:
            n.get("extensions", {}).pop("KHR_lights_punctual", None)
        lights = []
        for name, az, el, lux, color in KEY_FILL:
            a, e = math.radians(az), math.radians(el)
            to_light = np.array([math.sin(a) * math.cos(e), math.sin(e), math.cos(a) * math.cos(e)])
            lights.append({"name": name, "type": "directional", "color": color, "intensity": lux})
            nodes.append({"name": name, "matrix": look_matrix(center + to_light * radius * 3, -to_light),
                          "extensions": {"KHR_lights_punctual": {"light": len(lights) - 1}}})
            scene["nodes"].append(len(nodes) - 1)
        doc.setdefault("extensions", {})["KHR_lights_punctual"] = {"lights": lights}
        used_ext = doc.setdefault("extensionsUsed", [])
        if "KHR_lights_punctual" not in used_ext:
            used_ext.append("KHR_lights_punctual")
        info["lights"] = "harness key + fill"

    info["split_textures"] = split_shared_textures(doc)
    info["extensions"] = sorted(set(doc.get("extensionsUsed", [])) - {"KHR_lights_punctual"})
    info["features"] = features(doc)
    with open(os.path.join(outdir, "model.gltf"), "w") as f:
        json.dump(doc, f)
    return info


def features(doc):
    """glTF features the file uses that Facet is known to lack (issue 16's list)."""
    out = set()
    for m in doc.get("meshes", []):
        for p in m.get("primitives", []):
            if any(a.startswith("COLOR_") and a != "COLOR_0" for a in p.get("attributes", {})):
                out.add("vertex colour sets past COLOR_0")
            # Morph targets (default weights), skins (rest pose), strips and fans are drawn.
            if p.get("mode", 4) < 4:
                out.add("points or lines")
    if doc.get("animations"):
        out.add("animations (rest pose compared)")
    return sorted(out)
