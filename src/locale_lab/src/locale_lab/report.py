"""The lab's outputs: results.json, report.md and the figures, each written atomically."""

import json
import os
import sys
import tempfile

import numpy as np

# The thesis's own numbers (Table 5.6; sections 5.3 and 5.4), printed beside ours.
THESIS = {"room": {"name": "thesis_mmd", "pipeline": "MMD, 5 features", "e632": 0.0626},
          "door": {"name": "thesis_3nn", "pipeline": "3-NN, 5 features", "e632": 0.0250}}
TYPE_TITLES = {"room": "room locales", "door": "door locales"}


class Progress:
    """A one-line progress bar on stderr (plain lines when stderr is not a terminal)."""

    def __init__(self, label, width=30):
        self.label, self.width, self.last = label, width, -1
        self.tty = sys.stderr.isatty()

    def __call__(self, done, total):
        percent = int(100 * done / max(1, total))
        if percent == self.last or (not self.tty and percent not in (0, 100) and percent - self.last < 25):
            return
        self.last = percent
        filled = self.width * done // max(1, total)
        bar = "#" * filled + "." * (self.width - filled)
        end = "\n" if done >= total or not self.tty else ""
        sys.stderr.write("\r  %-44s [%s] %3d%%%s" % (self.label, bar, percent, end))
        sys.stderr.flush()


def write_atomically(path, write):
    """Writes through a temporary file in the same directory, then renames: never a half-written file."""
    directory = os.path.dirname(os.path.abspath(path))
    os.makedirs(directory, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=directory, prefix="." + os.path.basename(path), suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            write(f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def write_text(path, text):
    write_atomically(path, lambda f: f.write(text.encode()))


def percent(x):
    return "%.2f %%" % (100.0 * x)


def interval(ci):
    return "[%.2f, %.2f] %%" % (100.0 * ci[0], 100.0 * ci[1])


def public_results(results):
    """results.json: the documented shape, plus the details other tools may want."""
    out = {}
    for key, value in results.items():
        if key in ("room", "door"):
            pipelines = {}
            for name, p in value["pipelines"].items():
                pipelines[name] = {k: v for k, v in p.items() if k not in ("loo_predicted", "feature_indices")}
            out[key] = dict(value, pipelines=pipelines)
        else:
            out[key] = value
    return out


def write_json(path, results):
    write_text(path, json.dumps(public_results(results), indent=1, sort_keys=False) + "\n")


def confusion_table(confusion, labels):
    head = "| true \\ predicted | " + " | ".join(labels) + " |\n|" + "---|" * (len(labels) + 1) + "\n"
    rows = "".join("| %s | " % labels[i] + " | ".join(str(v) for v in row) + " |\n" for i, row in enumerate(confusion))
    return head + rows


def selection_table(steps):
    text = "| size | feature added | tau | LOO error |\n|---|---|---|---|\n"
    for i, s in enumerate(steps):
        text += "| %d | %s | %d | %s |\n" % (i + 1, s["name"], s["misclassified"], percent(s["error"]))
    return text


def estimates_table(pipelines):
    text = ("| pipeline | classifier | resubstitution | holdout | leave-one-out | E0 | E632 | E632 95 %% interval |\n"
            "|---|---|---|---|---|---|---|---|\n")
    for name, p in pipelines.items():
        text += "| `%s` | %s | %s | %s | %s | %s | **%s** | %s |\n" % (
            name, p["classifier"], percent(p["resubstitution_error"]), percent(p["holdout_error"]),
            percent(p["loo_error"]), percent(p["e0_error"]), percent(p["e632_error"]), interval(p["e632_ci"]))
    return text


def headline(results):
    lines = ["%-5s %-24s %-40s %9s %9s  %-18s %s" % ("type", "pipeline", "features", "LOO", "E632", "E632 interval",
                                                   "thesis E632")]
    for t in ("room", "door"):
        if t not in results:
            continue
        r = results[t]
        for name, p in r["pipelines"].items():
            features = ", ".join(p["features"])
            if len(features) > 40:
                features = features[:37] + "..."
            mark = " <- best" if name == r["best"] else ""
            thesis = ("%.2f %% (%s)" % (100 * THESIS[t]["e632"], THESIS[t]["pipeline"])) if name == THESIS[t]["name"] \
                else ""
            lines.append("%-5s %-24s %-40s %8.2f%% %8.2f%%  %-18s %s%s" % (
                t, name, features, 100 * p["loo_error"], 100 * p["e632_error"], interval(p["e632_ci"]), thesis, mark))
        if "selection" in r:
            s = r["selection"]
            lines.append("%-5s %-24s %-40s %9s %8.2f%%  %-18s (the choice made inside each bootstrap sample)" % (
                t, "chosen-by-inner-LOO", "/".join(s["candidates"]), "", 100 * s["e632_error"], interval(s["e632_ci"])))
    return "\n".join(lines)


def markdown(results, figures, dataset, skipped):
    md = ["# Locale classification lab", "",
          "Dataset: `%s` (%d map sets skipped as unreadable). Bootstrap: B = %d, seed %d. Errors are fractions "
          "of misclassified patterns; intervals are the thesis's binomial (normal) 95 %% intervals with n the "
          "number of patterns (holdout: the test patterns)." % (dataset, skipped, results["bootstrap"]["samples"],
                                                               results["bootstrap"]["seed"]), "",
          "## Headline", "", "```", headline(results), "```", "",
          "The thesis (Table 5.6): rooms E632 %.2f %% (MMD), doors %.2f %% (3-NN)." % (
              100 * THESIS["room"]["e632"], 100 * THESIS["door"]["e632"]), ""]
    for t, locales in sorted(results.get("seen_once", {}).items()):
        md += ["%s seen once: no leave-one-out score (left out of training and testing): %s." % (
            TYPE_TITLES[t].capitalize(), ", ".join("`%s`" % l["id"] for l in locales)), ""]
    numbers = {"room": ("5.1", "5.2", "4.3", "5.1"), "door": ("5.4", "5.5", "4.4", "5.2")}
    for t in ("room", "door"):
        if t not in results:
            continue
        r = results[t]
        sel, conf, star, scatter = numbers[t]
        md += ["## %s" % TYPE_TITLES[t].capitalize(), "",
               "%d locales x %d map sets: %s." % (r["classes"], r["patterns"] // max(1, r["classes"]),
                                                  ", ".join(r["class_names"])), ""]
        for name in ("thesis_3nn", "thesis_mmd"):
            p = r["pipelines"][name]
            md += ["### Table %s%s: forward selection, %s (`%s`)" % (sel, "(a)" if name == "thesis_3nn" else "(b)",
                                                                    p["classifier"], name), "",
                   selection_table(p["selection"]),
                   "The first %d are kept: %s." % (len(p["features"]), ", ".join(p["features"])), ""]
        p3 = r["pipelines"]["thesis_3nn"]
        md += ["### Table %s: leave-one-out confusion matrix, `thesis_3nn`" % conf, "",
               confusion_table(p3["confusion"], r["class_ids"]), ""]
        best = r["pipelines"][r["best"]]
        md += ["### Leave-one-out confusion matrix of the best pipeline, `%s`" % r["best"], "",
               confusion_table(best["confusion"], r["class_ids"]), ""]
        md += ["### Table 5.6%s: error estimates of every pipeline" % ("(a)" if t == "room" else "(b)"), "",
               estimates_table(r["pipelines"]), ""]
        md += ["Best by leave-one-out error (ties: the simpler pipeline): `%s`." % r["best"]]
        if "selection" in r:
            s = r["selection"]
            md += ["Choosing among %s by leave-one-out *inside each bootstrap sample* and testing the choice on the "
                   "patterns it left out gives E632 %s %s (E0 %s): the estimate of the whole procedure, which never "
                   "sees its test patterns. Chosen per sample: %s." % (
                       ", ".join("`%s`" % c for c in s["candidates"]), percent(s["e632_error"]), interval(s["e632_ci"]),
                       percent(s["e0_error"]), ", ".join("%s %d" % (c, n) for c, n in s["chosen_counts"].items()))]
        md += [""]
        if r.get("unknown", {}).get("rates"):
            u = r["unknown"]
            md += ["### Unknown locales (`%s`)" % u["pipeline"], "",
                   "Each locale in turn is left out of training; the other locales' map sets are split %d/%d into "
                   "training and known test patterns. A map set is reported unknown when its distance to every "
                   "training map set exceeds the threshold: a quantile of the training map sets' distances to their "
                   "nearest same-locale neighbour (training data only)." % (70, 30), "",
                   "| quantile | threshold (mean) | false accept | false reject | known but misclassified |",
                   "|---|---|---|---|---|"]
            for row in u["rates"]:
                md.append("| %.2f | %.3f | %s (%d unknown) | %s (%d known) | %s |" % (
                    row["quantile"], row["mean_threshold"], percent(row["false_accept"]), row["unknown_tested"],
                    percent(row["false_reject"]), row["known_tested"], percent(row["known_error"])))
            md += ["", "The rule in use: quantile %.2f." % u["quantile"], ""]
        md += ["### Figure %s: star plot of the class centroids" % star, "", "![](%s)" % figures[t]["star"], "",
               "### Figure %s: the chosen features, pairwise (`thesis_mmd`)" % scatter, "",
               "![](%s)" % figures[t]["scatter"], ""]
    if results.get("agreement"):
        md += ["## Door and room classifiers on the same visit", "",
               "| classifiers | both right | one wrong | both wrong |", "|---|---|---|---|"]
        for key in ("agreement_thesis", "agreement"):
            a = results.get(key)
            if a:
                md.append("| %s | %d | %d | %d |" % (a["pipelines"], a["both_right"], a["one_wrong"], a["both_wrong"]))
        md += ["", "The thesis: in agreement 95 times out of 100, never both wrong.", ""]
    return "\n".join(md) + "\n"


def star_plot(path, table, X, names, title):
    """Figures 4.3 / 4.4: each locale's centroid of the z-scored features, one axis per feature."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    Z = (X - X.mean(axis=0)) / np.where(X.std(axis=0) > 0, X.std(axis=0), 1.0)
    y = np.array(table.y)
    angles = np.linspace(0, 2 * np.pi, len(names), endpoint=False)
    cols = 5
    rows = (table.classes + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, subplot_kw={"polar": True}, figsize=(3 * cols, 3.2 * rows))
    for c, ax in enumerate(np.atleast_1d(axes).ravel()):
        if c >= table.classes:
            ax.axis("off")
            continue
        r = np.clip(Z[y == c].mean(axis=0), -3, 3) + 3  # radius 0 is -3 sigma, 3 the mean of all
        ax.plot(np.append(angles, angles[0]), np.append(r, r[0]), lw=1.2)
        ax.fill(angles, r, alpha=0.25)
        ax.set_ylim(0, 6)
        ax.set_xticks(angles)
        ax.set_xticklabels([str(i + 1) for i in range(len(names))], fontsize=6)
        ax.set_yticklabels([])
        ax.set_title(table.class_names[c], fontsize=9)
    fig.suptitle(title + " (features 1..%d in Table 4.1 order: %s ... %s)" % (len(names), names[0], names[-1]),
                 fontsize=10)
    save_figure(fig, path)


def scatter_plot(path, table, X, names, features, title):
    """Figures 5.1 / 5.2: every pair of the chosen features, one colour per locale."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    Z = (X - X.mean(axis=0)) / np.where(X.std(axis=0) > 0, X.std(axis=0), 1.0)
    k = len(features)
    fig, axes = plt.subplots(k, k, figsize=(2.4 * k, 2.4 * k), squeeze=False)
    y = np.array(table.y)
    colours = plt.cm.tab10(np.linspace(0, 1, max(10, table.classes)))
    for i in range(k):
        for j in range(k):
            ax = axes[i][j]
            if i == j:
                ax.text(0.5, 0.5, names[features[i]], ha="center", va="center", fontsize=9, transform=ax.transAxes)
            else:
                for c in range(table.classes):
                    ax.scatter(Z[y == c, features[j]], Z[y == c, features[i]], s=8, color=colours[c],
                               label=table.class_names[c])
            ax.set_xticks([])
            ax.set_yticks([])
    handles, labels = axes[0][1].get_legend_handles_labels() if k > 1 else ([], [])
    if handles:
        fig.legend(handles, labels, loc="upper right", fontsize=7, markerscale=2)
    fig.suptitle(title, fontsize=10)
    save_figure(fig, path)


def save_figure(fig, path):
    import matplotlib.pyplot as plt

    write_atomically(path, lambda f: fig.savefig(f, format="png", dpi=90))
    plt.close(fig)
