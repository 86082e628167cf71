"""docs/ENE.md's tables of the full comparison, from its kept cells.

    pip install scipy==1.14.1
    python docs/analysis/compare_tables.py [docs/compare-strategies/cells]

Each cell (one task and strategy of `cargo xtask compare-strategies`)
holds every seed's curve of the answer's score; a run's final score is
its curve's last point. Prints, in Markdown: every main strategy's
median final score with its two-sided Mann-Whitney p against ENE's
default and the default against the better (by median) of CMA-ES and
ARS; the ablations against the paper's ENE; the evaluations and steps
to each task's threshold; HalfCheetah's thresholds within its budget
(5000 also within 30 minutes of a run) and each run's best held-out
return along its curve.
"""
import json, os, re, statistics, sys
from scipy.stats import mannwhitneyu

cells = sys.argv[1] if len(sys.argv) > 1 else "docs/compare-strategies/cells"


def emit(line=""):
    """Prints a line with minus signs as the docs write them."""
    print(re.sub(r"(^|[ (|*])-([0-9])", r"\1−\2", line))


TASKS = [("cartpole", "1.5 M steps", 475), ("acrobot", "1.5 M steps", -100), ("mountaincar", "3 M steps", 90),
         ("pendulum-mlp", "20 M steps", -200), ("pendulum-plan", "10 M steps", -200),
         ("heart-0.2", "10 000 evaluations", None), ("heart-0.9", "10 000 evaluations", None),
         ("iris", "5 000 evaluations", None), ("wine", "5 000 evaluations", None),
         ("breast_cancer", "5 000 evaluations", None), ("digits", "5 000 evaluations", None),
         ("pusher", "750 k steps", None), ("lunarlander-plan", "5 M steps", 200), ("halfcheetah", "10 M steps", 3000)]

def load(task, strat):
    f = os.path.join(cells, f"{task}.{strat}.json")
    if not os.path.exists(f):
        return None
    runs = sorted(json.load(open(f))["runs"], key=lambda r: r["seed"])
    return runs

def final(runs):
    return [r["curve"][-1]["score"] for r in runs]

def first_at(run, thr):
    """The first point of a run's curve at or over the threshold, or None."""
    return next((q for q in run["curve"] if q["score"] >= thr), None)

def best_held_out(runs):
    """Each run's best score along its curve (the native tasks: held-out)."""
    return [max(q["score"] for q in x["curve"]) for x in runs]

def classification(task, thr):
    """Scored by test accuracy (printed to four places), not by a return."""
    return thr is None and task != "pusher"

def minutes_to(run, thr):
    """Minutes into a run when its curve first reached the threshold, as
    the run's seconds times the share of its steps taken by then (a cell
    keeps each run's seconds, not a clock per point), or None."""
    q = first_at(run, thr)
    if q is None:
        return None
    return run["seconds"] * q["env_steps"] / run["curve"][-1]["env_steps"] / 60

def reached(runs, thr, within=None):
    """How many runs reached the threshold (within that many steps)."""
    hits = [first_at(r, thr) for r in runs]
    return sum(1 for q in hits if q and (within is None or (q.get("env_steps") or 0) <= within))

def p(a, b):
    if sorted(a) == sorted(b) or (len(set(a + b)) == 1):
        return 1.0
    return mannwhitneyu(a, b, alternative="two-sided").pvalue

def fmt(x, classif):
    return f"{x:.4f}" if classif else (f"{x:.1f}" if abs(x) < 1000 else f"{x:.0f}")

def ps(v):
    return "p < 0.001" if v < 0.001 else f"p {v:.3f}"

def cell(task, thr, classif, runs, ref):
    s = fmt(statistics.median(final(runs)), classif)
    if thr is not None:
        s += f" · {reached(runs, thr)}/{len(runs)}"
    if ref is not None:
        pv = p(final(runs), ref)
        s = f"**{s} ({ps(pv)})**" if pv < 0.05 else f"{s} ({ps(pv)})"
    return s

main = ["ene", "ene-unmirrored", "ene-paper", "ene-reference", "cmaes", "ars"]
emit("| task | budget | " + " | ".join(f"`{m}`" for m in main) + " | the default against the better of CMA-ES and ARS |")
emit("|" + "---|" * (len(main) + 3))
below = above = 0
for task, budget, thr in TASKS:
    classif = classification(task, thr)
    got = {m: load(task, m) for m in main}
    if got["ene"] is None:
        continue
    ene = final(got["ene"])
    row = [task, budget]
    for m in main:
        row.append("—" if got[m] is None else cell(task, thr, classif, got[m], None if m == "ene" else ene))
    verdict = "—"
    if got["cmaes"] and got["ars"]:
        c, a = final(got["cmaes"]), final(got["ars"])
        bid, b = max((("CMA-ES", c), ("ARS", a)), key=lambda t: statistics.median(t[1]))
        me = statistics.median(ene)
        if p(ene, b) < 0.05 and me < statistics.median(b):
            verdict = f"**below** {bid} ({ps(p(ene, b))})"; below += 1
        elif p(ene, c) < 0.05 and p(ene, a) < 0.05 and me > max(statistics.median(c), statistics.median(a)):
            verdict = f"**above both** ({ps(p(ene, c))}, {ps(p(ene, a))})"; above += 1
        elif sorted(ene) == sorted(b):
            verdict = "equal"
        else:
            verdict = f"not different ({ps(p(ene, b))})"
    row.append(verdict)
    emit("| " + " | ".join(row) + " |")
emit(f"\nbelow the better baseline: {below}; above both: {above}")

emit("\n## ablations against ene-paper\n")
abl = ["ene-reference", "ene-without-7", "ene-without-8", "ene-without-10", "ene-without-11", "ene-without-15", "ene-relative", "ene-ranks", "ene-perturb"]
emit("| task | `ene-paper` | " + " | ".join(f"`{m}`" for m in abl) + " |")
emit("|" + "---|" * (len(abl) + 2))
for task, budget, thr in TASKS:
    classif = classification(task, thr)
    base = load(task, "ene-paper")
    if base is None:
        continue
    b = final(base)
    row = [task, fmt(statistics.median(b), classif)]
    for m in abl:
        r = load(task, m)
        if r is None:
            row.append("—"); continue
        v = final(r); pv = p(v, b); md = statistics.median(v)
        sign = "=" if md == statistics.median(b) else ("+" if md > statistics.median(b) else "−")
        row.append(f"{sign}{'*' if pv < 0.05 else ''} {fmt(md, classif)}")
    emit("| " + " | ".join(row) + " |")

hc = load("halfcheetah", "ene")
if hc:
    # The p of the best held-out returns is a look taken after the runs, not
    # a bar's test: the bars score every strategy's final answer.
    hc_best = best_held_out(hc)
    for m in main:
        r = load("halfcheetah", m)
        if r:
            best = best_held_out(r)
            vs = "" if m == "ene" else f" ({ps(p(best, hc_best))} against the default's)"
            mins = [minutes_to(x, 5000) for x in r]
            in30 = sum(1 for t in mins if t is not None and t <= 30)
            shown = [None if t is None else round(t, 1) for t in mins]
            emit(f"{m}: 3000 within 3 M steps {reached(r, 3000, 3_000_000)}/{len(r)}, 5000 within 10 M {reached(r, 5000)}/{len(r)}, within 30 minutes {in30}/{len(r)} (minutes {shown}), best held-out {[round(x, 1) for x in best]}{vs}")

emit("\n## to the threshold\n")
cols = ["ene", "ene-paper", "cmaes", "ars"]
emit("| task | " + " | ".join(f"`{m}`" for m in cols) + " |")
emit("|" + "---|" * (len(cols) + 1))
def k(x):
    return f"{x/1e6:.2f} M" if x >= 1e6 else f"{x/1e3:.0f} k"
for task, budget, thr in TASKS:
    if thr is None or load(task, "ene") is None:
        continue
    row = [task]
    for m in cols:
        r = load(task, m)
        hits = [q for q in (first_at(x, thr) for x in r or []) if q]
        ev = [q.get("evaluations") or 0 for q in hits]
        st = [q.get("env_steps") or 0 for q in hits]
        if not st:
            row.append("—"); continue
        e = statistics.median(ev); s = statistics.median(st)
        row.append((f"{e:.0f} / " if e > 0 else "") + k(s) + f" ({len(st)}/{len(r)})")
    if any(c != "—" for c in row[1:]):
        emit("| " + " | ".join(row) + " |")
