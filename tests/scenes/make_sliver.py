#!/usr/bin/env python3
"""Writes tests/scenes/sliver.gltf: the scene built to show the talk's pancaking sliver.

A long, thick wall runs from the camera's corner 60 m toward the sun, so the shadow cascades'
pulled-in near planes cut through it. Clamped per vertex (settings.shadows.pancake "vertex"),
its far vertices drag the depth of its whole face back, and light leaks through it onto the
floor along its foot; the shadow cookie (shadow_cookie: ["Wall_North"]) bakes it to the near
plane and the leak is gone. The unit box (its buffers) is the one ssao_closed.gltf carries.
Run from the repository root: python3 tests/scenes/make_sliver.py
"""
import json

src = json.load(open("tests/scenes/ssao_closed.gltf"))
nodes = [
    {"name": "Floor", "mesh": 0, "translation": [20, -0.5, 0], "scale": [90, 1, 60]},
    {"name": "Wall_North", "mesh": 0, "translation": [21.0, 2, 0], "scale": [50, 4, 0.5]},
    {"name": "Crate", "mesh": 0, "translation": [-1.5, 0.5, -3.5], "scale": [1, 1, 1]},
]
out = dict(src)
out["asset"] = {"version": "2.0",
                "generator": "twinlight tests/scenes/make_sliver.py: Box.gltf (tests/assets/models/Box) instanced"}
out["nodes"] = nodes
out["scenes"] = [{"nodes": list(range(len(nodes)))}]
json.dump(out, open("tests/scenes/sliver.gltf", "w"), indent=1)
