"""The ``bt-action`` command line: thin wrappers over the engine's modules. This module holds ``main`` and the
parser; each group of commands is a module of its own (``files``, ``chat``, ``evaluation``, ``serve``).

Heavy imports (litellm, llama.cpp, rich) happen inside the commands that need them, so ``validate``
and ``render-diagram`` start fast and work offline.
"""

from __future__ import annotations

import argparse
import os
import sys

from ..config.resources import DEFAULT_DOMAIN
from ..errors import ConfigErrors, EngineError
from .chat import cmd_chat, cmd_run
from .evaluation import cmd_calibrate, cmd_eval
from .files import (cmd_catalogue, cmd_check_plan, cmd_domains, cmd_export, cmd_import, cmd_nodes, cmd_render,
                    cmd_schema, cmd_validate, print_errors)
from .serve import cmd_serve, cmd_view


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
    """The ``bt-action`` argument parser: every command, its options and help."""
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
                                   "{{ domain.catalogue }} renders them, to see what a model is told; with "
                                   "--request, the shortlist a model is shown for that message.")
    p.add_argument("--domain", default=DEFAULT_DOMAIN, help=f"domain name or folder (default: {DEFAULT_DOMAIN})")
    p.add_argument("--request", metavar="TEXT",
                   help="a user message: print the catalogue cut to its shortlist (the k likeliest tasks)")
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
                                   "`domain:`) and print the robot's replies. A turn is a user message, or "
                                   "`{user, expect, labels}` as a turn of cases.yaml; --model oracle answers every "
                                   "node from those labels, so it needs each turn's `expect: {category: ...}`.")
    p.add_argument("--script", required=True, help="YAML file with `turns:` (messages, or `user:` + `expect:`)")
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
    """Run ``bt-action`` with ``argv`` (default: the process's); the exit status (1 file errors, 2 other errors)."""
    args = parser().parse_args(argv)
    try:
        return _run(args)
    except BrokenPipeError:  # `bt-action ... | head`: the reader left; stop quietly, as a tool killed by SIGPIPE
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())  # so the exit flush does not fail too
        return 141
    except ConfigErrors as exc:
        print_errors(exc.errors)
        return 1
    except EngineError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
