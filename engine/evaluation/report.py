"""Evaluation reports: a Markdown table, a JSON file and PNG plots comparing trees."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from .evaluate import CATEGORY_ORDER, ERROR_TYPES, TreeResult


def markdown(results: list[TreeResult], domain: str) -> str:
    """Accuracy per category and overall, error types, and cost per turn, one row per tree."""
    summaries = [r.summary() for r in results]
    categories = [c for c in CATEGORY_ORDER if any(c in s["by_category"] for s in summaries)]
    head = ["tree", "model", "accuracy", *categories, "turns ok", "calls/turn", "tokens/turn", "LLM s/turn"]
    lines = [f"### {domain}: {summaries[0]['cases'] if summaries else 0} cases", "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for s in summaries:
        cells = [s["tree"], s["model"], f"{s['passed']}/{s['cases']} ({s['accuracy']:.0%})"]
        for c in categories:
            v = s["by_category"].get(c)
            cells.append(f"{v['passed']}/{v['cases']}" if v else "-")
        cells += [f"{s['turn_accuracy']:.0%}", f"{s['llm_calls_per_turn']:.2f}", f"{s['tokens_per_turn']:.0f}",
                  f"{s['llm_seconds_per_turn']:.2f}"]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "| tree | " + " | ".join(e.replace("_", " ") for e in ERROR_TYPES) + " |",
              "|" + "---|" * (len(ERROR_TYPES) + 1)]
    for s in summaries:
        lines.append(f"| {s['tree']} | " + " | ".join(str(s["errors"][e]) for e in ERROR_TYPES) + " |")
    return "\n".join(lines) + "\n"


def as_json(results: list[TreeResult], domain: str, extra: dict[str, Any] | None = None) -> dict[str, Any]:
    """The report of every tree on ``domain`` as plain data."""
    return {"domain": domain, **(extra or {}), "trees": [r.as_dict() for r in results]}


def write_json(path: Path, data: dict[str, Any]) -> Path:
    """Write ``data`` as JSON to ``path`` (creating its folder); the path."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=1, sort_keys=False, ensure_ascii=False) + "\n", encoding="utf-8")
    return path


def _pyplot():
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as exc:
        raise RuntimeError("PNG plots need matplotlib: pip install 'bt-action[eval]'") from exc
    return plt


def plot_comparison(results: list[TreeResult], path: Path, title: str) -> Path:
    """Errors per type (grouped bars) and LLM calls per turn, per tree."""
    plt = _pyplot()
    summaries = [r.summary() for r in results]
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4), gridspec_kw={"width_ratios": [3, 1]})
    width = 0.8 / max(1, len(summaries))
    for i, s in enumerate(summaries):
        xs = [k + i * width for k in range(len(ERROR_TYPES))]
        left.bar(xs, [s["errors"][e] for e in ERROR_TYPES], width, label=s["tree"])
    left.set_xticks([k + width * (len(summaries) - 1) / 2 for k in range(len(ERROR_TYPES))],
                    [e.replace("_", "\n") for e in ERROR_TYPES], fontsize=8)
    left.set_ylabel("turns with this error")
    left.legend(fontsize=8)
    left.set_title("errors per type")
    right.bar([s["tree"] for s in summaries], [s["llm_calls_per_turn"] for s in summaries],
              color=[f"C{i}" for i in range(len(summaries))])
    right.set_title("LLM calls per turn")
    right.tick_params(axis="x", labelsize=8, rotation=20)
    fig.suptitle(title)
    return _save(plt, fig, path)


def plot_noise(sweep: dict[str, list[tuple[float, float, float]]], path: Path, title: str) -> Path:
    """End-to-end accuracy against the probability p that each node answer is wrong, per tree."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    for tree, points in sweep.items():
        ps, means, sds = zip(*points)
        ax.errorbar(ps, means, yerr=sds, marker="o", capsize=3, label=tree)
    ax.axhline(0.9, color="grey", linestyle=":", linewidth=1)
    ax.set_xlabel("p (each node answer flipped with probability p)")
    ax.set_ylabel("case accuracy")
    ax.set_ylim(0, 1.02)
    ax.legend()
    ax.set_title(title)
    return _save(plt, fig, path)


def _save(plt, fig, path: Path) -> Path:
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
