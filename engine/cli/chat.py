"""``chat`` and ``run``: a conversation with the robot, typed or scripted; the back end the model options
name (also used by ``calibrate``, ``eval`` and ``serve``)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..errors import EngineError


def backend_for(args: argparse.Namespace):
    """The LLM back end the flags ask for: a model string, optionally recorded to or replayed from a cassette."""
    from ..llm.replay import RecordingLLM, ReplayLLM

    if args.replay:
        return ReplayLLM(args.replay)
    from ..llm.provider import LiteLLM

    backend = LiteLLM(args.model, api_base=args.api_base, api_key=args.api_key, timeout=args.timeout)
    return RecordingLLM(backend, args.record) if args.record else backend


def _session(args: argparse.Namespace, transcript: str | None, backend=None):
    from ..runtime.session import Session

    return Session(args.tree, args.domain, backend or backend_for(args), transcript=transcript, budget=args.budget,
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

        session: PromptSession[str] = PromptSession()
        while True:
            try:
                yield session.prompt(prompt)
            except EOFError:
                return
    else:
        for line in sys.stdin:
            yield line.rstrip("\n")


def cmd_chat(args: argparse.Namespace) -> int:
    """``bt-action chat``: talk to the robot on the terminal, one line a turn, until exit or end of input."""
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
    """``bt-action run``: play a script's user turns through a session and print the dialogue."""
    from ..config.source import read

    from ..evaluation.cases import script_case
    from ..evaluation.evaluate import play_turn

    script = read(args.script).data or {}
    turns = script.get("turns") if isinstance(script, dict) else script
    if not isinstance(turns, list):
        raise EngineError(f"{args.script}: expected `turns:` as a list of user messages")
    try:
        case = script_case(Path(args.script).stem, turns)
    except ValueError as exc:
        raise EngineError(f"{args.script}: {exc}") from None
    args.tree = script.get("tree", args.tree) if isinstance(script, dict) else args.tree
    args.domain = script.get("domain", args.domain) if isinstance(script, dict) else args.domain
    backend = _oracle(args, case) if args.model == "oracle" else backend_for(args)
    session = _session(args, _default_transcript(args), backend)
    name = session.domain.persona.name
    replies = []
    with session:
        print(f"{name}: {session.greeting}")
        for turn in case.turns:
            print(f"you: {turn.user}")
            reply = play_turn(session, backend, case, turn)
            _show(reply, name, args.trace)
            replies.append({"user": turn.user, **reply.as_dict()})
    for _, node, text in getattr(backend, "unlabelled", []):
        print(f"oracle: node {node} has no label for {text!r} (answered no)", file=sys.stderr)
    if args.output:
        Path(args.output).write_text(json.dumps(replies, indent=2, default=str) + "\n", encoding="utf-8")
    return 0


def _oracle(args: argparse.Namespace, case):
    """``run --model oracle``: the evaluation's oracle, which answers each node from the turn's ``expect:``."""
    from ..config.load import load_tree
    from ..domain import load_domain
    from ..evaluation.oracle import OracleLLM
    from ..runtime.session import resolve_tree

    unlabelled = [i for i, t in enumerate(case.turns, 1) if not t.expect.category and not t.labels]
    if unlabelled:
        raise EngineError(f"{args.script}: --model oracle answers every node from the turn's expected category, "
                          f"and turn{'s' if len(unlabelled) > 1 else ''} {', '.join(map(str, unlabelled))} "
                          f"give{'' if len(unlabelled) > 1 else 's'} none: write each turn as `- user: ...` with "
                          f"`expect: {{category: clear|ambiguous|modification|infeasible|fallback}}` (and, as in "
                          f"cases.yaml, `task:`/`executes:`/`offers:`/`plan:` where the oracle must name a task "
                          f"or write a plan, and `labels: {{user_agrees: true}}` on an answer to a proposal)")
    args.tree = load_tree(resolve_tree(args.tree))
    args.domain = load_domain(args.domain)
    return OracleLLM(args.tree, args.domain)
