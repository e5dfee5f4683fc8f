#!/usr/bin/env python3
"""chart.py RESULTS.json CHART.png: frames per second per scene and implementation, from
bench_frames' results (matplotlib: Debian python3-matplotlib)."""
import json
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

results = json.load(open(sys.argv[1]))
scenes = [s for s in results["scenes"] if "cpu_ms" in s]
names = [s["scene"].replace("_", " ") for s in scenes]
implementations = [("cpu_ms", "d3d9emu CPU backend"), ("vulkan_ms", "d3d9emu Vulkan backend (lavapipe)"),
                   ("gl_ms", "Mesa OpenGL fixed function (llvmpipe, OSMesa)")]
fig, ax = plt.subplots(figsize=(13, 5.2))
width = 0.27
for i, (field, label) in enumerate(implementations):
    fps = [1000.0 / s[field] for s in scenes]
    bars = ax.bar([x + (i - 1) * width for x in range(len(scenes))], fps, width, label=label)
    ax.bar_label(bars, labels=[f"{v:.0f}" for v in fps], fontsize=7, padding=1)
ax.set_xticks(range(len(scenes)))
ax.set_xticklabels(names, fontsize=7, rotation=20, ha="right")
ax.set_yscale("log")
ax.set_ylabel("frames per second (median; log scale)")
ax.set_title("bench_frames: the same scenes side by side")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=100)
print(f"chart.py: wrote {sys.argv[2]}")
