#!/usr/bin/python3
"""Bench lines from a lab report's results.json: for rooms and for doors, the E632 error of the best
pipeline (ours) against the thesis's pipeline for that locale type (the peer: MMD for rooms, 3-NN for
doors, the thesis's choices), both measured in the same lab run. Prints one JSON line each,
`<prefix>_rooms_e632` and `<prefix>_doors_e632`; ratio = peer / ours (> 1: ours errs less)."""

import argparse
import json
import sys

PEERS = {"room": "thesis_mmd", "door": "thesis_3nn"}


def bench_lines(results, prefix):
    lines = []
    for kind, plural in (("room", "rooms"), ("door", "doors")):
        if kind not in results:
            raise KeyError("no %s results" % kind)
        section = results[kind]
        best, peer = section["best"], PEERS[kind]
        ours_e632 = section["pipelines"][best]["e632_error"]
        peer_e632 = section["pipelines"][peer]["e632_error"]
        lines.append({"bench": "%s_%s_e632" % (prefix, plural), "ours": round(100 * ours_e632, 2),
                      "peer": round(100 * peer_e632, 2), "unit": "% E632 error",
                      "ratio": round(peer_e632 / ours_e632, 2) if ours_e632 > 0 else None,
                      "peer_name": peer, "pipeline": best,
                      "chosen_by_inner_loo": round(100 * section["selection"]["e632_error"], 2)})
    return lines


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("results", help="the lab's results.json")
    p.add_argument("--prefix", required=True, help="the bench lines' name prefix, e.g. real_like")
    args = p.parse_args()
    try:
        with open(args.results) as f:
            results = json.load(f)
        lines = bench_lines(results, args.prefix)
    except (OSError, ValueError, KeyError, TypeError) as error:
        print("lab_results_bench.py: %s: %s" % (args.results, error), file=sys.stderr)
        return 1
    for line in lines:
        print(json.dumps(line), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
