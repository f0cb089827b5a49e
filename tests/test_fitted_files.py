"""Fitted files are loaded checked: a damaged per-model calibration or heads file (seeded mutations of the
shipped ones) makes a session warn and decide without it, never raise."""

import random
import shutil
from pathlib import Path

import pytest
from benchmarks.file_mutations import mutate

from engine.llm.base import LLMError
from engine.llm.scripted import ScriptedLLM
from engine.runtime.session import Session

pytest.importorskip("wordllama")
FITTED = ["calibrated/embedded--smollm2.yaml", "calibrated/heads.yaml"]


class Model(ScriptedLLM):
    scorers = "auto"
    model = "embedded/smollm2"  # the model the shipped calibration is for

    def __init__(self):
        super().__init__({}, default=LLMError("provider", "no LLM in this test"))


@pytest.mark.parametrize("fitted", FITTED)
def test_damaged_fitted_files_never_break_a_session(fitted, tmp_path):
    folder = tmp_path / "barista"
    shutil.copytree(Path("domains/barista"), folder)
    original = (folder / fitted).read_text(encoding="utf-8")
    rng = random.Random(7)
    warned = 0
    for _ in range(40):
        (folder / fitted).write_bytes(mutate(rng, original))
        with Session("bt_action_plus", folder / "domain.yaml", Model()) as session:
            warned += any("invalid" in w for w in session.warnings)
            reply = session.send("A flat white, please.")
        assert reply.text and (reply.error is None or reply.error.startswith("provider"))
    assert warned >= 12, "most mutations damage the file, and each damaged file is reported"
