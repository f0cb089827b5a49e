"""Files a user may point the loaders at by mistake or on purpose: special files, files over the size
limit, other people's files (never echoed), damaged cassettes; and the command line's rough edges."""

import json
import os
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

from engine.cli import main
from engine.config.load import check_file
from engine.config.source import MAX_FILE_BYTES, read_bytes
from engine.errors import ConfigErrors
from engine.llm.replay import CassetteError, CassetteWarning, RecordingLLM, ReplayLLM, load_cassette
from engine.llm.scripted import ScriptedLLM

CASSETTE = Path("tests/cassettes/chat_embedded.json")


def _only_error(path) -> str:
    errors = check_file(path)
    assert len(errors) == 1
    return str(errors[0])


@pytest.fixture
def fifo(tmp_path):
    path = tmp_path / "fifo.yaml"
    os.mkfifo(path)
    return path


@pytest.mark.parametrize("special, kind", [("/dev/zero", "a character device"),
                                           ("/dev/urandom", "a character device")])
def test_devices_and_symlinks_to_them_are_refused_without_reading(tmp_path, special, kind):
    link = tmp_path / "link.yaml"
    link.symlink_to(special)
    for path in (special, link):
        assert _only_error(path) == f"{path}: error: /: cannot read file: it is {kind} (give the path of a " \
                                    "regular file)"


def test_a_fifo_is_refused_never_waited_on(fifo):
    assert "cannot read file: it is a FIFO" in _only_error(fifo)  # no writer: reading it would block forever
    result = subprocess.run([sys.executable, "-m", "engine", "check-plan", str(fifo)], capture_output=True,
                            text=True, timeout=60)
    assert result.returncode == 2 and "it is a FIFO" in result.stderr and "Traceback" not in result.stderr


def test_the_size_limit_is_checked_reading_at_most_one_byte_more(tmp_path):
    big = tmp_path / "big.yaml"
    with big.open("wb") as file:
        file.truncate(8 << 30)  # 8 GiB, sparse: reading it whole would exhaust memory
    assert _only_error(big) == f"{big}: error: /: file is larger than {MAX_FILE_BYTES:,} bytes (split it into " \
                               "smaller files)"
    exact = tmp_path / "exact.yaml"
    exact.write_bytes(b"#" * MAX_FILE_BYTES)
    assert len(read_bytes(exact)) == MAX_FILE_BYTES


def test_another_file_is_never_echoed(tmp_path, capsys):
    secret = tmp_path / "secret.yaml"
    secret.write_text("root:x:0:0:the secret line\n", encoding="utf-8")
    (tmp_path / "t.yaml").write_text("tree: t\nprompts: secret.yaml\nroot: {type: say, text: hi}\n")
    for argv in (["check-plan", "--domain", str(secret), "-"], ["validate", str(tmp_path / "t.yaml")],
                 ["check-plan", "--domain", "/etc/passwd", "-"]):
        assert main(argv) == 1
        out = capsys.readouterr()
        assert "the secret line" not in out.err + out.out and "root:x" not in out.err + out.out, out.err


def test_validate_takes_a_domain_folder(capsys):
    assert main(["validate", "domains/kitchen/", "domains/barista"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert out == [f"domains/{d}/{f}.yaml: ok" for d in ("kitchen", "barista")
                   for f in ("domain", "cases", "calibration")]
    assert main(["validate", "trees/"]) == 1
    assert "trees: error: /: a folder without domain.yaml (validate takes YAML files, or domain folders)" \
           in capsys.readouterr().err


def test_render_diagram_takes_a_shipped_tree_name(capsys):
    assert main(["render-diagram", "bt_action_plus", "--format", "ascii"]) == 0
    assert capsys.readouterr().out == (main(["render-diagram", "trees/bt_action_plus.yaml", "--format", "ascii"])
                                       or capsys.readouterr().out)


def test_a_closed_pipe_ends_quietly():
    code = "import sys, os; r, w = os.pipe(); os.close(r); os.dup2(w, 1); from engine.cli import main; " \
           "sys.exit(main(['domains', '--json']))"
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert (result.returncode, result.stderr) == (141, "")


@pytest.mark.parametrize("content, message", [
    ("", "is not valid JSON (Expecting value at line 1, column 1): cut short?"),
    ('{\n "model": "m",\n "recordings": {\n  "a#1": {"text": "y', "is not valid JSON"),
    ("[1, 2]", "is not a cassette: expected a JSON object with a 'recordings' object"),
    ('{"model": "m"}', "is not a cassette"),
    ('{"recordings": {"a#1": "yes"}}', "recording 'a#1' is not an answer"),
    ('{"recordings": {"a#1": {"text": "yes", "rm -rf": 1}}}', "recording 'a#1' is not an answer"),
    (b"\xff{}", "is not UTF-8 text"),
])
def test_a_damaged_cassette_is_one_clear_error(tmp_path, content, message):
    path = tmp_path / "c.json"
    path.write_bytes(content if isinstance(content, bytes) else content.encode("utf-8"))
    with pytest.raises(CassetteError, match=message.replace("(", r"\(").replace(")", r"\)").replace("?", r"\?")):
        ReplayLLM(path)


def test_chat_replay_of_a_truncated_cassette_prints_one_line(tmp_path):
    path = tmp_path / "c.json"
    path.write_text(CASSETTE.read_text(encoding="utf-8")[:3000], encoding="utf-8")
    result = subprocess.run([sys.executable, "-m", "engine", "chat", "--replay", str(path), "--no-transcript"],
                            input="hello\n", capture_output=True, text=True, timeout=120)
    assert result.returncode == 2 and result.stderr.count("\n") == 1, result.stderr
    assert result.stderr.startswith(f"error: cassette {path} is not valid JSON")


def test_record_resumes_onto_a_truncated_cassette_keeping_what_parses(tmp_path):
    full = json.loads(CASSETTE.read_text(encoding="utf-8"))
    path = tmp_path / "c.json"
    path.write_text(CASSETTE.read_text(encoding="utf-8")[:5000], encoding="utf-8")
    with pytest.warns(CassetteWarning, match=r"was cut short .*: kept (\d+) recordings"):
        recorder = RecordingLLM(ScriptedLLM({}, default="no"), path)
    kept = recorder.data["recordings"]
    assert 0 < len(kept) < len(full["recordings"])
    assert all(full["recordings"][key] == value for key, value in kept.items())
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert load_cassette(path)["recordings"] == kept  # saved whole again
    assert not list(tmp_path.glob("*.partial"))


def test_a_cassette_that_is_not_a_file_is_refused(fifo):
    with pytest.raises(CassetteError, match="it is a FIFO"):
        ReplayLLM(fifo)
    with pytest.raises(CassetteError, match="it is a FIFO"):
        RecordingLLM(ScriptedLLM({}), fifo)
