"""Plots sandfall bench --json results: step time against world size and against particles."""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

rows = [json.loads(line) for line in open(sys.argv[1]) if line.strip()]
fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
for scene, marker in (("busy", "o"), ("mix", "s"), ("settled", "^"), ("blast", "D")):
    for threads, style in ((1, "-"), (2, "--")):
        pts = sorted((r["width"] * r["height"], r["ms_per_step"]) for r in rows
                     if r["scene"] == scene and r["threads"] == threads and r.get("warmup", 0) >= 0
                     and r["width"] == r["height"] and r["width"] in (256, 512, 1024, 2048))
        if pts:
            a.plot([p[0] / 1e6 for p in pts], [p[1] for p in pts], style, marker=marker,
                   label=f"{scene}, {threads} thread{'s' if threads > 1 else ''}")
a.set_xscale("log")
a.set_yscale("log")
a.set_xlabel("world size (million cells)")
a.set_ylabel("ms per step")
a.set_title("Step time against world size")
a.grid(True, which="both", alpha=0.3)
a.legend(fontsize=8)

active = [r for r in rows if r["threads"] == 1 and r["scene"] in ("busy", "mix", "blast")]
for scene, marker in (("busy", "o"), ("mix", "s"), ("blast", "D")):
    pts = [(r["particles"], r["ms_per_step"], r["width"]) for r in active if r["scene"] == scene]
    b.scatter([p[0] for p in pts], [p[1] for p in pts], marker=marker, label=scene)
    for p in pts:
        b.annotate(f"{p[2]}²", (p[0], p[1]), fontsize=7, xytext=(3, 3), textcoords="offset points")
b.set_xscale("log")
b.set_yscale("log")
b.set_xlabel("moving particles")
b.set_ylabel("ms per step (1 thread)")
b.set_title("Step time against active particles")
b.grid(True, which="both", alpha=0.3)
b.legend(fontsize=8)
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
