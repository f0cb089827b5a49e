"""The ``bt-action`` command line: thin wrappers over the engine's modules.

Heavy imports (litellm, llama.cpp, rich) happen inside the commands that need them, so ``validate``
and ``render-diagram`` start fast and work offline.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from ..config.resources import DEFAULT_DOMAIN
from ..errors import ConfigErrors, EngineError


def _print_errors(errors) -> None:
    for error in errors:
        print(error, file=sys.stderr)
    count = sum(1 for e in errors if e.severity == "error")
    print(f"{count} error{'s' if count != 1 else ''}", file=sys.stderr)


def cmd_validate(args: argparse.Namespace) -> int:
    from ..config.load import check_file, files_to_check

    errors = []
    for path in (file for given in args.files for file in files_to_check(given)):
        found = check_file(path)
        errors += found
        if not any(e.severity == "error" for e in found) and not args.quiet:
            print(f"{path}: ok")
    if errors:
        _print_errors(errors)
    return 1 if any(e.severity == "error" for e in errors) else 0


def cmd_render(args: argparse.Namespace) -> int:
    from .. import render
    from ..config.load import load_tree
    from ..registry import default_registry
    from ..runtime.session import resolve_tree

    registry = default_registry()
    tree = load_tree(resolve_tree(args.tree), registry)
    if args.format == "ascii" and args.output is None:
        print(render.to_ascii(tree, registry, collapse_subtrees=args.collapse_subtrees), end="")
        return 0
    if args.output is None:
        if args.format not in (None, "dot"):
            raise EngineError(f"--format {args.format} needs -o FILE")
        print(render.to_dot(tree, registry, collapse_subtrees=args.collapse_subtrees))
        return 0
    path = render.render(tree, registry, Path(args.output), args.format,
                         collapse_subtrees=args.collapse_subtrees)
    print(f"wrote {path}")
    return 0


def cmd_export(args: argparse.Namespace) -> int:
    """Write a tree as BehaviorTree.CPP v4 XML (with a TreeNodesModel for Groot2), to -o or standard output."""
    from ..config.load import load_tree
    from ..interchange import export_btcpp
    from ..registry import default_registry
    from ..runtime.session import resolve_tree

    registry = default_registry()
    text = export_btcpp(load_tree(resolve_tree(args.tree), registry), registry)
    if args.output is None:
        print(text, end="")
        return 0
    Path(args.output).write_text(text, encoding="utf-8")
    print(f"wrote {args.output}")
    return 0


def cmd_import(args: argparse.Namespace) -> int:
    """Read BehaviorTree.CPP v4 XML into tree YAML, to -o (then checked like ``validate``) or standard output."""
    from ..config.load import check_file
    from ..config.source import read_bytes
    from ..interchange import import_btcpp, tree_yaml

    text = tree_yaml(import_btcpp(read_bytes(args.file), args.file), Path(args.file).name)
    if args.output is None:
        print(text, end="")
        return 0
    Path(args.output).write_text(text, encoding="utf-8")
    print(f"wrote {args.output}")
    errors = check_file(args.output)
    if errors:
        _print_errors(errors)
    return 1 if any(e.severity == "error" for e in errors) else 0


def cmd_nodes(args: argparse.Namespace) -> int:
    from ..registry import default_registry

    registry = default_registry()
    if args.json:
        print(json.dumps([_manifest_json(m) for m in registry], indent=2))
        return 0
    for manifest in registry:
        if args.type and manifest.type not in args.type:
            continue
        llm = " [llm]" if manifest.llm else ""
        print(f"{manifest.type}  ({manifest.kind}{llm})")
        print(f"    {manifest.description}")
        for name, schema in manifest.params.items():
            port = next((p for p in manifest.ports if p.name == name), None)
            role = f"port {port.direction}, default key '{port.default}'" if port and port.default else (
                f"port {port.direction}" if port else _schema_type(schema))
            required = " (required)" if name in manifest.required else ""
            print(f"    - {name}: {role}{required} - {schema.get('description', '')}")
    return 0


def _schema_type(schema: dict) -> str:
    if "enum" in schema:
        return "one of " + "|".join(map(str, schema["enum"]))
    return str(schema.get("type", "any"))


def _manifest_json(manifest) -> dict:
    return {"type": manifest.type, "kind": manifest.kind, "description": manifest.description,
            "llm": manifest.llm, "params": manifest.params, "required": list(manifest.required),
            "ports": [{"name": p.name, "direction": p.direction, "default": p.default,
                       "description": p.description} for p in manifest.ports]}


def cmd_catalogue(args: argparse.Namespace) -> int:
    """Print the catalogue text of a domain exactly as prompts receive it (``{{ domain.catalogue }}``)."""
    from ..domain import load_domain

    print(load_domain(args.domain).catalogue())
    return 0


def cmd_domains(args: argparse.Namespace) -> int:
    from ..domain import find_domains, load_domain

    rows = []
    for name, found in find_domains().items():
        row = {"name": name, "title": None, "source": found.source, "path": str(found.path),
               "actions": None, "items": None, "tasks": None}
        try:
            domain = load_domain(found.path)
        except ConfigErrors as exc:
            row["errors"] = [str(e) for e in exc.errors]
        else:
            row.update(title=domain.title, actions=len(domain.actions), items=len(domain.items),
                       tasks=len(domain.tasks))
        rows.append(row)
    if args.json:
        print(json.dumps(rows, indent=2, ensure_ascii=False))
    else:
        table = [("NAME", "TITLE", "SOURCE", "ACTIONS", "ITEMS", "TASKS", "PATH")]
        table += [(r["name"], r["title"] or f"(invalid: {len(r['errors'])} errors)", r["source"],
                   *(str(r[k]) if r[k] is not None else "-" for k in ("actions", "items", "tasks")), r["path"])
                  for r in rows]
        widths = [max(map(len, column)) for column in zip(*table)][:-1]  # the path, last, is not padded
        for row in table:
            cells = [c.rjust(w) if i in (3, 4, 5) else c.ljust(w) for i, (c, w) in enumerate(zip(row, widths))]
            print("  ".join([*cells, row[-1]]))
    return 1 if any("errors" in r for r in rows) else 0


def cmd_schema(args: argparse.Namespace) -> int:
    from ..config import schema
    from ..registry import default_registry

    data = schema.tree_schema(default_registry(plugins=False)) if args.name == "tree" else schema.load_schema(args.name)
    text = json.dumps(data, indent=2, ensure_ascii=False) + "\n"
    if args.write:
        from ..config.resources import schemas_dir
        (schemas_dir() / f"{args.name}.schema.json").write_text(text, encoding="utf-8")
        print(f"wrote schemas/{args.name}.schema.json")
    else:
        sys.stdout.write(text)
    return 0


def cmd_check_plan(args: argparse.Namespace) -> int:
    from ..config.source import MAX_FILE_BYTES, read_bytes
    from ..domain import load_domain
    from ..domain.plan import check_plan, read_plan

    domain = load_domain(args.domain)
    name = "<stdin>" if args.plan == "-" else args.plan
    try:
        raw = sys.stdin.buffer.read(MAX_FILE_BYTES + 1) if args.plan == "-" else read_bytes(args.plan)
    except ConfigErrors as exc:  # the plan file itself: a FIFO, a device, missing, too big
        raise EngineError(f"{name}: {exc.errors[0].message.replace('cannot read file', 'cannot read')}") from None
    if len(raw) > MAX_FILE_BYTES:
        raise EngineError(f"{name}: a plan is at most {MAX_FILE_BYTES:,} bytes")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise EngineError(f"{name}: not UTF-8 text") from None
    try:
        report = check_plan(read_plan(text), domain)
    except ValueError as exc:
        if args.json:
            print(json.dumps({"valid": False, "steps": [], "problems": [
                {"step": 0, "action": None, "message": str(exc), "hint": ""}]}, indent=2))
        else:
            print(f"{name}: {exc}")
        return 1
    if args.json:
        print(json.dumps(report.as_dict(), indent=2))
    elif report.valid:
        print(f"{name}: valid plan of {len(report.plan.steps)} steps for {domain.name}")
    else:
        for problem in report.problems:
            print(f"{name}: {problem}")
        count = len(report.problems)
        print(f"{count} problem{'s' if count != 1 else ''}")
    return 0 if report.valid else 1


def _backend(args: argparse.Namespace):
    """The LLM back end the flags ask for: a model string, optionally recorded to or replayed from a cassette."""
    from ..llm.replay import RecordingLLM, ReplayLLM

    if args.replay:
        return ReplayLLM(args.replay)
    from ..llm.provider import LiteLLM

    backend = LiteLLM(args.model, api_base=args.api_base, api_key=args.api_key, timeout=args.timeout)
    return RecordingLLM(backend, args.record) if args.record else backend


def _session(args: argparse.Namespace, transcript: str | None):
    from ..runtime.session import Session

    return Session(args.tree, args.domain, _backend(args), transcript=transcript, budget=args.budget,
                   turn_timeout=args.turn_timeout, scorers=args.scorers)


def _default_transcript(args: argparse.Namespace) -> str | None:
    if args.no_transcript:
        return None
    if args.transcript:
        return args.transcript
    import time as _time

    return f"transcripts/{_time.strftime('%Y%m%d-%H%M%S')}-{Path(str(args.tree)).stem}.jsonl"


def _show(reply, name: str, trace: bool) -> None:
    print(f"{name}: {reply.text}", flush=True)
    if trace:
        for note in reply.notes:
            details = ", ".join(f"{k}={v}" for k, v in note.items() if k != "node")
            print(f"    . {note['node']}: {details}", flush=True)
        print(f"    [{reply.category}] {reply.llm_calls} LLM calls, {reply.tokens} tokens, "
              f"{reply.seconds:.2f} s{' - ' + reply.error if reply.error else ''}", flush=True)


class _Thinking:
    """A spinner on the terminal while the model loads or thinks (nothing when output is piped)."""

    def __init__(self, text: str):
        self.text, self.status = text, None

    def __enter__(self):
        if sys.stderr.isatty():
            from rich.console import Console

            self.status = Console(stderr=True).status(self.text)
            self.status.__enter__()
        return self

    def __exit__(self, *exc):
        if self.status:
            self.status.__exit__(*exc)


def _lines(prompt: str):
    """User turns: an interactive prompt with line editing on a terminal, else one turn per input line."""
    if sys.stdin.isatty():
        from prompt_toolkit import PromptSession

        session = PromptSession()
        while True:
            try:
                yield session.prompt(prompt)
            except EOFError:
                return
    else:
        for line in sys.stdin:
            yield line.rstrip("\n")


def cmd_chat(args: argparse.Namespace) -> int:
    transcript = _default_transcript(args)
    with _Thinking("loading the tree, the domain and the model..."):
        session = _session(args, transcript)
    name = session.domain.persona.name
    for warning in session.warnings:
        print(f"note: {warning}", file=sys.stderr)
    print(f"{name}: {session.greeting}", flush=True)
    with session:
        for text in _lines("you: "):
            if not text.strip():
                continue
            if text.strip().lower() in ("exit", "quit", "/quit", "/exit"):
                break
            if not sys.stdin.isatty():  # piped turns: show them, so the output reads as the dialogue
                print(f"you: {text}", flush=True)
            with _Thinking(f"{name} is thinking..."):
                reply = session.send(text)
            _show(reply, name, args.trace)
    if transcript:
        print(f"(transcript: {transcript})", file=sys.stderr)
    return 0


def cmd_run(args: argparse.Namespace) -> int:
    from ..config.source import read

    script = read(args.script).data or {}
    turns = script.get("turns") if isinstance(script, dict) else script
    if not isinstance(turns, list) or not all(isinstance(t, str) for t in turns):
        raise EngineError(f"{args.script}: expected `turns:` as a list of user messages")
    args.tree = script.get("tree", args.tree) if isinstance(script, dict) else args.tree
    args.domain = script.get("domain", args.domain) if isinstance(script, dict) else args.domain
    session = _session(args, _default_transcript(args))
    name = session.domain.persona.name
    replies = []
    with session:
        print(f"{name}: {session.greeting}")
        for text in turns:
            print(f"you: {text}")
            reply = session.send(text)
            _show(reply, name, args.trace)
            replies.append({"user": text, **reply.as_dict()})
    if args.output:
        Path(args.output).write_text(json.dumps(replies, indent=2, default=str) + "\n", encoding="utf-8")
    return 0


def cmd_calibrate(args: argparse.Namespace) -> int:
    from ..domain import load_domain
    from ..evaluation.fit_llm import calibrate
    from ..runtime.calibration_data import calibration_path
    from ..runtime.session import resolve_tree

    if args.prior or args.heads_only:
        return _fit_heads(args)
    domain = load_domain(args.domain)
    backend = _backend(args)

    def progress(done: int, total: int) -> None:
        if sys.stderr.isatty() or done == total or done % 25 == 0:
            print(f"\rscoring {done}/{total}", end="\n" if done == total else "", file=sys.stderr, flush=True)

    result = calibrate(resolve_tree(args.tree), domain, backend, epsilon=args.epsilon, holdout=args.holdout,
                       seed=args.seed, max_false_yes=args.max_false_yes, data=args.data, progress=progress)
    print(result.text())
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
        out = Path(args.output) if args.output and args.heads_only else heads_path(domain.path)
        command = f"bt-action calibrate --domain {domain.name} --heads-only --tree {args.tree}"
    print(report.text())
    report.heads.save(out, command)
    print(f"wrote {out}")
    return 0


def cmd_eval(args: argparse.Namespace) -> int:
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


def cmd_serve(args: argparse.Namespace) -> int:
    from ..server.app import ServerConfig, serve

    backend = _backend(argparse.Namespace(**{**vars(args), "api_key": args.provider_key}))
    config = ServerConfig(backend=backend, tree=args.tree, domain=args.domain, state_dir=Path(args.state_dir),
                          api_key=args.api_key, budget=args.budget, turn_timeout=args.turn_timeout,
                          workers=args.workers)
    serve(config, args.host, args.port)
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    from ..server.app import ServerConfig, serve

    if not Path(args.transcript).is_file():
        raise EngineError(f"{args.transcript}: no such transcript file")
    serve(ServerConfig(tree=args.tree, transcript=Path(args.transcript), api_key=args.api_key), args.host, args.port)
    return 0


def _listen_args(p: argparse.ArgumentParser, port: int) -> None:
    p.add_argument("--host", default="127.0.0.1", help="address to bind (default 127.0.0.1; any other needs --api-key)")
    p.add_argument("--port", type=int, default=port, help=f"port (default {port})")
    p.add_argument("--api-key", default=os.environ.get("BT_ACTION_API_KEY"),
                   help="bearer token every request must carry (default: $BT_ACTION_API_KEY)")


def _model_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--model", default="embedded/smollm2",
                   help="litellm model string: embedded/smollm2 (default, offline), embedded/PATH.gguf, "
                        "gpt-4o-mini, ollama/llama3.2, openai/NAME with --api-base ...")
    p.add_argument("--api-base", help="base URL of an OpenAI-compatible server")
    p.add_argument("--api-key", help="the provider's API key (default: its usual variable, e.g. OPENAI_API_KEY; "
                                     "none needed for openai/NAME on a local --api-base)")
    p.add_argument("--timeout", type=float, default=60.0,
                   help="seconds per LLM call, retries of transient failures included (default 60)")
    cassette = p.add_mutually_exclusive_group()
    cassette.add_argument("--record", metavar="CASSETTE", help="record every LLM answer to this cassette "
                                                               "(eval: a folder, one cassette per tree)")
    cassette.add_argument("--replay", metavar="CASSETTE", help="answer from a recorded cassette (no model)")


def _turn_timeout_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--turn-timeout", type=float, default=300.0,
                   help="seconds of LLM calls one turn may take; past it the robot says it is too slow (default 300)")


def _scorers_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument("--scorers", choices=["auto", "llm"],
                   help="who decides the yes/no and KNOWNO nodes: auto (the fitted heads or the LLM, whichever "
                        "calibration found stronger; the default) or llm (the LLM alone, as in the paper)")


def _conversation_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--tree", default="bt_action_plus",
                   help="tree file or shipped tree name: bt_action_plus (default), bt_action (the paper's), baseline")
    p.add_argument("--domain", default=DEFAULT_DOMAIN, help=f"domain name or folder (default: {DEFAULT_DOMAIN})")
    _model_args(p)
    p.add_argument("--budget", type=int, default=12, help="most LLM calls per turn (default 12)")
    _turn_timeout_arg(p)
    _scorers_arg(p)
    p.add_argument("--trace", action="store_true", help="show each decision, its probability and the LLM cost")
    p.add_argument("--transcript", help="JSONL transcript file (default: transcripts/DATE-TREE.jsonl)")
    p.add_argument("--no-transcript", action="store_true", help="write no transcript")


def parser() -> argparse.ArgumentParser:
    top = argparse.ArgumentParser(
        prog="bt-action",
        description="Declarative behaviour trees that let a robot understand instructions with LLMs.",
        epilog="Run 'bt-action COMMAND --help' for a command's options.")
    sub = top.add_subparsers(dest="command", metavar="COMMAND", required=True)

    p = sub.add_parser("validate", help="check tree, prompt, domain and case files; print every error",
                       description="Check YAML files (tree, prompts, domain or cases, told apart by their top-level "
                                   "key) and print every error as FILE:LINE:COL: error: /pointer: message (hint). "
                                   "Exit 1 when any file has an error.")
    p.add_argument("files", nargs="+", metavar="FILE", help="YAML files to check, or domain folders (their "
                                                            "domain.yaml, cases.yaml and calibration.yaml)")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing for files without errors")
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser("render-diagram", help="draw a tree as DOT, SVG, PNG or ASCII",
                       description="Draw a tree with py_trees' shapes (selector octagon, sequence box, parallel "
                                   "parallelogram, decorator ellipse); LLM nodes are highlighted and labelled with "
                                   "their prompt; subtrees are clusters. SVG/PNG need graphviz's `dot`.")
    p.add_argument("tree", help="tree file or shipped tree name (bt_action_plus, bt_action, baseline)")
    p.add_argument("-o", "--output", help="output file; the suffix picks the format (.dot .svg .png .txt)")
    p.add_argument("--format", choices=["dot", "svg", "png", "ascii"], help="override the format")
    p.add_argument("--collapse-subtrees", action="store_true", help="draw each subtree use as one node")
    p.set_defaults(func=cmd_render)

    p = sub.add_parser("export", help="write a tree as BehaviorTree.CPP v4 XML that Groot2 opens",
                       description="Write a tree as a BehaviorTree.CPP v4 XML file: the root and each subtree as a "
                                   "<BehaviorTree>, and a <TreeNodesModel> with every node type's ports, so Groot2 "
                                   "can open and edit it (docs/authoring.md, 'Interchange with BehaviorTree.CPP "
                                   "and Groot2').")
    p.add_argument("tree", help="tree file or shipped tree name")
    p.add_argument("--format", choices=["btcpp"], default="btcpp", help="output format (default: btcpp)")
    p.add_argument("-o", "--output", help="XML file to write (default: standard output)")
    p.set_defaults(func=cmd_export)

    p = sub.add_parser("import", help="read a BehaviorTree.CPP v4 XML file into tree YAML",
                       description="Read a BehaviorTree.CPP v4 XML file (as `export` writes it, or edited in "
                                   "Groot2) into a bt-action tree YAML file; with -o the file written is then "
                                   "checked like `validate` does (prompt paths are relative to it).")
    p.add_argument("file", help="BehaviorTree.CPP v4 XML file")
    p.add_argument("--format", choices=["btcpp"], default="btcpp", help="input format (default: btcpp)")
    p.add_argument("-o", "--output", help="YAML file to write (default: standard output)")
    p.set_defaults(func=cmd_import)

    p = sub.add_parser("nodes", help="list every registered node type with its ports and parameters",
                       description="List the node types a tree may use (built-ins and installed plugins).")
    p.add_argument("type", nargs="*", help="only these types")
    p.add_argument("--json", action="store_true", help="machine-readable manifests")
    p.set_defaults(func=cmd_nodes)

    p = sub.add_parser("domains", help="list the domains --domain can name, with their sizes",
                       description="List every domain a name selects: the shipped ones, those in the folders of "
                                   "$BT_ACTION_DOMAIN_PATH (':'-separated, each holding domain folders) and those of "
                                   "installed packages (entry points 'bt_action.domains'), with title, source and "
                                   "counts of actions, items and tasks. Exit 1 when one does not load.")
    p.add_argument("--json", action="store_true", help="machine-readable list")
    p.set_defaults(func=cmd_domains)

    p = sub.add_parser("catalogue", help="print the catalogue text a model sees for a domain",
                       description="Print the domain's tasks, actions and items exactly as the prompts' "
                                   "{{ domain.catalogue }} renders them, to see what a model is told.")
    p.add_argument("--domain", default=DEFAULT_DOMAIN, help=f"domain name or folder (default: {DEFAULT_DOMAIN})")
    p.set_defaults(func=cmd_catalogue)

    p = sub.add_parser("schema", help="print a JSON Schema (tree, prompts, domain, cases)",
                       description="Print a shipped JSON Schema. The tree schema is generated from the node "
                                   "registry; --write refreshes the file under schemas/.")
    p.add_argument("name", choices=["tree", "prompts", "domain", "cases"])
    p.add_argument("--write", action="store_true", help="write it to schemas/NAME.schema.json")
    p.set_defaults(func=cmd_schema)

    p = sub.add_parser("check-plan", help="check a plan against a domain by simulating it; print problems per step",
                       description="Check a plan (the paper's JSON {\"sequence\": [{\"step\": \"1\", \"action\": "
                                   "\"name(args)\"}, ...]}, {\"steps\": [...]}, a list of calls, YAML of these, or "
                                   "one call per line) against a domain: actions, arguments and bounds, then the "
                                   "stock step by step and how the plan ends. Exit 1 when it is invalid.")
    p.add_argument("plan", help="plan file, or - for standard input")
    p.add_argument("--domain", default=DEFAULT_DOMAIN, help=f"domain name, folder or file (default: {DEFAULT_DOMAIN})")
    p.add_argument("--json", action="store_true", help="print {valid, steps, problems: [{step, action, "
                                                       "message, hint}]}")
    p.set_defaults(func=cmd_check_plan)

    p = sub.add_parser("chat", help="talk to the robot (embedded LLM by default, no API key needed)",
                       description="Talk to the robot through a tree. On a terminal: an interactive prompt with "
                                   "line editing; otherwise one user turn per input line, ending at end of input. "
                                   "Type 'exit' to leave.")
    _conversation_args(p)
    p.set_defaults(func=cmd_chat)

    p = sub.add_parser("run", help="play a scripted dialogue and print (or save) the replies",
                       description="Play the user turns of a YAML script (`turns: [...]`, optionally `tree:` and "
                                   "`domain:`) and print the robot's replies.")
    p.add_argument("--script", required=True, help="YAML file with `turns:`")
    p.add_argument("-o", "--output", help="write the replies (with traces) as JSON")
    _conversation_args(p)
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("calibrate", help="fit every yes/no threshold and KNOWNO's q-hat for a model",
                       description="Score the domain's labelled examples (domains/D/calibration.yaml) with a model, "
                                   "fit each yes/no node's threshold (max balanced accuracy, or a false-yes "
                                   "target) and KNOWNO's conformal q-hat on one part, report coverage, set size, "
                                   "help rate, accuracy and AUC with a bootstrap interval on the held-out part, "
                                   "and write domains/D/calibrated/MODEL.yaml, which sessions of that model load.")
    p.add_argument("--tree", default="bt_action",
                   help="tree whose prompts to calibrate (default: bt_action; bt_action_plus shares its prompts)")
    p.add_argument("--domain", default=DEFAULT_DOMAIN, help=f"domain name or folder (default: {DEFAULT_DOMAIN})")
    _model_args(p)
    p.add_argument("--epsilon", type=float, default=0.15, help="KNOWNO miscoverage level (default 0.15)")
    p.add_argument("--holdout", type=float, default=0.4, help="share of examples held out for the report")
    p.add_argument("--seed", type=int, default=0, help="seed of the calibration/held-out split")
    p.add_argument("--max-false-yes", type=float,
                   help="fit each threshold for at most this false-yes rate instead of balanced accuracy")
    p.add_argument("--data", help="labelled examples file (default: the domain's calibration.yaml)")
    p.add_argument("-o", "--output", help="calibration file to write (default: domains/D/calibrated/MODEL.yaml)")
    p.add_argument("--heads-only", action="store_true",
                   help="fit only the domain's heads (sentence encoder + classifiers, no LLM; seconds) and write "
                        "domains/D/calibrated/heads.yaml")
    p.add_argument("--prior", metavar="DOMAINS",
                   help="fit the cross-domain prior on these domains' data (comma-separated, or 'shipped'), "
                        "used by domains without heads of their own")
    p.set_defaults(func=cmd_calibrate)

    p = sub.add_parser("eval", help="run the domain's cases on trees and report accuracy, errors and cost",
                       description="Play every case (domains/D/cases.yaml) on each tree and report accuracy per "
                                   "category and overall, the paper's six error types, LLM calls, tokens and "
                                   "seconds per turn: a Markdown table (printed), report.json and report.png. "
                                   "--model oracle answers every node from the cases' labels (the tree's logic "
                                   "alone); --noise-sweep flips oracle answers with probability p.")
    p.add_argument("--tree", action="append", help="tree file or name; repeat to compare "
                                                   "(default: bt_action, bt_action_plus, baseline)")
    p.add_argument("--domain", default=DEFAULT_DOMAIN, help=f"domain name or folder (default: {DEFAULT_DOMAIN})")
    _model_args(p)
    p.add_argument("--cases", help="cases file (default: the domain's cases.yaml)")
    p.add_argument("--tag", action="append", help="only cases with this tag (repeatable)")
    p.add_argument("--jobs", type=int, default=1, help="cases run at once (remote providers; default 1)")
    p.add_argument("--budget", type=int, default=12, help="most LLM calls per turn (default 12)")
    _turn_timeout_arg(p)
    _scorers_arg(p)
    p.add_argument("-o", "--output", help="report folder (default: reports/DOMAIN)")
    p.add_argument("--min-accuracy", type=float, help="exit 1 when a tree's case accuracy is below this (0..1)")
    p.add_argument("--noise-sweep", action="store_true", help="also sweep oracle noise p = 0..0.3")
    p.add_argument("--repetitions", type=int, default=20, help="noise-sweep repetitions per p (default 20)")
    p.set_defaults(func=cmd_eval)

    p = sub.add_parser("serve", help="serve the robot over HTTP + WebSocket, with a live tree view at /",
                       description="An HTTP + WebSocket server (OpenAPI at /openapi.json): POST /sessions, then POST "
                                   "/sessions/ID/messages {\"text\": ...} returns the reply; the WebSocket "
                                   "/sessions/ID/events streams each tick. Sessions are kept in SQLite under "
                                   "--state-dir and survive a restart. The page at / chats beside the tree diagram.")
    p.add_argument("--tree", default="bt_action_plus", help="tree file or shipped tree name (default: bt_action_plus)")
    p.add_argument("--domain", default=DEFAULT_DOMAIN, help=f"domain name or folder (default: {DEFAULT_DOMAIN})")
    p.add_argument("--model", default="embedded/smollm2", help="litellm model string (default: embedded/smollm2)")
    p.add_argument("--api-base", help="base URL of an OpenAI-compatible server")
    p.add_argument("--provider-key", help="the model provider's API key (default: its usual variable)")
    p.add_argument("--timeout", type=float, default=60.0, help="seconds per LLM call (default 60)")
    cassette = p.add_mutually_exclusive_group()
    cassette.add_argument("--record", metavar="CASSETTE", help="record every LLM answer to this cassette")
    cassette.add_argument("--replay", metavar="CASSETTE", help="answer from a recorded cassette (no model)")
    p.add_argument("--budget", type=int, default=12, help="most LLM calls per turn (default 12)")
    _turn_timeout_arg(p)
    p.add_argument("--state-dir", default="transcripts/serve",
                   help="folder of the session store (sessions.sqlite3) and transcripts (default: transcripts/serve)")
    p.add_argument("--workers", type=int, default=4, help="turns run at once, in threads (default 4)")
    _listen_args(p, 8000)
    p.set_defaults(func=cmd_serve)

    p = sub.add_parser("view", help="open a saved transcript read-only in the tree view",
                       description="Serve the page of `bt-action serve` for a saved JSONL transcript (chat, run, "
                                   "eval or serve): the conversation, the diagram coloured per tick and a timeline.")
    p.add_argument("transcript", help="a JSONL transcript file")
    p.add_argument("--tree", help="tree file or name to draw (default: the tree the transcript names)")
    _listen_args(p, 8001)
    p.set_defaults(func=cmd_view)
    return top


def _run(args: argparse.Namespace) -> int:
    """The command, with the engine's own warnings (a cassette repaired) printed as notes."""
    import warnings

    from ..llm.replay import CassetteWarning

    with warnings.catch_warnings():
        default = warnings.showwarning
        warnings.showwarning = lambda message, category, *rest: print(f"note: {message}", file=sys.stderr) \
            if issubclass(category, CassetteWarning) else default(message, category, *rest)
        warnings.simplefilter("always", CassetteWarning)
        code = args.func(args)
    sys.stdout.flush()  # a closed pipe shows here, not at exit
    return code


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return _run(args)
    except BrokenPipeError:  # `bt-action ... | head`: the reader left; stop quietly, as a tool killed by SIGPIPE
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # so the exit flush does not fail too
        return 141
    except ConfigErrors as exc:
        _print_errors(exc.errors)
        return 1
    except EngineError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
