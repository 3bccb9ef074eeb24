#!/usr/bin/python3
"""The experiment on real floor plans (issue 8): every plan of a folder laid out like the floor-plan
collection (NAME.png, NAME_furnitures.png, NAME_gt_segmentation.png) becomes two worlds, empty and
furnished (image_to_world: rooms from the ground-truth label image, their doorways where its thin lines
cut free space); each locale the exploration planner can drive (build_dataset --skip-unexplorable) is
mapped RUNS times; the lab classifies each building's rooms and doors; the building's locale database
(build_locale_database: the graph from the world's doorways) is recognised along routes with and
without the topological priors, and after kidnappings (route_bench). Writes OUT/<plan>_<variant>/
(world, dataset, the lab's report and results.json, locales.yaml, route.json), OUT/floorplans.json and
OUT/floorplans.md: per building and overall, the E632 error of rooms and doors for the thesis's
pipelines and the best one, and the share right along routes.

usage: run_floorplans.py FOLDER OUT [--runs 10] [--jobs 2] [--seed 1] [--bootstrap 200] [--plans a,b]
                         [--texture-seed 1] [--report REPORT.md] [--rows DIR] [--fresh]
The walls carry paint, posters and door frames for the cameras (image_to_world --texture-seed; 0: plain
walls), and the lab runs a second time without the vision maps (locale_lab --without-sensors vision):
what the cameras add, per building.
With --report, the table also goes into that report (the lab's out/report.md), as a section of its own
that a later run replaces.

The whole collection takes hours, so a run can be stopped and started again: a building whose row was
written (OUT/<plan>_<variant>/row.json) with the same runs, seed and bootstrap, from plan images with the
same contents and by the same code (the sources of the packages it runs), is taken as it is; one that
failed or was cut off is built again. --fresh builds all.
--routes-only: no building is built; every row OUT already has (its dataset and locale database beside
it) gets its route recognition made again by today's route_bench, marked with the commit (route.code;
a row whose routes that commit already made is taken as it is), and the table is made from them: for a change to the recogniser or the belief filter alone, which
leaves the worlds, datasets and the lab's figures as they were.
--rows DIR takes finished rows kept elsewhere as well (DIR/<plan>_<variant>.json, the same format; the
repository keeps the rows of its own full run in src/locale_import/results/floorplans), under the same rule.
"""

import argparse
import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile
import time

import roslib.packages
from locale_world import load_world

ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.realpath(__file__)), ".."))
ROBOT = os.path.join(ROOT, "src", "locale_sim", "config", "rome.yaml")
# --real-like: the robot of the real logs (a front laser) and build_dataset's real-like preset.
REAL_LIKE_ROBOT = os.path.join(ROOT, "src", "locale_sim", "config", "rome_front_laser.yaml")
PIPELINES = ("thesis_mmd", "thesis_3nn")
# Recognition along routes (route_bench): routes per building, trained on the first 7 of every 10 runs.
ROUTES = 50
ROUTE_TRAIN_RUNS = 7


def tool(package, name):
    return roslib.packages.find_node(package, name)[0]


def run(args, log):
    with open(log, "a") as f:
        f.write("$ %s\n" % " ".join(args))
        f.flush()
        return subprocess.run(args, stdout=f, stderr=subprocess.STDOUT).returncode


def plans_in(folder, wanted):
    names = sorted(f[:-len("_gt_segmentation.png")] for f in os.listdir(folder) if f.endswith("_gt_segmentation.png"))
    return [n for n in names if not wanted or n in wanted]


def plan_summary(folder, name, scratch):
    """The empty plan's world in brief: how many doorways (a door locale each; buildings are measured
    fewest first, so a run cut off part way has finished as many as it could), rooms, and rooms
    with a look-alike (another room of the same area and perimeter within 5 %: their maps, each in its
    own locale frame, differ only by what the walls look like). None if the world cannot be built."""
    world = os.path.join(scratch, name + ".world.yaml")
    if subprocess.run([tool("locale_world", "image_to_world"), "--occupancy", os.path.join(folder, name + ".png"),
                       "--labels", os.path.join(folder, name + "_gt_segmentation.png"), "--out", world],
                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL).returncode:
        return None
    parsed = load_world(world)
    shapes = [shape_of(r.polygon) for r in parsed.rooms]
    alike = sum(1 for i, (area, perimeter) in enumerate(shapes)
                if any(j != i and abs(area - a) <= 0.05 * area and abs(perimeter - p) <= 0.05 * perimeter
                       for j, (a, p) in enumerate(shapes)))
    return {"doorways": len(parsed.doorways), "rooms": len(shapes), "look_alike_rooms": alike}


def shape_of(polygon):
    """(area, perimeter) of a polygon [[x, y], ...]."""
    pairs = list(zip(polygon, polygon[1:] + polygon[:1]))
    area = abs(sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in pairs)) / 2
    return area, sum(math.hypot(x1 - x0, y1 - y0) for (x0, y0), (x1, y1) in pairs)


def write_atomically(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


# The code a row comes from: the sources of every package the experiment runs and the robot, so that a
# row made before a fix is built again (documentation and tests are left out).
CODE_PACKAGES = ("locale_core", "locale_world", "locale_vision", "locale_sim", "locale_features", "locale_classify",
                 "locale_lab", "locale_topology", "locale_localization", "locale_manager", "locale_import")
CODE_FOLDERS = ("include", "src", "scripts", "tools", "config")


def code_fingerprint():
    digest = hashlib.sha256()
    for package in CODE_PACKAGES:
        for folder in CODE_FOLDERS:
            top = os.path.join(ROOT, "src", package, folder)
            for here, dirs, files in sorted(os.walk(top)):
                dirs.sort()
                for f in sorted(files):
                    if f.endswith((".pyc", ".md")):
                        continue
                    path = os.path.join(here, f)
                    digest.update(os.path.relpath(path, ROOT).encode() + b"\0")
                    with open(path, "rb") as source:
                        digest.update(source.read())
    return digest.hexdigest()


def inputs_of(folder, name, variant, args):
    """What a building's row depends on: the options, the plan images' contents (SHA-256; not their
    modification times, which a copy of the folder changes) and the code (code_fingerprint)."""
    images = [name + (".png" if variant == "empty" else "_furnitures.png"), name + "_gt_segmentation.png"]
    inputs = {"runs": args.runs, "seed": args.seed, "bootstrap": args.bootstrap, "code": args.code,
              "texture_seed": args.texture_seed, "images": {i: content_hash(os.path.join(folder, i)) for i in images}}
    if args.real_like:  # absent otherwise, so the thesis-style rows kept before it stay valid
        inputs["real_like"] = True
    return inputs


def content_hash(path):
    if not os.path.isfile(path):
        return None
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def finished_row(path, inputs):
    """The row an earlier run wrote for these inputs, or None (none, another run's, unreadable)."""
    try:
        with open(path) as f:
            saved = json.load(f)
    except (OSError, ValueError):
        return None
    return saved.get("row") if saved.get("inputs") == inputs and "error" not in saved.get("row", {"error": 1}) else None


def building(folder, out, name, variant, args):
    """One building: world, dataset, lab. Returns its row (errors as text) and keeps it in row.json."""
    here = os.path.join(out, "%s_%s" % (name, variant))
    if args.routes_only:
        return routes_again(here, name, variant, args)
    os.makedirs(here, exist_ok=True)
    inputs = inputs_of(folder, name, variant, args)
    if not args.fresh:
        row = finished_row(os.path.join(here, "row.json"), inputs)
        if row:
            return dict(row, resumed="from the earlier run")
        kept = os.path.join(args.rows, "%s_%s.json" % (name, variant)) if args.rows else ""
        row = finished_row(kept, inputs) if kept else None
        if row:
            write_atomically(os.path.join(here, "row.json"), json.dumps({"inputs": inputs, "row": row}, indent=1))
            return dict(row, resumed="from " + kept)
    started = time.time()
    row = measure_building(folder, here, name, variant, args)
    row["elapsed_s"] = round(time.time() - started)
    write_atomically(os.path.join(here, "row.json"), json.dumps({"inputs": inputs, "row": row}, indent=1))
    return row


def routes_again(here, name, variant, args):
    """--routes-only: the row kept in `here`, its route recognition made again on its own database."""
    try:
        with open(os.path.join(here, "row.json")) as f:
            saved = json.load(f)
    except (OSError, ValueError):
        return {"building": name, "variant": variant, "error": "no row in %s to recompute routes for" % here,
                "resumed": "nothing to recompute"}
    row = saved.get("row", {})
    if row.get("route", {}).get("code") == args.commit:  # a run stopped part way goes on where it stopped
        return dict(row, resumed="routes of this commit already")
    if "error" in row or not os.path.isfile(os.path.join(here, "locales.yaml")):
        return dict(row, building=name, variant=variant, error=row.get("error", "no locales.yaml in " + here),
                    resumed="nothing to recompute")
    route = route_recognition(os.path.join(here, "locales.yaml"), here, os.path.join(here, "log.txt"), args)
    if route:
        row["route"] = dict(route, code=args.commit)
    saved["row"] = row
    write_atomically(os.path.join(here, "row.json"), json.dumps(saved, indent=1))
    return dict(row, resumed="routes recomputed")


def measure_building(folder, here, name, variant, args):
    log = os.path.join(here, "log.txt")
    if os.path.exists(log):
        os.replace(log, log + ".previous")  # the log of this run alone; the last one kept beside it
    plan = os.path.join(folder, name + (".png" if variant == "empty" else "_furnitures.png"))
    row = {"building": name, "variant": variant}
    if not os.path.isfile(plan):
        return dict(row, error="no " + os.path.basename(plan))
    world = os.path.join(here, "world.yaml")
    if run([tool("locale_world", "image_to_world"), "--occupancy", plan, "--labels",
            os.path.join(folder, name + "_gt_segmentation.png"), "--texture-seed", str(args.texture_seed),
            "--out", world], log):
        return dict(row, error="image_to_world failed (see %s)" % log)
    dataset = os.path.join(here, "dataset")
    style = ["--robot", REAL_LIKE_ROBOT, "--real-like"] if args.real_like else ["--robot", ROBOT]
    if run([tool("locale_sim", "build_dataset"), "--world", world] + style + ["--runs", str(args.runs),
            "--seed", str(args.seed), "--jobs", str(args.jobs), "--skip-unexplorable", "--out", dataset], log):
        return dict(row, error="build_dataset failed (see %s)" % log)
    if run(["/usr/bin/python3", tool("locale_lab", "locale_lab"), "--dataset", dataset, "--out", here, "--world",
            world, "--bootstrap", str(args.bootstrap), "--seed", str(args.seed)], log):
        return dict(row, error="the lab found too little to classify (see %s)" % log)
    # What the cameras add: the same dataset without its vision maps (the real-like robot has no cameras).
    blind = os.path.join(here, "without_vision")
    without_vision = None
    if not args.real_like:
        if run(["/usr/bin/python3", tool("locale_lab", "locale_lab"), "--dataset", dataset, "--out", blind,
                "--world", world, "--bootstrap", str(args.bootstrap), "--seed", str(args.seed),
                "--without-sensors", "vision"], log) == 0:
            with open(os.path.join(blind, "results.json")) as f:
                without_vision = json.load(f)
    database = os.path.join(here, "locales.yaml")
    if run([tool("locale_manager", "build_locale_database"), "--world", world, "--dataset", dataset,
            "--out", database], log):
        return dict(row, error="build_locale_database failed (see %s)" % log)
    route = route_recognition(database, here, log, args)
    if route:
        row["route"] = route
    with open(os.path.join(here, "results.json")) as f:
        results = json.load(f)
    for t in ("room", "door"):
        r = results.get(t)
        if not r:
            continue
        row[t] = {"classes": r["classes"], "patterns": r["patterns"], "best": r["best"],
                  "best_e632": r["pipelines"][r["best"]]["e632_error"],
                  "seen_once": len(results.get("seen_once", {}).get(t, []))}
        for p in PIPELINES:
            row[t][p] = r["pipelines"][p]["e632_error"]
        blind_r = (without_vision or {}).get(t)
        if blind_r:
            row[t]["without_vision"] = {"best": blind_r["best"],
                                        "best_e632": blind_r["pipelines"][blind_r["best"]]["e632_error"]}
    return row


def route_recognition(database, here, log, args):
    """route_bench on the building's database: recognition along routes with and without the priors, and
    kidnapped-robot recovery; trained on the first ROUTE_TRAIN_RUNS of every 10 runs, tested on the rest.
    None with fewer than 2 runs (nothing to hold out) or when the bench fails (its message in the log)."""
    if args.runs < 2:
        return None
    command = [tool("locale_localization", "route_bench"), "--database", database, "--routes", str(ROUTES),
               "--train-runs", str(max(1, ROUTE_TRAIN_RUNS * args.runs // 10)), "--seed", str(args.seed)]
    with open(log, "a") as err:
        err.write("$ %s\n" % " ".join(command))
        err.flush()
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=err, universal_newlines=True)
    if done.returncode:
        return None
    r = json.loads(done.stdout)
    write_atomically(os.path.join(here, "route.json"), done.stdout)
    return {k: r[k] for k in ("accuracy_with_priors", "accuracy_without_priors", "recognitions", "unknown",
                              "kidnaps", "kidnaps_recovered", "kidnaps_recovered_within_2",
                              "mean_locales_to_recover", "most_locales_to_recover", "ms_per_recognition",
                              "passed_without_map_sets")}


def spread(values):
    if not values:
        return None
    mean = sum(values) / len(values)
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1)) if len(values) > 1 else 0.0
    return {"n": len(values), "mean": mean, "sd": sd, "min": min(values), "max": max(values)}


def markdown(rows, overall, args, summaries):
    pct = lambda v: "%.1f %%" % (100 * v) if v is not None else "-"
    lines = ["# The floor-plan experiment" + (", real-like" if args.real_like else ""), "",
             ("Real-like (`build_dataset --real-like`: a front laser only, rooms visited in part, doorways passed "
              "both ways, map frames from the path, people walking by). " if args.real_like else "") +
             "Each building's locales mapped %d times (seed %d), the lab's E632 error (B = %d); rooms | doors. "
             "`best`: the lab's best pipeline on leave-one-out. `look-alikes`: the plan's rooms that have another "
             "of the same area and perimeter (within 5 %%), of all its rooms with a doorway." % (
                 args.runs, args.seed, args.bootstrap), "",
             "| building | variant | look-alikes | rooms | MMD | 3-NN | best | doors | MMD | 3-NN | best |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        plan = summaries.get(r["building"])
        alike = "%d of %d" % (plan["look_alike_rooms"], plan["rooms"]) if plan else "-"
        if "error" in r:
            lines.append("| %s | %s | %s | %s |  |  |  |  |  |  |  |" % (r["building"], r["variant"], alike, r["error"]))
            continue
        cells = []
        for t in ("room", "door"):
            x = r.get(t)
            cells += ([str(x["classes"]), pct(x["thesis_mmd"]), pct(x["thesis_3nn"]),
                       "%s (%s)" % (pct(x["best_e632"]), x["best"])] if x else ["-", "-", "-", "-"])
        lines.append("| %s | %s | %s | %s |" % (r["building"], r["variant"], alike, " | ".join(cells)))
    lines += ["", "Recognition along routes (`route_bench`, %d routes a building: a random door to a random room along "
              "the route the locale graph plans, each locale recognised from a map set of runs 7-9 the recogniser "
              "did not train on; trained on runs 0-6). `priors`: the belief filter's most likely locale; `alone`: "
              "the nearest pattern; `kidnapped`: each route's start a kidnapping from the last route's room, of "
              "those the share whose belief was right again within 2 locales, and the mean locales it took." % ROUTES,
              "", "| building | variant | recognitions | priors | alone | kidnapped: within 2 | mean locales |",
              "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        x = r.get("route")
        if x:
            lines.append("| %s | %s | %d | %s | %s | %s | %.2f |" % (
                r["building"], r["variant"], x["recognitions"], pct(x["accuracy_with_priors"]),
                pct(x["accuracy_without_priors"]), pct(x["kidnaps_recovered_within_2"] / max(1, x["kidnaps"])),
                x["mean_locales_to_recover"]))
        elif "error" not in r:
            lines.append("| %s | %s | - | - | - | - | - |" % (r["building"], r["variant"]))
    if any("without_vision" in r.get(t, {}) for r in rows for t in ("room", "door")):
        lines += ["", "What the cameras add (the walls painted, postered and framed per room, `--texture-seed %d`): "
                  "the best pipeline's E632 with every map, and the lab once more without the vision maps "
                  "(`locale_lab --without-sensors vision`)." % args.texture_seed, "",
                  "| building | variant | rooms | without vision | doors | without vision |",
                  "| --- | --- | --- | --- | --- | --- |"]
        for r in rows:
            cells = []
            for t in ("room", "door"):
                x = r.get(t) or {}
                w = x.get("without_vision")
                cells += [pct(x.get("best_e632")), "%s (%s)" % (pct(w["best_e632"]), w["best"]) if w else "-"]
            if "error" not in r:
                lines.append("| %s | %s | %s |" % (r["building"], r["variant"], " | ".join(cells)))
    for title, key in (("Overall (mean +- sd, min to max, over the buildings with that locale type)", "all"),
                       ("Over the buildings where fewer than half the rooms have a look-alike", "distinct"),
                       ("Over the buildings where half the rooms or more have a look-alike", "look_alike")):
        lines += ["", title + ":", "", "| locale type | pipeline | buildings | mean | sd | min | max |",
                  "| --- | --- | --- | --- | --- | --- | --- |"]
        for t in ("room", "door"):
            for p in PIPELINES + ("best", "best_without_vision"):
                s = overall[key][t][p]
                if s:
                    lines.append("| %s | %s | %d | %s | %s | %s | %s |" % (t, p.replace("_", " "), s["n"], pct(s["mean"]),
                                                                          pct(s["sd"]), pct(s["min"]), pct(s["max"])))
        for p, label in (("with_priors", "right, with the priors"), ("without_priors", "right, nearest pattern alone"),
                         ("recovered_within_2", "kidnapped, right again within 2")):
            s = overall[key]["route"][p]
            if s:
                lines.append("| routes | %s | %d | %s | %s | %s | %s |" % (label, s["n"], pct(s["mean"]), pct(s["sd"]),
                                                                       pct(s["min"]), pct(s["max"])))
    return "\n".join(lines) + "\n"


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("folder")
    p.add_argument("out")
    p.add_argument("--runs", type=int, default=10)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--bootstrap", type=int, default=200)
    p.add_argument("--plans", default="", help="comma-separated plan names (default: all)")
    p.add_argument("--texture-seed", type=int, default=1,
                   help="the walls' paint and posters for the cameras (image_to_world; 0: plain walls)")
    p.add_argument("--report", default="", help="a report to put the table into (its own section)")
    p.add_argument("--rows", default="", help="a folder of finished rows kept elsewhere, taken like this run's own")
    p.add_argument("--fresh", action="store_true", help="build every building again, none taken from an earlier run")
    p.add_argument("--routes-only", action="store_true",
                   help="build nothing: make every kept row's route recognition again with today's route_bench")
    p.add_argument("--real-like", action="store_true",
                   help="real-like datasets: the front-laser robot and build_dataset's --real-like preset")
    args = p.parse_args(argv)
    if not os.path.isdir(args.folder):
        print("run_floorplans: no folder %s" % args.folder, file=sys.stderr)
        return 2
    plans = plans_in(args.folder, set(filter(None, args.plans.split(","))))
    if not plans:
        print("run_floorplans: no NAME_gt_segmentation.png in %s" % args.folder, file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    args.code = code_fingerprint()
    args.commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"], stdout=subprocess.PIPE,
                                 stderr=subprocess.DEVNULL, universal_newlines=True).stdout.strip() or "unknown"
    rows, started = [], time.time()
    with tempfile.TemporaryDirectory() as scratch:
        summaries = {n: plan_summary(args.folder, n, scratch) for n in plans}
    for name in sorted(plans, key=lambda n: (summaries[n] or {}).get("doorways", 0)):
        for variant in ("empty", "furnished"):
            row = building(args.folder, args.out, name, variant, args)
            resumed = row.pop("resumed", False)
            rows.append(row)
            print("run_floorplans: %s %s: %s (%s; %.0f s so far)" % (name, variant, row.get("error") or "rooms %s, doors %s" % (
                row.get("room", {}).get("best_e632"), row.get("door", {}).get("best_e632")),
                resumed or "%d s" % row["elapsed_s"], time.time() - started),
                file=sys.stderr, flush=True)
    rows.sort(key=lambda r: (plans.index(r["building"]), r["variant"]))  # the table in name order
    def mostly_alike(r):
        plan = summaries.get(r["building"])
        return bool(plan and plan["rooms"] and plan["look_alike_rooms"] >= 0.5 * plan["rooms"])

    groups = {"all": rows, "distinct": [r for r in rows if not mostly_alike(r)],
              "look_alike": [r for r in rows if mostly_alike(r)]}
    def value(r, t, pl):
        if pl == "best":
            return r[t]["best_e632"]
        if pl == "best_without_vision":
            return r[t].get("without_vision", {}).get("best_e632")
        return r[t][pl]

    overall = {key: {t: {pl: spread([v for v in (value(r, t, pl) for r in group if t in r) if v is not None])
                         for pl in PIPELINES + ("best", "best_without_vision")} for t in ("room", "door")}
               for key, group in groups.items()}
    for key, group in groups.items():
        routed = [r["route"] for r in group if "route" in r]
        overall[key]["route"] = {
            "with_priors": spread([x["accuracy_with_priors"] for x in routed]),
            "without_priors": spread([x["accuracy_without_priors"] for x in routed]),
            "recovered_within_2": spread([x["kidnaps_recovered_within_2"] / max(1, x["kidnaps"]) for x in routed])}
    summary = {"runs": args.runs, "seed": args.seed, "bootstrap": args.bootstrap, "real_like": args.real_like,
               "texture_seed": args.texture_seed,
               "plans": summaries, "buildings": rows,
               "overall": overall, "elapsed_s": round(time.time() - started),
               "building_s": sum(r.get("elapsed_s", 0) for r in rows)}
    write_atomically(os.path.join(args.out, "floorplans.json"), json.dumps(summary, indent=1))
    write_atomically(os.path.join(args.out, "floorplans.md"), markdown(rows, overall, args, summaries))
    if args.report:
        into_report(args.report, markdown(rows, overall, args, summaries))
    print(markdown(rows, overall, args, summaries))
    return 0


def into_report(path, table):
    """The table as the report's floor-plan section, replacing the one an earlier run put there."""
    begin, end = "<!-- floorplans: run_floorplans.py -->", "<!-- /floorplans -->"
    text = open(path).read() if os.path.isfile(path) else ""
    if begin in text and end in text:
        text = text[:text.index(begin)] + text[text.index(end) + len(end):].lstrip("\n")
    text = text.rstrip("\n") + "\n\n" + begin + "\n" + table.replace("# The floor-plan", "## The floor-plan") + end + "\n"
    write_atomically(path, text)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
