"""``validate``, ``render-diagram``, ``export``, ``import``, ``nodes``, ``catalogue``, ``domains``, ``schema``,
``check-plan``: the commands that read a tree, a domain or a plan and print what they find."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any
from pathlib import Path

from ..errors import ConfigErrors, EngineError


def print_errors(errors) -> None:
    """Print each error to stderr, then how many of them are errors."""
    for error in errors:
        print(error, file=sys.stderr)
    count = sum(1 for e in errors if e.severity == "error")
    print(f"{count} error{'s' if count != 1 else ''}", file=sys.stderr)


def cmd_validate(args: argparse.Namespace) -> int:
    """``bt-action validate``: check each file (or domain folder's files) and print every error; 1 if any."""
    from ..config.load import check_file, files_to_check

    errors = []
    for path in (file for given in args.files for file in files_to_check(given)):
        found = check_file(path)
        errors += found
        if not any(e.severity == "error" for e in found) and not args.quiet:
            print(f"{path}: ok")
    if errors:
        print_errors(errors)
    return 1 if any(e.severity == "error" for e in errors) else 0


def cmd_render(args: argparse.Namespace) -> int:
    """``bt-action render-diagram``: draw a tree as DOT or ASCII on stdout, or to a file in any format."""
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
        print_errors(errors)
    return 1 if any(e.severity == "error" for e in errors) else 0


def cmd_nodes(args: argparse.Namespace) -> int:
    """``bt-action nodes``: list the node types with their parameters and ports (or as JSON)."""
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
    """Print the catalogue text of a domain exactly as prompts receive it (``{{ domain.catalogue }}``), or, for
    ``--request``, as they receive it for that message (its shortlist)."""
    from ..domain import load_domain

    domain = load_domain(args.domain)
    if not getattr(args, "request", None):
        print(domain.catalogue())
        return 0
    from ..domain.catalogue import template_view
    from ..runtime.retrieval import retrieve

    k = None
    try:
        from ..semantic.store import HeadSet, heads_path

        if domain.path and heads_path(domain.path).is_file():
            k = HeadSet.load(heads_path(domain.path)).shortlist.get("k")
    except (ImportError, ValueError):  # no semantic layer, or a damaged heads file: the default k
        k = None
    retrieved = retrieve(domain, args.request, k=k)
    print(template_view(domain, domain.template_context(), retrieved.tasks)["catalogue"])
    print(f"\n(shortlist: {'every task' if retrieved.whole else f'{len(retrieved.tasks)} of {retrieved.total}'}, "
          f"{retrieved.source})", file=sys.stderr)
    return 0


def cmd_domains(args: argparse.Namespace) -> int:
    """``bt-action domains``: list the domains found, where from, and their size or errors."""
    from ..domain import find_domains, load_domain

    rows: list[dict[str, Any]] = []
    for name, found in find_domains().items():
        row: dict[str, Any] = {"name": name, "title": None, "source": found.source, "path": str(found.path),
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
        table: list[tuple[str, ...]] = [("NAME", "TITLE", "SOURCE", "ACTIONS", "ITEMS", "TASKS", "PATH")]
        table += [(r["name"], r["title"] or f"(invalid: {len(r['errors'])} errors)", r["source"],
                   *(str(r[k]) if r[k] is not None else "-" for k in ("actions", "items", "tasks")), r["path"])
                  for r in rows]
        widths = [max(map(len, column)) for column in zip(*table)][:-1]  # the path, last, is not padded
        for line in table:
            cells = [c.rjust(w) if i in (3, 4, 5) else c.ljust(w) for i, (c, w) in enumerate(zip(line, widths))]
            print("  ".join([*cells, line[-1]]))
    return 1 if any("errors" in r for r in rows) else 0


def cmd_schema(args: argparse.Namespace) -> int:
    """``bt-action schema``: print a JSON Schema (the tree's generated from the registry), or write it."""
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
    """``bt-action check-plan``: check a plan file (or stdin) against a domain and print its problems."""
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
