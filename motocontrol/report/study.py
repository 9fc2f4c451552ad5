"""The files of a design study: tables, metadata, figures and an HTML summary.

:func:`write_study` writes the results of
:func:`~motocontrol.study.plan.run_plan` into one folder::

    metadata.json                         the study file verbatim, the parameters, the
                                          distributions, the seed, the engine, versions
    data/monte_carlo.parquet|csv          per speed: a_w and exposure quantiles, the
                                          probabilities below each boundary, intervals
    data/monte_carlo_samples.parquet      per sample and speed: the draws, a_w, the exposure
                                          (and .csv with samples_csv=True)
    data/sensitivity.parquet|csv          every elasticity
    data/tolerance.parquet|csv            the tolerance specification (SI units)
    data/mounting.parquet|csv             a_w and exposure per mounting angle and speed
    data/robust_worst_case.parquet|csv    per metric: the worst case (sampled), bound, witness
    data/robust_population.parquet|csv    per searched bike: stability, margin, a_w
    data/robust_tuning.parquet|csv        per population: the tuning's objective, margins
    data/robust_tuned_validation.*        per validation bike: tuned and baseline figures
    data/robust_stability.parquet|csv     the box's stability margin: lower (proven or not), upper
    data/seat.parquet|csv                 the saddle cushion grid: a_w per k_seat, c_seat,
                                          road class and speed (and the sag bound)
    figures/<stem>.png|svg                exposure probability over speed, tornado charts,
                                          the tolerance chart, the mounting polar plot, the
                                          robust study's bikes and its validation
    report.md, report.html                the summary (HTML self-contained)

Only the studies the plan holds are written. Everything is built in a
temporary folder next to the destination and moved into place when
complete (nothing partial is left), and two runs of one study file give the
same files.

The per-sample table is Parquet by default: as CSV, 100 000 samples at 30
speeds are about 0.8 GB and take over a minute to write, against about 50 MB
and a second as Parquet.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
from pathlib import Path

import numpy as np

from .staging import StagedDir
from ..units import to_kmh
from .files import FIGURE_DPI, ReportFiles
from .render import to_html, to_markdown

__all__ = ["StudyReport", "write_study", "STUDY_REPORT_TITLE"]

#: Title of the HTML page.
STUDY_REPORT_TITLE = "motocontrol: design study"


@dataclasses.dataclass(frozen=True)
class StudyReport:
    """What :func:`write_study` wrote.

    Attributes
    ----------
    out_dir : pathlib.Path
        The folder.
    files : tuple of str
        Every file, relative to it, sorted.
    """

    out_dir: Path
    files: tuple


def write_study(results, out_dir, *, command: str | None = None,
                samples_csv: bool = False, out_name: str = "out_dir") -> StudyReport:
    """Write a design study's results into a new or empty folder.

    Parameters
    ----------
    results : motocontrol.study.plan.StudyResults
        From :func:`~motocontrol.study.plan.run_plan`.
    out_dir : str or os.PathLike
        The folder; it must not exist or be empty.
    command : str, optional
        The command line quoted in the report.
    samples_csv : bool
        Also write the per-sample table as CSV (large: module notes).
    out_name : str
        How errors name the folder (the command line's ``"--out"``).

    Returns
    -------
    StudyReport

    Raises
    ------
    ValueError
        If ``out_dir`` exists and is not an empty folder (nothing is written).
    """
    from ..study.plan import StudyResults

    if not isinstance(results, StudyResults):
        raise TypeError(f"results must be a StudyResults, got {type(results).__name__}")
    if command is not None and (not isinstance(command, str) or not command.strip()):
        raise TypeError(f"command must be a non-empty string or None, got {command!r}")
    stage = StagedDir(out_dir, name=out_name)
    import matplotlib
    import matplotlib.pyplot as plt

    rc = {"svg.hashsalt": "motocontrol-study", "svg.fonttype": "path", "path.simplify": True,
          "figure.dpi": FIGURE_DPI}
    with stage, matplotlib.rc_context(rc):
        w = ReportFiles(stage.path)
        blocks = _write_studies(w, results, samples_csv, plt)
        meta = _metadata(results)
        files = sorted(w.files + ["metadata.json", "report.md", "report.html"])
        meta["files"] = files
        w.text("metadata.json", json.dumps(meta, indent=2, sort_keys=True) + "\n")
        head = _head_blocks(results, files, command)
        markdown = to_markdown(head + blocks)
        w.text("report.md", markdown)
        w.text("report.html", to_html(markdown, w.png, STUDY_REPORT_TITLE))
    return StudyReport(stage.out, tuple(sorted(w.files)))


def _figure(w: ReportFiles, plot, stem: str, plt) -> None:
    fig = plot.figure
    try:
        w.figure(fig, stem)
    finally:
        plt.close(fig)


def _contact_text(m) -> str:
    """The Monte Carlo's tire contact in words: where the linear model holds."""
    if m.contact is None:
        return "Tire contact was not checked."
    lost = 1.0 - m.contact.mean(axis=0)
    if not lost.any():
        return ("Tire contact: in every sample at every speed both tires are guaranteed to "
                "stay on the road (the sum of each tire force's line magnitudes stays below "
                "its static load), so every result lies within the linear model's validity.")
    j = int(np.argmax(lost))
    return (f"**Tire contact is not guaranteed** in up to {100 * lost[j]:.2f} % of the samples "
            f"(at {to_kmh(float(m.speeds[j])):g} km/h): their dynamic tire force can exceed "
            f"the static load, where a tire leaves the road and the linear model, which "
            f"assumes contact, no longer describes the motion. Those samples are flagged "
            f"(`contact_valid` in the per-sample table, `share_contact_not_guaranteed` in "
            f"the summary).")


def _write_studies(w: ReportFiles, r, samples_csv: bool, plt) -> list:
    blocks = []
    plan = r.plan
    if r.monte_carlo is not None:
        blocks += _monte_carlo_blocks(w, r.monte_carlo, plan, samples_csv, plt)
    if r.sensitivity is not None:
        blocks += _sensitivity_blocks(w, r.sensitivity, plan, plt)
    if r.tolerance is not None:
        t = r.tolerance
        w.frame("tolerance", t.to_pandas())
        _figure(w, t.plot(), "tolerance", plt)
        head, _, *rows = t.signable().split("\n")
        table = [[c.strip() for c in row.strip("|").split("|")] for row in rows[2:]]
        blocks += [("h", 2, "Tolerance specification"),
                   ("p", head + " \"alone\": that nonuniformity only; \"together\": every one "
                         f"of the table at once, each at {100 * t.fraction:.1f} % of its alone "
                         "limit, in the worst mounting (the column to sign)."),
                   ("table", ["wheel", "nonuniformity", "alone", "together, any mounting",
                              "limited by"], table),
                   ("fig", "tolerance", "Each limit as a share of its physical bound")]
    if r.mounting is not None:
        mt = r.mounting
        w.frame("mounting", _mounting_frame(mt))
        _figure(w, mt.plot(), "mounting", plt)
        blocks += [("h", 2, "Match mounting"), ("pre", mt.summary()),
                   ("fig", "mounting", "The worst case over the speeds against the mounting "
                                       "angle from the run-out high spot to the heavy spot")]
    if r.robust is not None:
        blocks += _robust_blocks(w, r, plt)
    if r.seat is not None:
        blocks += _seat_blocks(w, r.seat, plt)
    return blocks


def _monte_carlo_blocks(w: ReportFiles, m, plan, samples_csv: bool, plt) -> list:
    """The Monte Carlo section: its tables, its figure and what they say."""
    summary = m.summary()
    w.frame("monte_carlo", summary)
    w.frame("monte_carlo_samples", m.to_pandas(), csv=samples_csv)
    _figure(w, m.plot(), "monte_carlo", plt)
    kw = plan.studies["monte_carlo"]
    spread = [[name, _dist_text(d)] for name, d in kw["parameters"].items()]
    for k, x in enumerate(kw["nonuniformities"]):
        unit = "kg" if x.kind == "imbalance" else "m"
        spread.append([f"{x.kind} {x.wheel} (amplitude_{k}) [{unit}]",
                       _dist_text(x.amplitude)])
        spread.append([f"{x.kind} {x.wheel} (angle_{k}) [rad]", _dist_text(x.angle)])
    worst = int(np.argmax(m.probability_below[0]))
    T = m.boundaries_h[0]
    who = ("each with its own parameters and nonuniformities" if kw["parameters"] else
           "the base motorcycle, each with its own nonuniformities")
    return [
        ("h", 2, "Monte Carlo over the production spread"),
        ("p", f"{len(m.a_w)} motorcycles ({m.method} draws, seed {m.seed}), {who}, at "
              f"{len(m.speeds)} speeds; ISO "
              f"2631:1978 {m.kind.replace('_', ' ')} and ISO 2631-1 a_w ({m.weighting}). "
              f"The largest share below {T:g} h is {100 * m.probability_below[0, worst]:.2f} "
              f"% at {to_kmh(float(m.speeds[worst])):g} km/h ({100 * m.ci_low[0, worst]:.2f}"
              f"-{100 * m.ci_high[0, worst]:.2f} % at {100 * m.confidence:g} % confidence, "
              f"Clopper-Pearson). Every sample at every speed: "
              f"`data/monte_carlo_samples.parquet` (the k-th nonuniformity's draws are "
              f"amplitude_k and angle_k)."),
        ("p", "Reading the numbers: the allowed exposure is the standard's, clipped to 1 "
              "min ... 24 h (relation \">=\": at least 24 h, \"<\": under 1 min), so its "
              "upper quantiles often read 24 h. ISO 2631:1978 compares each one-third-"
              "octave band with the boundary at the band's nominal centre frequency: as "
              "a line crosses a band edge with speed, the boundary it meets steps, and "
              "the probabilities step with it while a_w changes smoothly."),
        ("p", _contact_text(m)),
        ("table", ["quantity", "distribution"], spread),
        ("fig", "monte_carlo", f"Probability of falling below each boundary against speed, "
                               f"with its {100 * m.confidence:g} % interval; a_w quantiles"),
        ("table", ["speed [km/h]", "a_w median [m/s^2]", "a_w 95 % [m/s^2]"]
         + [f"P(below {t:g} h)" for t in m.boundaries_h],
         [[f"{v:g}", f"{a:.4g}", f"{b:.4g}"]
          + [f"{100 * p:.2f} % ({100 * lo:.2f}-{100 * hi:.2f})" for p, lo, hi in
             zip(m.probability_below[:, j], m.ci_low[:, j], m.ci_high[:, j])]
          for j, (v, a, b) in enumerate(zip(summary["speed_kmh"], summary["a_w_p50"],
                                            summary["a_w_p95"]))]),
    ]


def _sensitivity_blocks(w: ReportFiles, s, plan, plt) -> list:
    """The Sensitivities section: the elasticities, the tornado charts and their tables."""
    w.frame("sensitivity", s.to_pandas())
    _figure(w, s.tornado("f1"), "sensitivity", plt)
    ex = plan.studies["sensitivity"]["excitations"]
    under = ("under " + ", ".join(_excitation_text(e) for e in ex)) if ex else \
        "(no nonuniformity given: the modes only)"
    blocks = [("h", 2, "Sensitivities"),
               ("p", "Elasticities (p/y) dy/dp of the natural frequencies (exact eigenvalue "
                     "derivatives; the largest difference from central differences is "
                     f"{float(np.max(np.abs(s.modal - s.fd_modal))):.1e}) and of the comfort "
                     f"measures {under} (central differences); every one in "
                     "`data/sensitivity.csv`. Exposure elasticities are missing where the "
                     "exposure is clipped (24 h, 1 min) or its limiting band changes within "
                     "the step."),
               ("fig", "sensitivity", "Elasticities of the first natural frequency f1")]
    measures = ["f1"]
    if s.speeds.size:
        j = int(np.argmax(s.a_w))
        measure = f"a_w@{to_kmh(float(s.speeds[j])):g}"
        _figure(w, s.tornado(measure), "sensitivity_a_w", plt)
        import pandas as pd

        w.frame("sensitivity_a_w", pd.DataFrame(s.ranking(measure),
                                                columns=["parameter", "elasticity"]))
        blocks.append(("fig", "sensitivity_a_w",
                       f"Elasticities of a_w at {to_kmh(float(s.speeds[j])):g} km/h, the "
                       f"speed of the largest a_w ({s.a_w[j]:.4g} m/s^2)"))
        measures.append(measure)
    for meas in measures:
        blocks.append(("table", ["parameter", f"elasticity of {meas}"],
                       [[p, f"{e:+.4f}"] for p, e in s.ranking(meas)[:8]]))
    return blocks


def _seat_blocks(w: ReportFiles, sa, plt) -> list:
    """The saddle cushion as an absorber: the grid, the searched optimum, the figure."""
    w.frame("seat", sa.to_pandas())
    _figure(w, sa.plot(), "seat", plt)
    rows = [[what, f"{c.k_seat / 1e3:.4g}", f"{c.c_seat:.4g}", f"{1e3 * c.sag:.3g}",
             f"{c.objective:.4g}"] for what, c in (("sampled/searched optimum", sa.optimum),
                                                 ("shipped cushion", sa.baseline))]
    ex = ", ".join(_excitation_text(e) for e in sa.nonuniformities) or "none"
    return [("h", 2, "The saddle cushion as an absorber"),
            ("p", f"The biodynamic rider (Boileau and Rakheja 1998) on the cushion; the "
                  f"{sa.aggregate} {sa.weighting}-weighted a_w of {sa.point} over ISO 8608 "
                  f"class {'/'.join(sa.road_classes)} roads at "
                  f"{', '.join(f'{v:g}' for v in to_kmh(sa.speeds))} km/h, the periodic "
                  f"nonuniformities ({ex}) added as independent (their mean squares add). "
                  f"Static sag at most {1e3 * sa.max_sag:.3g} mm. A {len(sa.k_grid)} x "
                  f"{len(sa.c_grid)} grid refined by a bounded Nelder-Mead search: a sampled "
                  f"and searched optimum, not a proof. {100 * sa.improvement:.3g} % lower "
                  f"than the shipped cushion."),
            ("table", ["cushion", "k_seat [kN/m]", "c_seat [N s/m]", "sag [mm]",
                       "a_w [m/s^2]"], rows),
            ("fig", "seat", "The objective over the cushion's stiffness and damping")]


def _robust_blocks(w: ReportFiles, r, plt) -> list:
    """The robust study: its tables, figures and words (the worst cases sampled)."""
    from ..study.batch import ModelBatch, close_loops
    from ..study.population import bike_by_bike

    rb, plan = r.robust, r.plan
    figs = rb.population
    w.frame("robust_worst_case", _worst_case_frame(rb, plan))
    w.frame("robust_population", figs.to_pandas())
    road = rb.road
    kmh = ", ".join(f"{to_kmh(u):g}" for u in road.speeds)
    k = len(plan.uncertainty.names)
    blocks = [
        ("h", 2, "Robust study: one controller over the uncertain bikes"),
        ("p", f"The controller of `[controller]` ({rb.controller}) closed around every bike of "
              f"the `[uncertainty]` box ({k} parameter{'s' if k > 1 else ''}, below): "
              f"{_search_text(rb, plan)}. a_w is "
              f"ISO 2631-1 ({road.weighting}) at {road.point} on an ISO 8608 class "
              f"{road.road_class} road at {kmh} km/h, the largest over those speeds; the disk "
              f"margin is balanced, at the plant input."),
        ("p", "Worst cases are sampled (the worst bike found): each witness is a real bike of "
              "the box that re-evaluates to its value through the single-bike route, so the "
              "true worst case is at least as bad. " + _bounds_text(rb) + " Each witness's "
              "parameters: `data/robust_worst_case.csv`; every searched bike's figures: "
              "`data/robust_population.csv`."),
        ("table", ["metric", "worst (sampled)", "bound (whole box)", "nominal",
                   "bikes evaluated", "witness"],
         [_worst_case_row(m, wc, plan) for m, wc in rb.worst_cases.items()]),
    ]
    blocks += [("p", _unstable_text(m, wc)) for m, wc in rb.worst_cases.items() if wc.unstable]
    blocks.append(("table", ["parameter", "unit", "nominal", "box low", "box high", "as given"],
                   _uncertainty_rows(plan)))
    single = bike_by_bike(ModelBatch(figs.params, coupling=plan.coupling),
                          rb.controller.system)
    if figs.stable.any() and single:
        blocks.append(("p", "The searched bikes' loops were closed one at a time (a discrete "
                            "controller or tread damping: the single-bike route), so there is "
                            "no population figure of their poles; their figures are in "
                            "`data/robust_population.csv`."))
    elif figs.stable.any():
        loops = close_loops(figs.params, rb.controller.system, coupling=plan.coupling)
        _figure(w, loops.plot(road.road_class, road.speeds, point=road.point,
                              weighting=road.weighting), "robust_population", plt)
        blocks.append(("fig", "robust_population",
                       f"The {len(figs)} searched bikes with {rb.controller}: closed-loop poles, "
                       f"disk margins and the a_w band over speed (sampled)"))
    else:
        blocks.append(("p", "No searched bike is stable with this controller: there are no "
                            "margins or comfort to draw."))
    if rb.stability is not None:
        blocks += _stability_blocks(w, rb.stability)
    if rb.tuned is not None:
        blocks += _tuning_blocks(w, rb, plan, plt)
    return blocks


def _stability_blocks(w: ReportFiles, s) -> list:
    """``stability = true``: the margin of the box, its two bounds and what stands behind each."""
    w.frame("robust_stability", s.to_pandas())
    lower = "none" if s.lower is None else f"{s.lower:.4g}"
    upper = "none found" if s.upper is None else f"{s.upper:.4g}"
    proof = ("proven (a mathematical bound: every bike of the box scaled by it is stable)"
             if s.guaranteed else "not proven (no certificate was found: read it as sampled)")
    above = (f"a bike at **{upper}** times the box is unstable (a witness found by search and "
             f"bisected to the boundary, sampled)" if s.upper is not None else
             f"the search found no unstable bike up to {s.beta_max:g} times the box (sampled)")
    return [
        ("h", 3, "Robust stability of the box"),
        ("p", f"The box may be scaled about the nominal bike (beta: 0 the nominal bike, 1 the "
              f"box given) by **{lower}**, {proof}; {above}. {s.method}. The bounds: "
              f"`data/robust_stability.csv`."),
        ("table", ["bound", "beta", "what stands behind it"],
         [("lower", lower, s.lower_label), ("upper", upper, s.upper_label)]),
    ]


def _search_text(rb, plan) -> str:
    from ..study.worstcase import MAX_SEARCH_CORNERS

    k = len(plan.uncertainty.names)
    corners = f", its {2 ** k} corners" if k <= MAX_SEARCH_CORNERS else ""
    return (f"the nominal{corners} and {plan.studies['robust']['samples']} scrambled Sobol "
            f"points (seed {plan.seed}), the same bikes for every metric, then bounded "
            f"quasi-Newton steps (L-BFGS-B) from the worst few, per metric")


def _worst_case_row(metric: str, wc, plan) -> list:
    from ..study.worstcase import METRIC_UNITS

    unit = "" if METRIC_UNITS[metric] == "-" else f" {METRIC_UNITS[metric]}"
    names = plan.uncertainty.names
    witness = ", ".join(f"{n} = {getattr(wc.witness, n):.5g}" for n in names)
    value = "UNSTABLE bike found" if wc.unstable else f"{wc.value:.4g}{unit}"
    if wc.bound is None:
        bound = "none" if not wc.bound_label else "none (see bound_label)"
    elif metric == "disk_margin":
        bound = f">= {wc.bound:.4g}{unit}" + ("" if wc.bound_guaranteed else
                                              " (grid value, not proven)")
    else:
        bound = f"<= {wc.bound:.4g}{unit} (at the grid frequencies)"
    return [metric, value, bound, f"{wc.nominal:.4g}{unit}", str(wc.evaluations), witness]


def _bounds_text(rb) -> str:
    """What the bounds column holds: none asked for, or which is proven how."""
    asked = {m: wc for m, wc in rb.worst_cases.items() if wc.bound_label}
    bounded = {m: wc for m, wc in asked.items() if wc.bound is not None}
    if not asked:
        return ("Nothing bounds how much worse a real bike can be: no bound was asked for "
                "(`bound = true` in `[robust]`).")
    missing = "".join(f" No bound of {m}: {wc.bound_label}." for m, wc in asked.items()
                      if wc.bound is None)
    if not bounded:
        return "Bounds were asked for (`bound = true`), but none was found." + missing
    parts = [f"{m}: " + ("proven on every frequency" if wc.bound_guaranteed else
                         "the grid's value, not proven" if m == "disk_margin" else
                         "proven at each frequency of the grid, not between grid points")
             for m, wc in bounded.items()]
    return ("The bounds hold for every bike of the box (mixed mu on the loop's parametric "
            "LFT; " + "; ".join(parts) + "); a metric without one says none." + missing)


def _unstable_text(metric: str, wc) -> str:
    figs = wc.samples
    where = (f"{int((~figs.stable).sum())} of the {len(figs)} sampled bikes, spectral abscissa "
             f"up to {float(figs.spectral_abscissa.max()):.4g} 1/s" if not figs.stable.all()
             else "by the refinement, beyond the sampled bikes")
    return (f"**The box holds a bike this controller destabilizes** (found by the {metric} "
            f"search: {where}): its a_w and disk margin are not defined, so the worst "
            f"{metric} has no value. The witness is the most unstable bike found (sampled).")


def _worst_case_frame(rb, plan):
    """One row per metric: the value, the nominal, the flags, the method, the witness."""
    import pandas as pd

    rows = []
    for metric, wc in rb.worst_cases.items():
        row = {"metric": metric, "value": wc.value, "nominal": wc.nominal,
               "unstable": wc.unstable, "guaranteed": wc.guaranteed,
               "bound": wc.bound, "bound_guaranteed": wc.bound_guaranteed,
               "bound_label": wc.bound_label or "none",
               "evaluations": wc.evaluations, "method": wc.method}
        for name, d in zip(plan.uncertainty.names, wc.witness_delta):
            row[f"witness_{name}"] = float(getattr(wc.witness, name))
            row[f"witness_delta_{name}"] = float(d)
        rows.append(row)
    df = pd.DataFrame(rows)
    for c in ("value", "bound"):
        df[c] = pd.array([np.nan if v is None else v for v in df[c]], dtype="Float64")
    return df


def _uncertainty_rows(plan) -> list:
    table = plan.uncertainty.to_pandas(plan.params)
    return [[t.name, t.unit, f"{t.nominal:.5g}", f"{t.box_low:.5g}", f"{t.box_high:.5g}",
             t.distribution or f"{t.kind} {t.low:g} ... {t.high:g}"]
            for t in table.itertuples()]


def _tuning_blocks(w: ReportFiles, rb, plan, plt) -> list:
    """The tuning of ``[robust.tune]``: its table, the validation figure and the words."""
    t = rb.tuned
    floor = plan.studies["robust"]["tune"].get("min_disk_margin")
    w.frame("robust_tuning", _tuning_frame(t))
    w.frame("robust_tuned_validation", _validation_frame(t))
    blocks = [("h", 3, "Tuning over a training population, checked on fresh bikes"),
              ("p", f"The {t.family} family's gains tuned to minimize the {t.objective} of each "
                    f"bike's largest a_w over {len(t.training)} training bikes (the nominal and "
                    f"Sobol points), every one kept stable"
                    + (f" with a disk margin of at least {floor:g}" if floor is not None
                       else "")
                    + f"; then judged on {len(t.validation)} fresh validation bikes beside the "
                      f"controller of `[controller]` (the baseline). {_tuning_verdict(t)}"
                      f"{_floor_text(t, floor)} "
                      f"Per population: `data/robust_tuning.csv`; per validation bike: "
                      f"`data/robust_tuned_validation.csv`."),
              ("pre", t.table())]
    if t.validation.stable.any():
        _figure(w, t.plot(), "robust_tuned_validation", plt)
        blocks.append(("fig", "robust_tuned_validation",
                       "Each validation bike's largest a_w: the tuned controller against the "
                       "baseline (empirical distribution, sampled)"))
    return blocks


def _tuning_verdict(t) -> str:
    if t.validation_value is None:
        return ("**The tuned controller destabilizes a validation bike**: it is not robust "
                "beyond its training bikes.")
    if t.baseline_value is None:
        return ("The baseline destabilizes a validation bike; the tuned controller keeps "
                "every one stable.")
    change = 100 * (t.validation_value / t.baseline_value - 1)
    return (f"On the validation bikes its {t.objective} a_w is {t.validation_value:.4g} m/s^2 "
            f"against the baseline's {t.baseline_value:.4g} m/s^2 ({change:+.1f} %).")


def _floor_text(t, floor) -> str:
    """Whether the disk-margin floor of the training bikes held on the validation bikes."""
    dm = t.validation.disk_margin
    if floor is None or not dm.count() or dm.min() >= floor:
        return ""
    return (f" The disk-margin floor {floor:g} held on the training bikes; on the validation "
            f"bikes the least margin is {dm.min():.3g}, below it: the floor constrains the "
            f"bikes tuned on, it does not guarantee the others.")


def _tuning_frame(t):
    """One row per population: the objective, stable bikes, least disk margin."""
    import pandas as pd

    pops = [("training", "tuned", t.training, t.training_value),
            ("validation", "tuned", t.validation, t.validation_value)]
    if t.baseline is not None:
        pops.append(("validation", "baseline", t.baseline, t.baseline_value))
    rows = []
    for population, controller, figs, value in pops:
        dm = figs.disk_margin
        rows.append({"population": population, "controller": controller, "bikes": len(figs),
                     "stable": int(figs.stable.sum()), "objective": t.objective,
                     "objective_a_w_m_s2": value,
                     "least_disk_margin": float(dm.min()) if dm.count() else None})
    df = pd.DataFrame(rows)
    for c in ("objective_a_w_m_s2", "least_disk_margin"):
        df[c] = pd.array([np.nan if v is None else v for v in df[c]], dtype="Float64")
    gains = {f"gain_{k}": g for k, g in enumerate(t.gains)}
    return df.assign(family=t.family, **gains)


def _validation_frame(t):
    """Per validation bike: the tuned controller's figures, and the baseline's beside them."""
    df = t.validation.to_pandas()
    if t.baseline is not None:
        base = t.baseline.to_pandas()
        for c in base.columns[base.columns.get_loc("stable"):]:
            df[f"baseline_{c}"] = base[c]
    return df


def _excitation_text(e) -> str:
    """One excitation of the sensitivity study, in the supplier's units."""
    from ..excitation import Eccentricity, MassImbalance

    if isinstance(e, MassImbalance):
        return f"a {e.wheel} imbalance of {1e3 * e.mass:g} g at {e.angle:g} rad"
    if isinstance(e, Eccentricity):
        return f"a {e.wheel} run-out of {1e3 * e.amplitude:g} mm at {e.angle:g} rad"
    return f"a {e.wheel} out-of-roundness a - b = {1e3 * (e.a - e.b):g} mm"


def _mounting_frame(mt):
    import pandas as pd

    k, s = mt.a_w.shape
    return pd.DataFrame({"angle_deg": np.repeat(np.degrees(mt.angles_rad), s),
                         "speed_kmh": np.tile(to_kmh(mt.speeds), k),
                         "a_w": mt.a_w.ravel(), "exposure_h": mt.exposure_h.ravel()})


def _dist_text(d) -> str:
    from ..study import Normal, Uniform

    rel = " relative" if getattr(d, "relative", False) else ""
    if isinstance(d, Uniform):
        return f"uniform{rel} {d.low:g} ... {d.high:g}"
    if isinstance(d, Normal):
        cut = "" if math.isinf(d.low) and math.isinf(d.high) else f", within {d.low:g} ... {d.high:g}"
        return f"normal{rel} mean {d.mean:g}, sd {d.sd:g}{cut}"
    return f"{d:g} (fixed)"


def _dist_doc(d):
    from ..study import Normal, Uniform

    if isinstance(d, (Uniform, Normal)):
        out = {"distribution": "uniform" if isinstance(d, Uniform) else "normal"}
        for f in dataclasses.fields(d):
            v = getattr(d, f.name)
            out[f.name] = v if not (isinstance(v, float) and math.isinf(v)) else str(v)
        return out
    return d


def _metadata(r) -> dict:
    import sys
    from importlib import metadata

    plan = r.plan
    versions = {"python": sys.version.split()[0]}
    for dist in ("motocontrol", "numpy", "scipy", "control", "pandas", "pyarrow", "matplotlib",
                 "dask", "distributed"):
        try:
            versions[dist] = metadata.version(dist)
        except metadata.PackageNotFoundError:
            continue
    studies = {}
    for name, kw in plan.studies.items():
        doc = {}
        for k, v in kw.items():
            if k == "parameters" and isinstance(v, dict):
                doc[k] = {p: _dist_doc(d) for p, d in v.items()}
            elif k == "nonuniformities" and v and not isinstance(v[0], str):
                doc[k] = [{"kind": x.kind, "wheel": x.wheel, "amplitude": _dist_doc(x.amplitude),
                           "angle": _dist_doc(x.angle), "nominal": x.nominal} for x in v]
            elif k == "excitations":
                doc[k] = [repr(e) for e in v]
            else:
                doc[k] = list(v) if isinstance(v, tuple) else v
        studies[name] = doc
    extra = {}
    if plan.controller is not None:
        extra["controller"] = {"law": plan.controller.law, **plan.controller.settings}
    if plan.uncertainty is not None:
        extra["uncertainty"] = [{k: (v if not (isinstance(v, float) and math.isinf(v))
                                     else str(v)) for k, v in row.items()}
                                for row in plan.uncertainty.to_pandas(plan.params)
                                .to_dict(orient="records")]
    return {
        **extra,
        "study_file": plan.source,
        "study_file_sha256": hashlib.sha256(plan.text.encode("utf-8")).hexdigest(),
        "study_text": plan.text,
        "description": plan.description,
        "parameters_source": plan.params_source,
        "parameters": dataclasses.asdict(plan.params),
        "coupling": plan.coupling,
        "seed": plan.seed,
        "speeds_kmh": [float(v) for v in to_kmh(plan.speeds)],
        "point": plan.point, "kind": plan.kind, "weighting": plan.weighting,
        "engine": r.engine,
        "studies": studies,
        "versions": versions,
    }


def _engine_text(r) -> str:
    ran = [name for name, res in (("the Monte Carlo", r.monte_carlo),
                                  ("the robust study", r.robust)) if res is not None]
    return f"; {' and '.join(ran)} ran {r.engine}" if ran else ""


def _head_blocks(r, files, command) -> list:
    plan = r.plan
    v = to_kmh(plan.speeds)
    point = plan.point if isinstance(plan.point, str) else f"x = {plan.point:g} m"
    blocks = [("h", 1, "Design study"),
              ("p", plan.description or "(no description)"),
              ("ul", [f"study file: {plan.source}",
                      f"motorcycle: {plan.params_source} parameters, coupling \"{plan.coupling}\"",
                      f"speeds: {len(v)} from {v.min():g} to {v.max():g} km/h",
                      f"comfort at {point}: ISO 2631:1978 {plan.kind.replace('_', ' ')}, "
                      f"ISO 2631-1 a_w ({plan.weighting})",
                      f"seed {plan.seed}" + _engine_text(r),
                      "everything needed to repeat it (the study file verbatim, the parameters, "
                      "the versions) is in `metadata.json`"])]
    if command:
        blocks.append(("pre", command))
    blocks.append(("p", "Files: " + ", ".join(f"`{f}`" for f in files)))
    return blocks
