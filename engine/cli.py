"""The ``bt-action`` command line: thin wrappers over the engine's modules.

Heavy imports (litellm, llama.cpp, rich) happen inside the commands that need them, so ``validate``
and ``render-diagram`` start fast and work offline.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .errors import ConfigErrors, EngineError


def _print_errors(errors) -> None:
    for error in errors:
        print(error, file=sys.stderr)
    count = sum(1 for e in errors if e.severity == "error")
    print(f"{count} error{'s' if count != 1 else ''}", file=sys.stderr)


def cmd_validate(args: argparse.Namespace) -> int:
    from .load import check_file

    errors = []
    for path in args.files:
        found = check_file(path)
        errors += found
        if not found and not args.quiet:
            print(f"{path}: ok")
    if errors:
        _print_errors(errors)
        return 1
    return 0


def cmd_render(args: argparse.Namespace) -> int:
    from . import render
    from .load import load_tree
    from .registry import default_registry

    registry = default_registry()
    tree = load_tree(args.tree, registry)
    if args.format == "ascii" and args.output is None:
        print(render.to_ascii(tree, registry, collapse_subtrees=args.collapse_subtrees))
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


def cmd_nodes(args: argparse.Namespace) -> int:
    from .registry import default_registry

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


def cmd_schema(args: argparse.Namespace) -> int:
    from . import schema
    from .registry import default_registry

    data = schema.tree_schema(default_registry(plugins=False)) if args.name == "tree" else schema.load_schema(args.name)
    text = json.dumps(data, indent=2, ensure_ascii=False) + "\n"
    if args.write:
        from .resources import schemas_dir
        (schemas_dir() / f"{args.name}.schema.json").write_text(text, encoding="utf-8")
        print(f"wrote schemas/{args.name}.schema.json")
    else:
        sys.stdout.write(text)
    return 0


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
    p.add_argument("files", nargs="+", metavar="FILE", help="YAML files to check")
    p.add_argument("-q", "--quiet", action="store_true", help="print nothing for files without errors")
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser("render-diagram", help="draw a tree as DOT, SVG, PNG or ASCII",
                       description="Draw a tree with py_trees' shapes (selector octagon, sequence box, parallel "
                                   "parallelogram, decorator ellipse); LLM nodes are highlighted and labelled with "
                                   "their prompt; subtrees are clusters. SVG/PNG need graphviz's `dot`.")
    p.add_argument("tree", help="tree YAML file")
    p.add_argument("-o", "--output", help="output file; the suffix picks the format (.dot .svg .png .txt)")
    p.add_argument("--format", choices=["dot", "svg", "png", "ascii"], help="override the format")
    p.add_argument("--collapse-subtrees", action="store_true", help="draw each subtree use as one node")
    p.set_defaults(func=cmd_render)

    p = sub.add_parser("nodes", help="list every registered node type with its ports and parameters",
                       description="List the node types a tree may use (built-ins and installed plugins).")
    p.add_argument("type", nargs="*", help="only these types")
    p.add_argument("--json", action="store_true", help="machine-readable manifests")
    p.set_defaults(func=cmd_nodes)

    p = sub.add_parser("schema", help="print a JSON Schema (tree, prompts, domain, cases)",
                       description="Print a shipped JSON Schema. The tree schema is generated from the node "
                                   "registry; --write refreshes the file under schemas/.")
    p.add_argument("name", choices=["tree", "prompts", "domain", "cases"])
    p.add_argument("--write", action="store_true", help="write it to schemas/NAME.schema.json")
    p.set_defaults(func=cmd_schema)
    return top


def main(argv: list[str] | None = None) -> int:
    args = parser().parse_args(argv)
    try:
        return args.func(args)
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
