#!/usr/bin/python3
"""The README's per-model conformance table, from docs/conformance/results_{punctual,ibl}.csv.

Targets are issue 16's: DamagedHelmet >= 36 dB, every model without material extensions (and
UnlitTest, SpecGlossVsMetalRough, BoxVertexColors) >= 38 dB in the punctual mode; models with
material extensions have no punctual target here. The "why" column comes from
scripts/conformance/below_target.json (a person's measured explanation); a row under 38 dB with
no explanation prints TODO. Usage: scripts/conformance/readme_table.py [ASSETS_DIR] > table.md
"""
import csv
import json
import os
import struct
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, here)
import conformance  # noqa: E402

assets = sys.argv[1] if len(sys.argv) > 1 else os.environ.get(
    'FACET_ASSETS', os.path.join(root, '..', 'shared', 'assets'))
P = {r['model']: r for r in csv.DictReader(open(os.path.join(root, 'docs/conformance/results_punctual.csv')))}
I = {r['model']: r for r in csv.DictReader(open(os.path.join(root, 'docs/conformance/results_ibl.csv')))}
WHY = json.load(open(os.path.join(here, 'below_target.json')))
CORE_TARGET_TOO = {'UnlitTest', 'SpecGlossVsMetalRough', 'BoxVertexColors'}


def gltf_json(path):
    try:
        if path.endswith('.gltf'):
            return json.load(open(path))
        b = open(path, 'rb').read()
        n = struct.unpack('<I', b[12:16])[0]
        return json.loads(b[20:20 + n])
    except (OSError, ValueError):
        return {}


print('| model | material extensions | punctual dB | IBL dB | punctual target | below target or under 38 dB: why |')
print('|---|---|---|---|---|---|')
for name, path in conformance.discover(os.path.abspath(assets)):
    mat = [e for e in gltf_json(path).get('extensionsUsed', []) if e.startswith('KHR_materials_')]
    target = 36 if name == 'DamagedHelmet' else 38 if (not mat or name in CORE_TARGET_TOO) else None
    p = P.get(name, {}).get('psnr_db', '')
    i = I.get(name, {}).get('psnr_db', '')
    why = WHY.get(name, '')
    if p and float(p) < 38 and not why:
        why = 'TODO'
    flag = '**below** ' if p and target and float(p) < target else ''
    exts = ', '.join(e.replace('KHR_materials_', '') for e in mat) or '—'
    print(f"| {name} | {exts} | {float(p):.1f} | {('%.1f' % float(i)) if i else '—'} | "
          f"{('≥ %d' % target) if target else '—'} | {flag}{why} |")
