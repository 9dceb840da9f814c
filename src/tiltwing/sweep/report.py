"""Summary of a sweep: each metric against each swept field (one figure), and the table of cases not ok."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

FIGURE = "sweep_metrics.png"
FAILED = "failed_cases.txt"


def failed_table(ds) -> str:
    """Markdown table of the cases whose status is not ok (with their swept values and message)."""
    fields = json.loads(ds.attrs.get("fields", "[]"))
    bad = [i for i, s in enumerate(ds.status.values) if s != "ok"]
    if not bad:
        return "every case ok"
    head = "| case | " + " | ".join(fields) + " | status | message |"
    lines = [head, "|" + "---|" * (len(fields) + 3)]
    for i in bad:
        vals = [f"{ds[f].values[i]:g}" if isinstance(ds[f].values[i], (float, np.floating)) else str(ds[f].values[i])
                for f in fields]
        msg = str(ds.message.values[i]).replace("|", "\\|")
        lines.append(f"| {int(ds.case.values[i])} | " + " | ".join(vals) + f" | {ds.status.values[i]} | {msg} |")
    return "\n".join(lines)


def write_figures(ds, out) -> list[Path]:
    """sweep_metrics.png (rows: metrics, columns: swept fields; failed cases as red crosses at their
    swept value on the axis floor) and failed_cases.txt. Returns the paths written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out)
    fields = [f for f in json.loads(ds.attrs.get("fields", "[]")) if np.issubdtype(ds[f].dtype, np.number)]
    metrics = json.loads(ds.attrs.get("metrics", "[]"))
    made = []
    (out / FAILED).write_text(f"# Cases not ok ({ds.attrs.get('source', '')})\n\n" + failed_table(ds) + "\n")
    made.append(out / FAILED)
    if not fields or not metrics:
        return made
    ok = ds.status.values == "ok"
    fig, axes = plt.subplots(len(metrics), len(fields), figsize=(3.6 * len(fields) + 0.6, 2.4 * len(metrics) + 0.6),
                             squeeze=False, sharex="col")
    for r, m in enumerate(metrics):
        y = ds[m].values
        for c, f in enumerate(fields):
            ax = axes[r][c]
            x = ds[f].values.astype(float)
            others = [g for g in fields if g != f]
            if others and ok.any():  # one line per combination of the other fields (a grid), points otherwise
                keys = [tuple(ds[g].values[i] for g in others) for i in range(ds.sizes["case"])]
                for k in dict.fromkeys(keys):
                    sel = np.array([kk == k for kk in keys]) & ok
                    order = np.argsort(x[sel])
                    ax.plot(x[sel][order], y[sel][order], "o-", ms=3, lw=1)
            else:
                order = np.argsort(x[ok])
                ax.plot(x[ok][order], y[ok][order], "o-", ms=3, lw=1)
            if (~ok).any():
                ax.plot(x[~ok], np.full((~ok).sum(), np.nanmin(y[ok]) if ok.any() and np.isfinite(y[ok]).any()
                                        else 0.0), "rx", ms=6, label="not ok")
            if c == 0:
                ax.set_ylabel(f"{m}\n[{ds[m].attrs.get('units', '')}]", fontsize=8)
            if r == len(metrics) - 1:
                ax.set_xlabel(f"{f} [{ds[f].attrs.get('units', '')}]", fontsize=8)
            ax.tick_params(labelsize=7)
            ax.grid(alpha=0.3)
    n_bad = int((~ok).sum())
    fig.suptitle(f"sweep: {ds.sizes['case']} cases, {n_bad} not ok (red x)", fontsize=9)
    fig.tight_layout()
    p = out / FIGURE
    fig.savefig(p, dpi=110)
    plt.close(fig)
    made.append(p)
    return made
