#!/usr/bin/env python3
"""Markdown tables from one zbuffer_bench JSON output: every ratio compares runs of the same process.

Usage:
  build/bench/zbuffer_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
      --benchmark_out=bench.json --benchmark_out_format=json
  bench/ratio_table.py bench.json
Medians are used when the output has aggregates, else the single runs.
"""
import json
import sys
from collections import defaultdict


def load(path):
    with open(path) as f:
        data = json.load(f)
    runs = {}
    for b in data["benchmarks"]:
        if b.get("error_occurred"):
            continue
        name = b.get("run_name", b["name"])
        kind = b.get("run_type", "iteration")
        if kind == "aggregate" and b.get("aggregate_name") != "median":
            continue
        if kind == "iteration" and name in runs and runs[name].get("run_type") == "aggregate":
            continue
        runs[name] = b
    return data.get("context", {}), runs


def find(runs, prefix):
    for name, b in runs.items():
        if name.startswith(prefix + "/") or name == prefix:
            return b
    return None


def ms(b):
    if b is None:
        return None
    scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
    return b["real_time"] * scale


def fmt(v, digits=2):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}f}"
    return str(v)


def ratio(a, b):
    return None if a is None or b is None or b == 0 else a / b


def comparison_table(runs):
    scenes = sorted({n.split("/")[1] for n in runs if n.startswith("zbuffer_fast/")})
    rows = ["| scene | triangles | fast 2T ms | fast 1T ms | 1->2 T | Embree 2T ms | Embree / fast | llvmpipe ms | "
            "llvmpipe / fast | reference id+depth ms | mismatch vs reference | errors vs Embree (fast / llvmpipe) | "
            "binning B/tri | peak RSS MB |",
            "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for s in scenes:
        f2, f1 = find(runs, f"zbuffer_fast/{s}/threads:2"), find(runs, f"zbuffer_fast/{s}/threads:1")
        if f2 is None:
            continue
        e2 = find(runs, f"embree_packets/{s}/threads:2")
        lp = find(runs, f"llvmpipe/{s}")
        ref = find(runs, f"zbuffer_reference/{s}")
        if e2 is None and lp is None:
            continue
        rows.append("| " + " | ".join([
            s, fmt(int(f2.get("triangles", 0))), fmt(ms(f2)), fmt(ms(f1)), fmt(ratio(ms(f1), ms(f2))),
            fmt(ms(e2)), fmt(ratio(ms(e2), ms(f2)), 1), fmt(ms(lp)), fmt(ratio(ms(lp), ms(f2)), 1),
            fmt(ref.get("id_depth_ms") if ref else None), fmt(int(f2["mismatch_vs_reference"])) if "mismatch_vs_reference" in f2 else "-",
            f"{int(f2.get('error_vs_embree', -1))} / {int(lp['error_vs_embree']) if lp and 'error_vs_embree' in lp else '-'}",
            fmt(f2.get("binning_bytes_per_tri"), 0), fmt(f2.get("peak_rss_mb"), 0)]) + " |")
    return "\n".join(rows)


def throughput_table(runs):
    rows = ["| scene | threads | ms | Mtri/s | Gpx tested/s |", "|---|---:|---:|---:|---:|"]
    for name, b in sorted(runs.items()):
        parts = name.split("/")
        if parts[0] != "zbuffer_fast" or not (parts[1].startswith("large_") or parts[1].startswith("small_")):
            continue
        rows.append(f"| {parts[1]} | {parts[2].split(':')[1]} | {fmt(ms(b))} | {fmt(b.get('mtri_per_s'), 1)} | "
                    f"{fmt(b.get('gpx_tested_per_s'), 2)} |")
    return "\n".join(rows)


def scaling_tables(runs):
    tri = ["| scene | triangles | ms (2 threads) | Mtri/s |", "|---|---:|---:|---:|"]
    for name, b in sorted(runs.items(), key=lambda kv: kv[1].get("triangles", 0)):
        if name.startswith("scaling_triangles/"):
            tri.append(f"| {name.split('/')[1]} | {int(b['triangles'])} | {fmt(ms(b))} | {fmt(b.get('mtri_per_s'), 1)} |")
    res = ["| scene | resolution | ms (2 threads) | ns / pixel |", "|---|---|---:|---:|"]
    by_scene = defaultdict(list)
    for name, b in runs.items():
        if name.startswith("scaling_resolution/"):
            parts = dict(p.split(":") for p in name.split("/")[2:] if ":" in p)
            by_scene[name.split("/")[1]].append((int(parts["w"]), int(parts["h"]), b))
    for scene, items in sorted(by_scene.items()):
        for w, h, b in sorted(items):
            res.append(f"| {scene} | {w}x{h} | {fmt(ms(b))} | {fmt(ms(b) * 1e6 / (w * h))} |")
    return "\n".join(tri), "\n".join(res)


def resolve_table(runs):
    rows = ["| scene | serial ms | parallel ms | colour mismatches |", "|---|---:|---:|---:|"]
    scenes = sorted({n.split("/")[1] for n in runs if n.startswith("color_resolve/")})
    for s in scenes:
        serial, parallel = find(runs, f"color_resolve/{s}/parallel:0"), find(runs, f"color_resolve/{s}/parallel:1")
        rows.append(f"| {s} | {fmt(ms(serial))} | {fmt(ms(parallel))} | "
                    f"{fmt(int(parallel['color_mismatch_vs_serial'])) if parallel else '-'} |")
    return "\n".join(rows)


def main():
    context, runs = load(sys.argv[1])
    print(f"Machine: {context.get('num_cpus', '?')} x {context.get('mhz_per_cpu', '?')} MHz, "
          f"load average {', '.join(f'{x:.1f}' for x in context.get('load_avg', []))} at start\n")
    print("Comparison (1920x1080, id + depth frame; Embree: trace stage; llvmpipe: draw + read back):\n")
    print(comparison_table(runs) + "\n")
    print("Throughput:\n\n" + throughput_table(runs) + "\n")
    tri, res = scaling_tables(runs)
    print("Triangle count (sphere, 1920x1080):\n\n" + tri + "\n")
    print("Resolution:\n\n" + res + "\n")
    print("Colour resolve (separate from the id + depth frame):\n\n" + resolve_table(runs))


if __name__ == "__main__":
    main()
