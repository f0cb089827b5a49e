"""The semantic layer, measured: encoder load, per-turn decision latency without LLM calls, the heads'
out-of-fold figures, the tree's out-of-fold accuracy on each domain's calibration data, and the shipped cases
decided by heads fitted on the *other* domains only (leave-one-domain-out).

    .venv/bin/python benchmarks/bench_semantic.py [--turns 200]

Nothing here calls an LLM: the sessions use a back end that refuses every call and is marked as a model whose
texts and plans are not trusted, so text nodes use their templates and plan nodes are skipped -- exactly what
the embedded default does once its calibration found it uninformative.
"""

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from engine.config.load import load_tree  # noqa: E402
from engine.semantic.fit import heads_alone  # noqa: E402
from engine.domain import load_domain  # noqa: E402
from engine.evaluation.cases import load_cases  # noqa: E402
from engine.evaluation.evaluate import evaluate  # noqa: E402
from engine.llm.base import Backend, LLMError  # noqa: E402
from engine.runtime.session import Session, resolve_tree  # noqa: E402

DOMAINS = ("kitchen", "barista", "household")


class Untrusted(Backend):
    """No LLM: every call fails (none should happen)."""

    model = "untrusted"
    scorers = "auto"

    def raw(self, node, messages, **kwargs):
        raise LLMError("provider", f"the benchmark asked the LLM at {node}")


def latency(turns: int) -> None:
    import engine.grounding.parse as parse
    import engine.semantic.encoder as encoder_module

    started = time.perf_counter()
    encoder_module.default_encoder.cache_clear()
    encoder_module.default_encoder()
    load = time.perf_counter() - started
    texts = [c.turns[0].user for c in load_cases(load_domain("kitchen"))]
    seconds = []
    with Session("bt_action_plus", "kitchen", Untrusted(), calibration=heads_alone("kitchen")) as s:
        for i in range(turns):
            parse._GROUNDED.clear()  # every turn cold: no message grounded before (a repeat would be cached)
            s.scorers._cache.clear()
            reply = s.send(texts[i % len(texts)])
            assert reply.llm_calls == 0, reply.error
            seconds.append(reply.wall_seconds)
    seconds.sort()
    p50, p95 = statistics.median(seconds), seconds[int(0.95 * (len(seconds) - 1))]
    print(f"encoder load {load:.2f} s; {turns} turns on the kitchen, no LLM call: p50 {p50 * 1000:.1f} ms, "
          f"p95 {p95 * 1000:.1f} ms, max {seconds[-1] * 1000:.1f} ms per turn (heads, grounding, tree)")


def heads_and_tree() -> None:
    from engine.semantic.fit import fit_heads, tree_accuracy

    tree = resolve_tree("bt_action_plus")
    for name in DOMAINS:
        domain = load_domain(name)
        started = time.perf_counter()
        report = fit_heads(tree, [domain])
        fitted = time.perf_counter() - started
        print(f"\n{report.text()}\n  fitted in {fitted:.1f} s")
        accuracy = tree_accuracy(tree, domain)
        print(f"  the tree on {name}'s calibration data, out-of-fold heads, no LLM: {accuracy['accuracy']:.2f} "
              f"of {accuracy['n']} ({', '.join(f'{c} {v}' for c, v in accuracy['by_category'].items())})")


def leave_one_domain_out() -> None:
    from engine.semantic.fit import fit_heads

    import shutil
    import tempfile

    tree = load_tree(resolve_tree("bt_action_plus"))
    print("\nleave-one-domain-out: heads fitted on the other two domains' calibration data, on the cases of a "
          "copy of the domain without its calibration data (as a domain never seen: no own heads, no own "
          "labelled examples to compare with)")
    for name in DOMAINS:
        others = [load_domain(d) for d in DOMAINS if d != name]
        prior = fit_heads(resolve_tree("bt_action_plus"), others).heads
        unseen = Path(tempfile.mkdtemp()) / name
        shutil.copytree(load_domain(name).path.parent, unseen,
                        ignore=shutil.ignore_patterns("calibration.yaml", "calibrated"))
        domain = load_domain(unseen)
        result = evaluate(tree, domain, Untrusted(), load_cases(domain), heads=prior,
                          calibration=heads_alone(name))
        s = result.summary()
        wrong = s["errors"]["false_execution"] + s["errors"]["presumptive_execution"]
        cats = ", ".join(f"{c} {v['passed']}/{v['cases']}" for c, v in s["by_category"].items())
        print(f"  {name}: {s['passed']}/{s['cases']} ({s['accuracy']:.0%}); {cats}; wrong executions {wrong}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--turns", type=int, default=200)
    args = parser.parse_args()
    latency(args.turns)
    heads_and_tree()
    leave_one_domain_out()


if __name__ == "__main__":
    main()
