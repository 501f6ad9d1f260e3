#!/usr/bin/env python3
"""Post-classification against pre-integrated classification, from a `cornrow bench` results.csv run
with --classifications post,preintegrated: one Markdown table per volume and view (or over all views
with --worst: mean frame time, worst view's PSNR), rows mode x step, columns the two classifications'
frame time and PSNR (with --filters: each classification with each filter the frames used). A PSNR the reference cannot back is written "> X" (the bench's claimed bound).

    python3 scripts/classification_table.py out/bench-stiff/results.csv [--worst]
"""
import csv
import sys
from collections import defaultdict


def fraction(step):
    for name, value in (("2", 2.0), ("1", 1.0), ("1/2", 0.5), ("1/4", 0.25), ("1/8", 0.125)):
        if abs(step - value) < 1e-9:
            return name
    return f"{step:g}"


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    worst = "--worst" in sys.argv[2:]
    rows = list(csv.DictReader(open(sys.argv[1], newline="")))
    groups = defaultdict(list)  # (volume, view) -> rows
    for r in rows:
        groups[(r["volume"], "all views" if worst else f"azimuth {float(r['azimuth']):g}")].append(r)
    for (volume, view), members in groups.items():
        cells = defaultdict(list)  # (mode, step, classification, filter used) -> rows
        for r in members:
            cells[(r["mode"], float(r["step"]), r["classification"], r.get("filter") or "hardware")].append(r)
        filters = [f for f in ("hardware", "exact") if any(k[3] == f for k in cells)]
        columns = [(c, f) for c in ("post", "preintegrated") for f in filters]
        names = [("post" if c == "post" else "pre-integrated") + (f", {f} filter" if len(filters) > 1 else "")
                 for c, f in columns]
        print(f"**{volume}, {view}** (frame ms / PSNR dB{', mean ms and worst view' if worst else ''})\n")
        print("| mode | step | " + " | ".join(names) + " |\n|" + " --- |" * (2 + len(names)))
        modes = sorted({k[0] for k in cells}, key=["axis2d", "axis3d", "view", "ray"].index)
        for mode in modes:
            for step in sorted({k[1] for k in cells if k[0] == mode}, reverse=True):
                text = []
                for c, f in columns:
                    rs = cells.get((mode, step, c, f), [])
                    if not rs:
                        text.append("-")
                        continue
                    ms = sum(float(r["frame_ms_median"]) for r in rs) / len(rs)
                    low = min(rs, key=lambda r: float(r["psnr_claimed"]))
                    bound = "" if low["psnr_backed"] == "true" else "> "
                    text.append(f"{ms:.1f} / {bound}{float(low['psnr_claimed']):.1f}")
                print(f"| {mode} | {fraction(step)} | " + " | ".join(text) + " |")
        print()


if __name__ == "__main__":
    main()
