"""``serve`` and ``view``: the robot over HTTP and WebSocket, and a saved transcript in the tree view."""

from __future__ import annotations

import argparse
from pathlib import Path

from ..errors import EngineError
from .chat import backend_for


def cmd_serve(args: argparse.Namespace) -> int:
    """``bt-action serve``: the HTTP API and page over live sessions."""
    from ..server.app import ServerConfig, serve

    backend = backend_for(argparse.Namespace(**{**vars(args), "api_key": args.provider_key}))
    config = ServerConfig(backend=backend, tree=args.tree, domain=args.domain, state_dir=Path(args.state_dir),
                          api_key=args.api_key, budget=args.budget, turn_timeout=args.turn_timeout,
                          workers=args.workers)
    serve(config, args.host, args.port)
    return 0


def cmd_view(args: argparse.Namespace) -> int:
    """``bt-action view``: the page over a recorded transcript."""
    from ..server.app import ServerConfig, serve

    if not Path(args.transcript).is_file():
        raise EngineError(f"{args.transcript}: no such transcript file")
    serve(ServerConfig(tree=args.tree, transcript=Path(args.transcript), api_key=args.api_key), args.host, args.port)
    return 0
