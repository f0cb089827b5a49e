"""``calibrate`` and ``eval``: fitting a model's thresholds (or the heads) and measuring trees on a domain's
cases."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .chat import backend_for


def cmd_calibrate(args: argparse.Namespace) -> int:
    """``bt-action calibrate``: fit a model's thresholds and q-hat on the calibration examples (or the heads)."""
    from ..domain import load_domain
    from ..evaluation.fit_llm import calibrate
    from ..runtime.calibration_data import calibration_path
    from ..runtime.session import resolve_tree

    if args.prior or args.heads_only:
        return _fit_heads(args)
    domain = load_domain(args.domain)
    backend = backend_for(args)

    def progress(done: int, total: int) -> None:
        if sys.stderr.isatty() or done == total or done % 25 == 0:
            print(f"\rscoring {done}/{total}", end="\n" if done == total else "", file=sys.stderr, flush=True)

    result = calibrate(resolve_tree(args.tree), domain, backend, epsilon=args.epsilon, holdout=args.holdout,
                       seed=args.seed, max_false_yes=args.max_false_yes, data=args.data, progress=progress)
    print(result.text())
    assert domain.path is not None  # loaded from its file
    out = Path(args.output) if args.output else calibration_path(domain.path, result.calibration.model)
    result.calibration.save(out)
    print(f"wrote {out}")
    print()
    return _fit_heads(args)


def _fit_heads(args: argparse.Namespace) -> int:
    """``calibrate --heads-only`` (a domain's own heads) and ``--prior`` (the cross-domain prior)."""
    from ..domain import find_domains, load_domain
    from ..runtime.session import resolve_tree
    from ..semantic.fit import fit_heads
    from ..semantic.store import PRIOR_PATH, heads_path

    tree = resolve_tree(args.tree)
    if args.prior:
        names = args.prior.split(",") if args.prior != "shipped" else \
            sorted(n for n, found in find_domains().items() if found.source == "shipped")
        domains = [load_domain(n) for n in names]
        report = fit_heads(tree, domains, epsilon=args.epsilon, seed=args.seed)
        out = Path(args.output) if args.output else PRIOR_PATH
        command = f"bt-action calibrate --prior {args.prior} --tree {args.tree}"
    else:
        domain = load_domain(args.domain)
        report = fit_heads(tree, [domain], epsilon=args.epsilon, seed=args.seed)
        assert domain.path is not None  # loaded from its file
        out = Path(args.output) if args.output and args.heads_only else heads_path(domain.path)
        command = f"bt-action calibrate --domain {domain.name} --heads-only --tree {args.tree}"
    print(report.text())
    report.heads.save(out, command)
    print(f"wrote {out}")
    return 0


def cmd_eval(args: argparse.Namespace) -> int:
    """``bt-action eval``: play the domain's cases through each tree and write the report."""
    from ..config.load import load_tree
    from ..domain import load_domain
    from ..evaluation import report
    from ..evaluation.cases import load_cases
    from ..evaluation.evaluate import evaluate, noise_sweep
    from ..runtime.session import resolve_tree

    domain = load_domain(args.domain)
    cases = load_cases(domain, args.cases)
    if args.tag:
        cases = [c for c in cases if set(args.tag) & set(c.tags)]
    trees = [load_tree(resolve_tree(t)) for t in args.tree or ["bt_action", "bt_action_plus", "baseline"]]
    out = Path(args.output or f"reports/{domain.name}")
    results, oracle_notes = [], []
    for tree in trees:
        backend = _eval_backend(args, tree, domain)
        with _Progress(f"{tree.name}", len(cases)) as progress:
            result = evaluate(tree, domain, backend, cases, jobs=args.jobs, progress=progress.advance,
                              budget=args.budget, turn_timeout=args.turn_timeout, scorers=args.scorers)
        results.append(result)
        if hasattr(backend, "unlabelled"):
            oracle_notes += [f"{tree.name}: {case}: node {node} has no label for {text!r}"
                             for case, node, text in backend.unlabelled]
    table = report.markdown(results, domain.name)
    print(table)
    for result in results if args.model == "oracle" else []:
        for miss in result.failures():
            print(f"oracle miss (a tree bug): {result.tree} {miss['case']} turn {miss['turn']}: "
                  f"{'; '.join(miss['failures'])}")
    for note in oracle_notes:
        print(f"oracle: {note}")
    extra: dict = {"cases_file": str(args.cases or "cases.yaml"), "tags": args.tag or []}
    if args.noise_sweep:
        ps = [round(0.05 * i, 2) for i in range(7)]
        sweep = {t.name: noise_sweep(t, domain, cases, ps, repetitions=args.repetitions) for t in trees}
        extra["noise_sweep"] = sweep
        for name, points in sweep.items():
            print(f"noise sweep {name}: " + ", ".join(f"p={p:g}: {m:.2f}" for p, m, _ in points))
        _try_plot(report.plot_noise, sweep, out / "noise.png", f"{domain.name}: accuracy vs node error rate")
    (out / "report.md").parent.mkdir(parents=True, exist_ok=True)
    (out / "report.md").write_text(table, encoding="utf-8")
    report.write_json(out / "report.json", report.as_json(results, domain.name, extra))
    _try_plot(report.plot_comparison, results, out / "report.png", f"{domain.name}: {results[0].model}")
    print(f"wrote {out}/report.md, report.json, report.png", file=sys.stderr)
    worst = min(r.summary()["accuracy"] for r in results)
    if args.min_accuracy is not None and worst < args.min_accuracy:
        print(f"accuracy {worst:.2%} is below --min-accuracy {args.min_accuracy:.2%}", file=sys.stderr)
        return 1
    return 0


def _eval_backend(args: argparse.Namespace, tree, domain):
    """One back end per tree: the oracle, a cassette per tree (DIR/TREE.json), or the model."""
    from ..llm.replay import RecordingLLM, ReplayLLM

    if args.model == "oracle":
        from ..evaluation.oracle import OracleLLM

        return OracleLLM(tree, domain)
    if args.replay:
        return ReplayLLM(Path(args.replay) / f"{tree.name}.json")
    from ..llm.provider import LiteLLM

    backend = LiteLLM(args.model, api_base=args.api_base, api_key=args.api_key, timeout=args.timeout)
    return RecordingLLM(backend, Path(args.record) / f"{tree.name}.json") if args.record else backend


def _try_plot(plot, data, path: Path, title: str) -> None:
    try:
        plot(data, path, title)
    except RuntimeError as exc:
        print(f"note: {exc}; skipped {path}", file=sys.stderr)


class _Progress:
    """A progress bar on a terminal; a line per tree otherwise."""

    def __init__(self, label: str, total: int):
        self.label, self.total, self.done, self.bar = label, total, 0, None

    def __enter__(self):
        if sys.stderr.isatty():
            from rich.progress import Progress

            self.bar = Progress(transient=True)
            self.bar.__enter__()
            self.task = self.bar.add_task(self.label, total=self.total)
        return self

    def advance(self) -> None:
        self.done += 1
        if self.bar:
            self.bar.advance(self.task)

    def __exit__(self, *exc):
        if self.bar:
            self.bar.__exit__(*exc)
        print(f"{self.label}: {self.done}/{self.total} cases", file=sys.stderr, flush=True)
