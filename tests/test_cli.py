"""The command line: exit codes, output, and that the offline commands never import litellm."""

import subprocess
import sys

import pytest

from engine.cli import main


def run(*args):
    return subprocess.run([sys.executable, "-m", "engine", *args], capture_output=True, text=True, timeout=120)


def test_validate_ok_and_error_exit_codes(capsys):
    assert main(["validate", "trees/bt_action.yaml", "trees/baseline.yaml", "domains/kitchen/domain.yaml"]) == 0
    assert "trees/bt_action.yaml: ok" in capsys.readouterr().out
    assert main(["validate", "tests/cases/invalid/tree_unknown_type.yaml"]) == 1
    err = capsys.readouterr().err
    assert "tests/cases/invalid/tree_unknown_type.yaml:8:14: error: /root/children/0/type: unknown node type " \
           "'llm_chek' (did you mean 'llm_check'?)" in err
    assert err.rstrip().endswith("2 errors")


@pytest.mark.parametrize("command", [
    ["validate", "trees/bt_action.yaml"],
    ["render-diagram", "trees/bt_action.yaml", "--format", "ascii"],
    ["render-diagram", "trees/bt_action.yaml"],
])
def test_offline_commands_do_not_import_litellm(command):
    code = ("import sys; from engine.cli import main; rc = main(%r); "
            "assert 'litellm' not in sys.modules, 'litellm imported'; "
            "assert 'llama_cpp' not in sys.modules, 'llama_cpp imported'; sys.exit(rc)" % (command,))
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr


def test_help_for_every_subcommand():
    top = run("--help")
    assert top.returncode == 0
    for command in ("validate", "render-diagram", "nodes", "schema"):
        assert command in top.stdout
        sub = run(command, "--help")
        assert sub.returncode == 0 and len(sub.stdout.splitlines()) > 4, command


def test_nodes_lists_every_type_with_ports(capsys):
    assert main(["nodes"]) == 0
    out = capsys.readouterr().out
    for type_name in ("sequence", "retry", "llm_check", "knowno", "validate_plan", "subtree"):
        assert f"\n{type_name}  (" in "\n" + out
    assert "- output: port out" in out


def test_nodes_json_is_machine_readable(capsys):
    import json

    assert main(["nodes", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert {"type", "kind", "params", "ports"} <= set(data[0])


def test_schema_prints_valid_json(capsys):
    import json

    assert main(["schema", "domain"]) == 0
    assert json.loads(capsys.readouterr().out)["$id"].endswith("domain.schema.json")


def test_every_shipped_yaml_starts_with_a_schema_modeline():
    from pathlib import Path

    files = [*Path("trees").rglob("*.yaml"), *Path("domains").rglob("*.yaml")]
    # written by `bt-action calibrate` (a domain's fits, and `--prior`'s cross-domain heads), not by hand
    files = [f for f in files if "calibrated" not in f.parts and f.name != "prior-heads.yaml"]
    assert files
    for path in files:
        first = path.read_text(encoding="utf-8").splitlines()[0]
        assert first.startswith("# yaml-language-server: $schema="), path
        schema = (path.parent / first.split("$schema=", 1)[1]).resolve()
        assert schema.is_file(), f"{path}: modeline points at {schema}"


def test_importing_the_embedded_provider_pins_litellms_cost_map_first():
    code = ("import os; os.environ.pop('LITELLM_LOCAL_MODEL_COST_MAP', None); import engine.llm.base; "
            "assert os.environ['LITELLM_LOCAL_MODEL_COST_MAP'] == 'True'")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr


def test_catalogue_prints_what_the_prompts_see(capsys):
    from engine.cli import main
    from engine.domain import load_domain

    assert main(["catalogue", "--domain", "barista"]) == 0
    out = capsys.readouterr().out
    assert out == load_domain("barista").catalogue() + "\n"
    assert out.startswith("Known tasks:") and "Actions:" in out and "Items:" in out
