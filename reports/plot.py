#!/usr/bin/python3
"""The report's pictures: DIR/results.json and DIR/data/ -> DIR/plots/*.png and DIR/plots/manifest.json.

Usage: /usr/bin/python3 reports/plot.py DIR

The folder layout and the manifest format are in docs/report-data.md. This script computes no physics:
it draws values that are already in results.json (a closed form is a row's `expected` with reference
"analytic") or in the kept trajectory CSVs (projections and norms of the recorded vectors only).

What a test's pictures draw is data, not code here: DIR/data/plots.json, written by the test's kind
(harness/kinds/<kind>/kind.cpp), names for each picture one of the LAYOUTS below with its metrics or
columns, axis labels, reference lines, file name and caption. Nothing here knows a test by its name.

Every picture is drawn on its own: one that cannot be drawn, or that raises, goes to the manifest's
"missing" list with the reason, and the others are still drawn.

Exit codes: 0 when it ran (even if some pictures are missing); 2 for a bad invocation (no DIR, no
readable DIR/results.json); 3 when matplotlib or numpy cannot be imported (the manifest says so).
"""

import json
import math
import os
import re
import sys
import traceback
import warnings

EXIT_OK = 0
EXIT_BAD_INVOCATION = 2
EXIT_NO_MATPLOTLIB = 3

DPI = 100                           # with the figure sizes below: <= 1000 x 800 px, well under 300 kB
PNG_METADATA = {"Software": None}   # no version string: the same input gives the same bytes
RESIDUAL_FLOOR = 1e-17              # |e' - e| = 0 exactly is drawn here on the log axis
SPARSE_SERIES = 30                  # series with at most this many points get markers
ASSERTED = ("pass", "fail", "expected_divergence")

MODEL_STYLES = [("o", "-"), ("s", "--"), ("^", ":"), ("D", "-."), ("v", (0, (5, 1))), ("x", (0, (1, 3)))]
KNOWN_MODELS = ["hooke", "hertz", "flores"]


class Missing(Exception):
    """A picture that cannot be drawn from the data at hand; the message is the reason."""


# ---------------------------------------------------------------------------------------------------
# Reading


def code_label(code, variant):
    return code + " (" + variant + ")" if variant else code


def row_label(row):
    return code_label(row.get("code", ""), row.get("variant", ""))


def number(x):
    """A JSON number, or None for null / absent / non-finite."""
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        return None
    return float(x) if math.isfinite(x) else None


def safe_name(text):
    return re.sub(r"[^A-Za-z0-9._-]", "_", text)


def label_value(label, key):
    """The number in a case label such as "e=0.500" or "phi=62.5" (key "e" or "phi"), else None."""
    m = re.search(r"(?:^|[\s,;])" + re.escape(key) + r"\s*=\s*([-+0-9.eE]+)", label or "")
    if not m:
        return None
    try:
        return float(m.group(1))
    except ValueError:
        return None


def read_table(path, rel, text_columns):
    """A CSV file with a header line as {column: numpy array}: TEXT_COLUMNS as strings, every other
    column as float. Raises ValueError on a field that is not a number."""
    import numpy as np

    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    absent = [c for c in text_columns if c not in header]
    if absent:
        raise Missing("%s has no column %s" % (rel, ", ".join(absent)))
    numeric = [k for k, name in enumerate(header) if name not in text_columns]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")   # a header-only file is an empty table, not a warning
        data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=numeric, dtype=float, ndmin=2,
                          encoding="utf-8").reshape(-1, len(numeric))
        table = {header[k]: data[:, j] for j, k in enumerate(numeric)}
        for c in text_columns:
            table[c] = np.loadtxt(path, delimiter=",", skiprows=1, usecols=[header.index(c)], dtype=str,
                                  ndmin=1, encoding="utf-8").reshape(-1)
    return table


def require(table, columns, rel):
    absent = [c for c in columns if c not in table]
    if absent:
        raise Missing("%s has no column %s" % (rel, ", ".join(absent)))


BODY_COLUMNS = ["t", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz", "tx", "ty", "tz"]


class Trajectory:
    """One kept trajectory of data/index.json, its CSVs read lazily."""

    def __init__(self, root, entry):
        self.root = root
        self.entry = entry
        self.test = entry.get("test", "")
        self.case = entry.get("case", "")
        self.model = entry.get("model", "")
        self.label = code_label(entry.get("code", ""), entry.get("variant", "") or "")
        self.moving_body = entry.get("moving_body")
        self._bodies = None
        self._contacts = None

    def _path(self, key):
        rel = self.entry.get(key)
        if not rel:
            raise Missing("data/index.json names no %s file for %s %s %s %s"
                          % (key, self.test, self.model, self.label, self.case))
        path = os.path.join(self.root, rel)
        if not os.path.isfile(path):
            raise Missing("%s does not exist" % rel)
        return path

    def bodies(self):
        """{body name: {column: numpy array over its frames}}, bodies in file order."""
        if self._bodies is None:
            rel = self.entry.get("bodies")
            table = read_table(self._path("bodies"), rel, ["body"])
            require(table, BODY_COLUMNS, rel)
            names = table.pop("body")
            order = list(dict.fromkeys(names.tolist()))
            self._bodies = {name: {k: v[names == name] for k, v in table.items()} for name in order}
        return self._bodies

    def contacts(self):
        """{column: numpy array over the contact rows} of the contacts CSV."""
        if self._contacts is None:
            rel = self.entry.get("contacts")
            self._contacts = read_table(self._path("contacts"), rel, ["body_i", "body_j"])
        return self._contacts

    def release(self):
        self._bodies = self._contacts = None

    def moving(self):
        bodies = self.bodies()
        name = self.moving_body
        if name not in bodies:
            raise Missing("moving body %r is not in %s" % (name, self.entry.get("bodies")))
        return bodies[name]

    def frame_times(self):
        return self.moving()["t"]

    def per_frame(self, columns):
        """For each frame of the moving body, the sum over the contact points that involve it of each
        given array over the contact rows (frames x len(columns); NaN where it has no contact)."""
        import numpy as np

        times = self.frame_times()
        contacts = self.contacts()
        involved = (contacts["body_i"] == self.moving_body) | (contacts["body_j"] == self.moving_body)
        t = contacts["t"][involved]
        frame = np.searchsorted(times, t)
        frame_ok = frame < len(times)
        frame_ok[frame_ok] = times[frame[frame_ok]] == t[frame_ok]   # contact rows of kept frames only
        values = np.stack([c[involved] for c in columns], axis=1)[frame_ok]
        sums = np.zeros((len(times), len(columns)))
        np.add.at(sums, frame[frame_ok], values)
        sums[~np.isin(np.arange(len(times)), frame[frame_ok])] = np.nan
        return sums


# ---------------------------------------------------------------------------------------------------
# Drawing helpers


class Styles:
    """One colour per code label and one marker/linestyle per model, the same in every picture."""

    def __init__(self, labels, models):
        import matplotlib

        palette = list(matplotlib.colormaps["tab10"].colors) + list(matplotlib.colormaps["Dark2"].colors) \
            + list(matplotlib.colormaps["tab20b"].colors)
        self.colours = {label: palette[k % len(palette)] for k, label in enumerate(labels)}
        ordered = [m for m in KNOWN_MODELS if m in models] + [m for m in models if m not in KNOWN_MODELS]
        self.models = {m: MODEL_STYLES[k % len(MODEL_STYLES)] for k, m in enumerate(ordered)}

    def colour(self, label):
        if label not in self.colours:
            self.colours[label] = "0.3"
        return self.colours[label]

    def marker(self, model):
        return self.models.get(model, ("*", "-"))[0]

    def linestyle(self, model):
        return self.models.get(model, ("*", "-"))[1]


def figure(plt, rows, cols, width, height, **kwargs):
    fig, axes = plt.subplots(rows, cols, figsize=(width, height), squeeze=False, **kwargs)
    return fig, axes


def code_model_legend(fig, ax, styles, labels, models):
    """One small legend outside the axes: colours = codes, then markers/linestyles = models."""
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=styles.colour(l), lw=2) for l in labels]
    names = list(labels)
    if models:
        handles.append(Line2D([], [], linestyle="none"))
        names.append("model:")
        handles += [Line2D([], [], color="0.35", marker=styles.marker(m), linestyle=styles.linestyle(m),
                           markersize=5) for m in models]
        names += list(models)
    ax.legend(handles, names, title="code:", fontsize=7, title_fontsize=7, loc="upper left",
              bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, frameon=False, alignment="left")


def layout(fig):
    """tight_layout: legends drawn with ax.legend outside the axes are inside its box."""
    fig.tight_layout()


def save(plt, fig, root, name):
    """Saves the figure as plots/NAME.png (atomically) and returns the manifest path."""
    rel = "plots/" + safe_name(name) + ".png"
    path = os.path.join(root, rel)
    tmp = path + ".tmp"
    fig.savefig(tmp, dpi=DPI, format="png", metadata=PNG_METADATA)
    plt.close(fig)
    os.replace(tmp, path)
    return rel


def not_drawn(problems):
    """The caption's tail naming what could not be drawn ("" when everything was)."""
    return " Not drawn: " + "; ".join(problems) + "." if problems else ""


def series_kwargs(styles, label, model, n_points):
    return dict(color=styles.colour(label), linestyle=styles.linestyle(model), lw=1.2,
                marker=styles.marker(model) if n_points <= SPARSE_SERIES else None, markersize=3.5)


def fmt(x):
    return "%.6g" % x


# ---------------------------------------------------------------------------------------------------
# The rows of results.json


class RowIndex:
    def __init__(self, rows):
        self.rows = rows
        self.tests = []
        seen = set()
        for r in rows:
            if r.get("test") not in seen:
                seen.add(r.get("test"))
                self.tests.append(r.get("test"))
        self.labels = []
        seen = set()
        for r in rows:
            label = row_label(r)
            if label not in seen:
                seen.add(label)
                self.labels.append(label)
        self.models = []
        for r in rows:
            if r.get("model") not in self.models:
                self.models.append(r.get("model"))

    def of(self, test, metric=None, reference=None):
        return [r for r in self.rows if r.get("test") == test and (metric is None or r.get("metric") == metric)
                and (reference is None or r.get("reference") == reference)]


def measured(rows):
    """{(case, model, label): value} from rows with a value; the first row wins (every reference of
    one measurement carries the same value)."""
    out = {}
    for r in rows:
        v = number(r.get("value"))
        key = (r.get("case"), r.get("model"), row_label(r))
        if v is not None and key not in out:
            out[key] = v
    return out


def ordered(items, order):
    rank = {x: k for k, x in enumerate(order)}
    return sorted(items, key=lambda x: rank.get(x, len(rank)))


def text(template, **values):
    """A spec's text with {model}, {value}, ... replaced (plain replacement: no other brace is special)."""
    for key, value in values.items():
        template = template.replace("{" + key + "}", value)
    return template


# ---------------------------------------------------------------------------------------------------
# Layouts drawn from the rows alone


def value_against_expected(plt, ctx, test, spec):
    """A metric against its expected value (the input of the case), every code and model, with the
    identity line, and |value - expected| on a log axis below."""
    metric, reference, key = spec["metric"], spec["reference"], spec["label_key"]
    rows = [r for r in ctx.index.of(test, metric, reference)]
    if not rows:
        raise Missing("no %s rows with reference %s in results.json" % (metric, reference))
    # The input of a case: the expected of its rows (exact), else its label.
    input_of_case = {}
    for r in rows:
        e = number(r.get("expected"))
        if e is not None:
            input_of_case.setdefault(r.get("case"), e)
    series = {}
    for r in rows:
        value = number(r.get("value"))
        e = number(r.get("expected"))
        if e is None:
            e = input_of_case.get(r.get("case"), label_value(r.get("case"), key))
        if value is None or e is None:
            continue
        residual = number(r.get("abs_err"))
        series.setdefault((row_label(r), r.get("model")), []).append((e, value, residual))
    if not series:
        raise Missing("every %s row of %s has a null value" % (metric, test))

    fig, axes = figure(plt, 2, 1, 9.5, 7.0, sharex=True, gridspec_kw={"height_ratios": [3, 2]})
    top, bottom = axes[0][0], axes[1][0]
    top.plot(spec["identity"], spec["identity"], color="black", lw=0.8, label="_identity", zorder=0)
    any_floor = False
    labels = ordered({k[0] for k in series}, ctx.index.labels)
    models = ordered({k[1] for k in series}, ctx.styles.models)
    for label in labels:
        for model in models:
            points = sorted(series.get((label, model), []))
            if not points:
                continue
            kw = series_kwargs(ctx.styles, label, model, len(points))
            top.plot([p[0] for p in points], [p[1] for p in points], **kw)
            res = [(p[0], abs(p[2])) for p in points if p[2] is not None]
            if res:
                any_floor = any_floor or any(r == 0 for _, r in res)
                bottom.plot([p[0] for p in res], [max(r, RESIDUAL_FLOOR) for _, r in res], **kw)
    top.set_ylabel(spec["y_label"])
    top.set_title(spec["axes_title"])
    top.grid(alpha=0.3)
    bottom.set_yscale("log")
    bottom.set_xlabel(spec["x_label"])
    bottom.set_ylabel(spec["residual_label"])
    bottom.grid(alpha=0.3, which="both")
    code_model_legend(fig, top, ctx.styles, labels, models)
    layout(fig)
    rel = save(plt, fig, ctx.root, spec["file"])
    caption = spec["caption"]
    caption += ", zeros drawn at %g." % RESIDUAL_FLOOR if any_floor else "."
    return [(rel, spec["title"], caption)]


def metrics_against_metric(plt, ctx, test, spec):
    """Per model: each panel's metric against a measured metric (x), with the closed form, a vertical
    line per code (a sweep metric) and one for that sweep metric's closed form."""
    index = ctx.index
    x = spec["x"]
    panels = [p["metric"] for p in spec["panels"]]
    lines, reference = spec["code_lines"], spec["reference_line"]
    metric_rows = {m: index.of(test, m) for m in panels + [x["metric"]]}
    if not any(metric_rows[m] for m in panels):
        raise Missing("no %s rows in results.json" % " or ".join(panels))
    x_of = measured(metric_rows[x["metric"]])
    at_code = {}        # (model, label) -> the code's value of the line metric
    for r in index.of(test, lines["metric"]):
        v = number(r.get("value"))
        if v is not None:
            at_code.setdefault((r.get("model"), row_label(r)), v)
    at_reference = {}   # model -> the reference's expected of the reference-line metric
    for r in index.of(test, reference["metric"]):
        e = number(r.get("expected"))
        if e is not None and r.get("reference") == reference["reference"]:
            at_reference.setdefault(r.get("model"), e)

    def abscissa(case, model, label):
        value = x_of.get((case, model, label))
        return value if value is not None else label_value(case, x["label_key"])

    models = ordered({r.get("model") for m in panels for r in metric_rows[m]}, ctx.styles.models)
    outputs = []
    for model in models:
        try:
            outputs.append(metrics_figure(plt, ctx, spec, model, metric_rows, abscissa, at_code, at_reference))
        except Missing as e:
            ctx.missing(test, "model %s: %s" % (model, e))
        except Exception as e:  # one model's picture must not stop the others
            ctx.crashed(test, "model %s" % model, e)
    if not outputs:
        raise Missing("no %s picture could be drawn" % test)
    return outputs


def metrics_figure(plt, ctx, spec, model, metric_rows, abscissa, at_code, at_reference):
    panels = spec["panels"]
    closed_form, lines, reference = spec["closed_form"], spec["code_lines"], spec["reference_line"]
    fig, axes = figure(plt, 1, len(panels), 11.0, 4.6)
    labels_drawn = []
    for ax, panel in zip(axes[0], panels):
        rows = [r for r in metric_rows[panel["metric"]] if r.get("model") == model]
        values = measured(rows)
        series = {}
        for (case, _, label), v in values.items():
            at = abscissa(case, model, label)
            if at is not None:
                series.setdefault(label, []).append((at, v))
        for label in ordered(series, ctx.index.labels):
            points = sorted(series[label])
            ax.plot([p[0] for p in points], [p[1] for p in points],
                    **series_kwargs(ctx.styles, label, model, len(points)))
            if label not in labels_drawn:
                labels_drawn.append(label)
        closed = {}
        for r in rows:
            e = number(r.get("expected"))
            if r.get("reference") == closed_form["reference"] and e is not None:
                at = abscissa(r.get("case"), model, row_label(r))
                if at is not None:
                    closed.setdefault(at, e)
        if closed:
            points = sorted(closed.items())
            ax.plot([p[0] for p in points], [p[1] for p in points], color="black", lw=0.9, zorder=5,
                    label="closed form")
        for label in labels_drawn:
            if (model, label) in at_code:
                ax.axvline(at_code[(model, label)], color=ctx.styles.colour(label), lw=0.8, linestyle=":")
        if model in at_reference:
            ax.axvline(at_reference[model], color="black", lw=1.0, linestyle="--")
        ax.set_xlabel(spec["x"]["label"])
        ax.set_ylabel(panel["label"])
        ax.grid(alpha=0.3)
    if not labels_drawn:
        plt.close(fig)
        raise Missing("no %s value for this model" % " or ".join(p["metric"] for p in panels))
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=ctx.styles.colour(l), lw=2) for l in labels_drawn]
    names = list(labels_drawn)
    handles.append(Line2D([], [], color="black", lw=0.9))
    names.append(closed_form["legend"])
    handles.append(Line2D([], [], color="0.3", lw=0.8, linestyle=":"))
    names.append(lines["legend"])
    if model in at_reference:
        handles.append(Line2D([], [], color="black", lw=1.0, linestyle="--"))
        names.append(text(reference["legend"], value=fmt(at_reference[model])))
    axes[0][-1].legend(handles, names, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0),
                       borderaxespad=0.0, frameon=False)
    fig.suptitle(text(spec["suptitle"], model=model), fontsize=11)
    layout(fig)
    rel = save(plt, fig, ctx.root, text(spec["file"], model=model))
    caption = text(spec["caption"], model=model)
    caption += text(reference["caption"], value=fmt(at_reference[model])) if model in at_reference else "."
    return rel, text(spec["title"], model=model), caption


# ---------------------------------------------------------------------------------------------------
# Layouts drawn from the kept trajectories


def vectors(table, prefix_or_columns):
    """Columns x, y, z (or the three named) of a table as one frames x 3 array."""
    import numpy as np

    return np.stack([table[c] for c in prefix_or_columns], axis=1)


def series_label(traj, several_cases):
    return traj.label + (" / " + traj.case if several_cases else "")


def moving_body(plt, ctx, test, spec):
    """Per model: one panel per series of the moving body against time, every code overlaid."""
    trajectories = ctx.trajectories_of(test)
    outputs = []
    for model in ordered({t.model for t in trajectories}, ctx.styles.models):
        try:
            outputs.append(moving_body_figure(plt, ctx, spec, model, [t for t in trajectories if t.model == model]))
        except Missing as e:
            ctx.missing(test, "model %s: %s" % (model, e))
        except Exception as e:
            ctx.crashed(test, "model %s" % model, e)
    if not outputs:
        raise Missing("no %s picture could be drawn" % test)
    return outputs


def launch_series(panel, position, velocity, launch):
    """The distance or velocity along the launch direction (None: as norms)."""
    import numpy as np

    if panel["series"] == "launch_distance":
        return (position - position[0]) @ launch if launch is not None else np.linalg.norm(position - position[0], axis=1)
    return velocity @ launch if launch is not None else np.linalg.norm(velocity, axis=1)


def moving_body_figure(plt, ctx, spec, model, trajectories):
    panels = spec["panels"]
    several_cases = len({t.case for t in trajectories}) > 1
    rows = (len(panels) + 1) // 2
    fig, axes = figure(plt, rows, 2, 11.0, 3.4 * rows, sharex=True)
    flat = [ax for row in axes for ax in row]
    import numpy as np

    drawn, problems, usable = [], [], []
    for traj in trajectories:
        try:
            body = traj.moving()
        except Missing as e:
            problems.append("%s: %s" % (traj.label, e))
            continue
        if len(body["t"]) == 0:
            problems.append("%s: no frames" % traj.label)
            continue
        usable.append((traj, body))
    # Along the launch direction (the initial velocity) when every body has one, else norms.
    along = bool(usable) and all(np.linalg.norm(vectors(b, ("vx", "vy", "vz"))[0]) > 0 for _, b in usable)
    for k, (traj, body) in enumerate(usable):
        t = body["t"]
        position = vectors(body, ("x", "y", "z"))
        velocity = vectors(body, ("vx", "vy", "vz"))
        launch = velocity[0] / np.linalg.norm(velocity[0]) if along else None
        style = dict(color=ctx.styles.colour(traj.label), lw=1.3,
                     linestyle=["-", "--", "-.", ":"][k % 4] if several_cases else "-")
        name = series_label(traj, several_cases)
        for n, (ax, panel) in enumerate(zip(flat, panels)):
            kw = dict(style, label=name) if n == 0 else style
            if panel["series"] in ("launch_distance", "launch_velocity"):
                ax.plot(t, launch_series(panel, position, velocity, launch), **kw)
                continue
            try:
                if panel["series"] == "body_norm":
                    values = vectors(body, panel["columns"])
                else:   # contact_norm: summed over the moving body's contact points per frame
                    contacts = traj.contacts()
                    require(contacts, ["t"] + panel["columns"], traj.entry.get("contacts"))
                    values = traj.per_frame([contacts[c] for c in panel["columns"]])
                ax.plot(t, np.linalg.norm(values, axis=1), **kw)
            except Missing as e:
                problems.append("%s %s: %s" % (traj.label, panel.get("name", panel["label"]), e))
        drawn.append(name)
    if not drawn:
        plt.close(fig)
        raise Missing("; ".join(problems) or "no trajectory")
    for ax, panel in zip(flat, panels):
        ax.set_ylabel(panel["label"] if along or "norm_label" not in panel else panel["norm_label"])
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    flat[spec["legend_panel"]].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0,
                                      frameon=False, handles=flat[0].get_lines(), labels=drawn)
    fig.suptitle(text(spec["suptitle"], model=model), fontsize=11)
    layout(fig)
    rel = save(plt, fig, ctx.root, text(spec["file"], model=model))
    caption = text(spec["caption"], model=model, along=spec["launch"]["along" if along else "norms"])
    caption += not_drawn(problems)
    return rel, text(spec["title"], model=model), caption


def contact_values(contacts, panel):
    """One panel's value per contact row: a column, or the dot product of two column triples."""
    if "column" in panel:
        return contacts[panel["column"]]
    a, b = panel["dot"]
    return sum(contacts[p] * contacts[q] for p, q in zip(a, b))


def contact_columns(panel):
    return [panel["column"]] if "column" in panel else panel["dot"][0] + panel["dot"][1]


def contact_series(plt, ctx, test, spec):
    """Per model (a row of panels): per-frame contact quantities of the moving body against time, one
    line per case (colour) and code (line style)."""
    trajectories = ctx.trajectories_of(test)
    panels = spec["panels"]
    models = ordered({t.model for t in trajectories}, ctx.styles.models)
    cases = ordered({t.case for t in trajectories}, [t.case for t in trajectories])
    labels = ordered({t.label for t in trajectories}, ctx.index.labels + [t.label for t in trajectories])
    import matplotlib

    import numpy as np

    case_colours = {c: matplotlib.colormaps["tab10"].colors[k % 10] for k, c in enumerate(cases)}
    code_styles = {l: ["-", "--", ":", "-."][k % 4] for k, l in enumerate(labels)}
    fig, axes = figure(plt, len(models), len(panels), 11.0, 1.0 + 2.6 * len(models), sharex=True)
    columns = [c for panel in panels for c in contact_columns(panel)]
    problems, drawn_any = [], False
    for row, model in enumerate(models):
        for traj in [t for t in trajectories if t.model == model]:
            try:
                times = traj.frame_times()
                contacts = traj.contacts()
                require(contacts, ["t"] + columns, traj.entry.get("contacts"))
                series = traj.per_frame([contact_values(contacts, p) for p in panels]).T
            except Missing as e:
                problems.append("%s %s %s: %s" % (model, traj.label, traj.case, e))
                continue
            points = int(np.count_nonzero(~np.isnan(series[0])))
            style = dict(color=case_colours[traj.case], linestyle=code_styles[traj.label], lw=1.3,
                         marker="." if points <= SPARSE_SERIES else None, markersize=3)
            for ax, values in zip(axes[row], series):
                ax.plot(times, values, **style)
            drawn_any = True
        for ax, panel in zip(axes[row], panels):
            ax.set_ylabel(text(panel["label"], model=model))
        for ax in axes[row]:
            ax.grid(alpha=0.3)
            ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
    if not drawn_any:
        plt.close(fig)
        raise Missing("; ".join(problems) or "no %s trajectory" % test)
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    from matplotlib.lines import Line2D

    handles = [Line2D([], [], color=case_colours[c], lw=2) for c in cases]
    handles += [Line2D([], [], color="0.3", linestyle=code_styles[l]) for l in labels]
    axes[0][-1].legend(handles, cases + labels, fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0),
                       borderaxespad=0.0, frameon=False, title=spec["legend_title"], title_fontsize=7)
    fig.suptitle(spec["suptitle"], fontsize=11)
    layout(fig)
    rel = save(plt, fig, ctx.root, spec["file"])
    return [(rel, spec["title"], spec["caption"] + not_drawn(problems))]


def spheres_of(traj):
    """The bodies that move at some kept frame (a plate never does), in file order."""
    import numpy as np

    out = []
    for name, b in traj.bodies().items():
        velocity = vectors(b, ("vx", "vy", "vz"))
        position = vectors(b, ("x", "y", "z"))
        if len(position) and (np.any(np.nan_to_num(velocity) != 0) or np.any(position[0] != position[-1])):
            out.append(name)
    return out


def moving_bodies(ctx, trajectories):
    """(trajectory, its moving bodies, its bodies) for each that has some, the code labels and models in
    their first order, and the problems of the others."""
    problems, labels, models, drawn = [], [], [], []
    for traj in trajectories:
        try:
            bodies = traj.bodies()
            moving = spheres_of(traj)
        except Missing as e:
            problems.append("%s %s: %s" % (traj.model, traj.label, e))
            continue
        if not moving:
            problems.append("%s %s: no moving body" % (traj.model, traj.label))
            continue
        drawn.append((traj, moving, bodies))
        if traj.label not in labels:
            labels.append(traj.label)
        if traj.model not in models:
            models.append(traj.model)
    return drawn, labels, models, problems


def final_and_spread(plt, ctx, test, spec):
    """Left: one column of every moving body at the last kept frame, per code and model, side by side.
    Right: the largest distance of any moving body from the axis of two columns, against time."""
    import numpy as np

    trajectories = ctx.trajectories_of(test)
    final, spread = spec["final"], spec["spread"]
    fig, axes = figure(plt, 1, 2, 11.0, 4.6)
    ax_z, ax_d = axes[0][0], axes[0][1]
    drawn, labels, models, problems = moving_bodies(ctx, trajectories)
    if not drawn:
        plt.close(fig)
        raise Missing("; ".join(problems) or "no %s trajectory" % test)
    names = []
    for _, moving, _ in drawn:
        names += [s for s in moving if s not in names]
    labels = ordered(labels, ctx.index.labels + labels)
    models = ordered(models, list(ctx.styles.models) + models)
    n_series = len(drawn)
    a, b = spread["columns"]
    for k, (traj, moving, bodies) in enumerate(sorted(drawn, key=lambda d: (labels.index(d[0].label),
                                                                            models.index(d[0].model)))):
        offset = (k - (n_series - 1) / 2) * (0.6 / max(n_series, 1))   # side by side around each body
        xs = [names.index(s) + offset for s in moving]
        zs = [bodies[s][final["column"]][-1] for s in moving]
        colour = ctx.styles.colour(traj.label)
        ax_z.plot(xs, zs, linestyle="none", marker=ctx.styles.marker(traj.model), color=colour, markersize=5)
        times = bodies[moving[0]]["t"]
        frames = min(len(bodies[s]["t"]) for s in moving)
        distance = np.max([np.hypot(bodies[s][a][:frames], bodies[s][b][:frames]) for s in moving], axis=0)
        times = times[:frames]
        ax_d.plot(times, distance, color=colour, linestyle=ctx.styles.linestyle(traj.model), lw=1.3)
    ax_z.set_xticks(range(len(names)))
    ax_z.set_xticklabels(names)
    ax_z.set_ylabel(final["label"])
    ax_z.set_title(final["title"], fontsize=9)
    ax_d.set_xlabel("t (s)")
    ax_d.set_ylabel(spread["label"])
    ax_d.set_title(spread["title"], fontsize=9)
    ax_d.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
    for ax in (ax_z, ax_d):
        ax.grid(alpha=0.3)
    code_model_legend(fig, ax_d, ctx.styles, labels, models)
    fig.suptitle(spec["suptitle"], fontsize=11)
    layout(fig)
    rel = save(plt, fig, ctx.root, spec["file"])
    return [(rel, spec["title"], spec["caption"] + not_drawn(problems))]


def speeds_and_side_view(plt, ctx, test, spec):
    """Left: the moving bodies' largest and mean speed against time, a metric's time marked per code.
    Right: a side view of the bodies' centres at the last kept frame."""
    import numpy as np

    trajectories = ctx.trajectories_of(test)
    marked = measured(ctx.index.of(test, spec["time_metric"]))
    speeds, side = spec["speeds"], spec["side_view"]
    fig, axes = figure(plt, 1, 2, 11.0, 4.6)
    ax_v, ax_bed = axes[0][0], axes[0][1]
    drawn, labels, models, problems = moving_bodies(ctx, trajectories)
    across, up = side["columns"]
    for traj, beads, bodies in drawn:
        frames = min(len(bodies[b]["t"]) for b in beads)
        times = bodies[beads[0]]["t"][:frames]
        speed = np.array([np.linalg.norm(vectors(bodies[b], ("vx", "vy", "vz"))[:frames], axis=1) for b in beads])
        colour = ctx.styles.colour(traj.label)
        style = ctx.styles.linestyle(traj.model)
        ax_v.semilogy(times, np.maximum(speed.max(axis=0), 1e-12), color=colour, linestyle=style, lw=1.3)
        ax_v.semilogy(times, np.maximum(speed.mean(axis=0), 1e-12), color=colour, linestyle=style, lw=0.8,
                      alpha=0.6)
        at = marked.get((traj.case, traj.model, traj.label))
        if at is not None:
            ax_v.axvline(at, color=colour, lw=0.8, linestyle=":")
        last = np.array([[bodies[b][across][frames - 1], bodies[b][up][frames - 1]] for b in beads])
        ax_bed.plot(last[:, 0], last[:, 1], linestyle="none", marker=ctx.styles.marker(traj.model), color=colour,
                    markersize=4, alpha=0.7)
    if not labels:
        plt.close(fig)
        raise Missing("; ".join(problems) or "no %s trajectory" % test)
    ax_v.set_xlabel(speeds["x_label"])
    ax_v.set_ylabel(speeds["label"])
    ax_v.set_title(speeds["title"], fontsize=9)
    ax_bed.set_xlabel(side["x_label"])
    ax_bed.set_ylabel(side["label"])
    ax_bed.set_aspect("equal", adjustable="datalim")
    ax_bed.set_title(side["title"], fontsize=9)
    for ax in (ax_v, ax_bed):
        ax.grid(alpha=0.3)
    code_model_legend(fig, ax_v, ctx.styles, labels, models)
    fig.suptitle(spec["suptitle"], fontsize=11)
    layout(fig)
    rel = save(plt, fig, ctx.root, spec["file"])
    return [(rel, spec["title"], spec["caption"] + not_drawn(problems))]


# ---------------------------------------------------------------------------------------------------
# Driver

# The layouts a picture spec may name (data/plots.json, docs/report-data.md).
LAYOUTS = {
    "value_against_expected": value_against_expected,
    "metrics_against_metric": metrics_against_metric,
    "moving_body": moving_body,
    "contact_series": contact_series,
    "final_and_spread": final_and_spread,
    "speeds_and_side_view": speeds_and_side_view,
}


class Context:
    def __init__(self, root, rows, trajectories, no_data_reason):
        self.root = root
        self.index = RowIndex(rows)
        self.trajectories = trajectories
        self.no_data_reason = no_data_reason
        labels = list(self.index.labels) + [t.label for t in trajectories if t.label not in self.index.labels]
        models = list(self.index.models) + [t.model for t in trajectories if t.model not in self.index.models]
        self.styles = Styles(labels, models)
        self.manifest = {"plots": [], "missing": [], "error": ""}

    def trajectories_of(self, test):
        found = [t for t in self.trajectories if t.test == test]
        if not found:
            raise Missing(self.no_data_reason or "no trajectory kept for this test in data/index.json")
        return found

    def missing(self, test, reason):
        self.manifest["missing"].append({"test": test, "reason": reason})

    def crashed(self, test, what, error):
        last = traceback.format_exception_only(type(error), error)[-1].strip()
        self.missing(test, "%s: plot.py failed: %s" % (what, last))
        traceback.print_exc(file=sys.stderr)


def load_trajectories(root):
    """The kept trajectories, or ([], reason) when there are none."""
    path = os.path.join(root, "data", "index.json")
    if not os.path.isfile(path):
        return [], "no data/index.json: only the pictures drawn from results.json"
    try:
        with open(path, encoding="utf-8") as f:
            entries = json.load(f).get("trajectories", [])
    except (OSError, ValueError, AttributeError) as e:
        return [], "data/index.json unreadable: %s" % e
    return [Trajectory(root, e) for e in entries if isinstance(e, dict)], ""


def load_specs(root):
    """{test: [picture spec, ...]} of data/plots.json, or ({}, reason) when there is none."""
    path = os.path.join(root, "data", "plots.json")
    if not os.path.isfile(path):
        return {}, "no data/plots.json: the report's data declares no picture"
    try:
        with open(path, encoding="utf-8") as f:
            entries = json.load(f).get("tests", [])
        return {e["test"]: e.get("pictures", []) for e in entries}, ""
    except (OSError, ValueError, AttributeError, KeyError, TypeError) as e:
        return {}, "data/plots.json unreadable: %s" % e


def write_manifest(plots_dir, manifest):
    path = os.path.join(plots_dir, "manifest.json")
    with open(path + ".tmp", "w", encoding="utf-8") as f:
        json.dump(manifest, f, indent=1, ensure_ascii=False)
        f.write("\n")
    os.replace(path + ".tmp", path)


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        sys.stderr.write("usage: plot.py DIR   (reads DIR/results.json, DIR/data/; writes DIR/plots/)\n")
        return EXIT_BAD_INVOCATION
    root = argv[1]
    if not os.path.isdir(root):
        sys.stderr.write("plot.py: %s is not a folder\n" % root)
        return EXIT_BAD_INVOCATION
    plots_dir = os.path.join(root, "plots")
    os.makedirs(plots_dir, exist_ok=True)
    for name in os.listdir(plots_dir):   # no stale picture survives a run
        if name.endswith(".png") or name.endswith(".png.tmp"):
            os.remove(os.path.join(plots_dir, name))

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy  # noqa: F401  (matplotlib needs it; named so that its absence is reported clearly)
    except Exception as e:  # ImportError, or a broken installation
        reason = "matplotlib/numpy cannot be imported by %s: %s" % (sys.executable, e)
        sys.stderr.write("plot.py: %s (apt-get install python3-matplotlib python3-numpy)\n" % reason)
        write_manifest(plots_dir, {"plots": [], "missing": [], "error": reason})
        return EXIT_NO_MATPLOTLIB
    plt.rcParams.update({"font.size": 8, "axes.titlesize": 9, "svg.hashsalt": "demcheck"})

    try:
        with open(os.path.join(root, "results.json"), encoding="utf-8") as f:
            rows = json.load(f)
        if not isinstance(rows, list):
            raise ValueError("not a JSON array")
        rows = [r for r in rows if isinstance(r, dict)]
    except (OSError, ValueError) as e:
        reason = "cannot read %s: %s" % (os.path.join(root, "results.json"), e)
        sys.stderr.write("plot.py: %s\n" % reason)
        write_manifest(plots_dir, {"plots": [], "missing": [], "error": reason})
        return EXIT_BAD_INVOCATION

    trajectories, no_data_reason = load_trajectories(root)
    specs, no_specs_reason = load_specs(root)
    ctx = Context(root, rows, trajectories, no_data_reason)
    tests = list(ctx.index.tests) + [t.test for t in trajectories if t.test not in ctx.index.tests]
    seen = []
    for test in tests:
        if test in seen:
            continue
        seen.append(test)
        if not specs.get(test):
            ctx.missing(test, no_specs_reason or "data/plots.json declares no picture for this test")
            continue
        for spec in specs[test]:
            try:
                draw = LAYOUTS.get(spec.get("layout"))
                if draw is None:
                    raise Missing("plot.py has no layout %r (data/plots.json)" % spec.get("layout"))
                for rel, title, caption in draw(plt, ctx, test, spec):
                    ctx.manifest["plots"].append({"test": test, "file": rel, "title": title, "caption": caption})
            except Missing as e:
                ctx.missing(test, str(e))
            except Exception as e:  # a crash in one picture must not stop the others
                ctx.crashed(test, "the picture", e)
            finally:
                plt.close("all")
        for traj in trajectories:   # each test's data is read once and dropped after its pictures
            if traj.test == test:
                traj.release()
    write_manifest(plots_dir, ctx.manifest)
    print("plot.py: %d pictures, %d missing -> %s" % (len(ctx.manifest["plots"]), len(ctx.manifest["missing"]),
                                                     os.path.join(plots_dir, "manifest.json")))
    return EXIT_OK


if __name__ == "__main__":
    sys.exit(main(sys.argv))
