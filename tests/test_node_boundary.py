"""What a node may reach: a typed ``Runtime`` (conversation, calibration, services), never the ``Session``;
calibration asks a node through ``Session.probe``."""

from pathlib import Path

import pytest

from engine.config.build import build
from engine.config.load import load_tree
from engine.domain import load_domain
from engine.errors import NodeExecutionError
from engine.llm.scripted import ScriptedLLM
from engine.nodes.base import EngineBehaviour
from engine.registry import default_registry
from engine.runtime.context import Conversation
from engine.runtime.session import Session, resolve_tree


@pytest.fixture
def session():
    with Session("bt_action", "kitchen", ScriptedLLM({}), calibration=None) as s:
        yield s


def test_runtime_has_no_public_session(session):
    runtime = session.runtime
    assert not hasattr(runtime, "session")
    public = {name: value for name, value in vars(runtime).items() if not name.startswith("_")}
    assert not any(isinstance(value, Session) for value in public.values())
    assert all(node.runtime is runtime for node in session.nodes().values() if isinstance(node, EngineBehaviour))


def test_nodes_see_a_typed_conversation_and_the_calibration(session):
    session.situate([("user", "make me breakfast"), ("robot", "Did you mean the pancakes?")], "yes")
    conversation = session.runtime.conversation()
    assert isinstance(conversation, Conversation)
    assert conversation.user_input == "yes" and conversation.previous_robot == "Did you mean the pancakes?"
    assert [m.role for m in conversation.history] == ["robot", "user", "robot", "user"]
    assert session.runtime.calibration is session.scorers.calibration


def test_a_node_ticked_before_setup_says_so():
    built = build(load_tree(resolve_tree("bt_action"), default_registry()), default_registry())
    node = next(n for n in built.behaviours.values() if isinstance(n, EngineBehaviour))
    with pytest.raises(NodeExecutionError, match="setup"):
        node.runtime  # noqa: B018


def test_probe_situates_one_question_and_restores_the_session(session):
    path = next(p for p, n in session.nodes().items() if getattr(n, "params", {}).get("prompt") == "known_task")
    before = list(session.history), session.gateway.budget, session.gateway.require_logprobs
    with session.probe(path, "pancakes please", [("user", "hello"), ("robot", "Hi!")]) as node:
        assert node is session.nodes()[path]
        assert node.runtime.conversation().user_input == "pancakes please"
        assert [m.content for m in node.runtime.conversation().history][1:] == ["hello", "Hi!", "pancakes please"]
        assert session.gateway.require_logprobs and session.gateway.budget > 10 ** 6
    assert (session.history, session.gateway.budget, session.gateway.require_logprobs) == before


def _plugin_registry(answers):
    """A registry with a plugin ``plugin_check``: an ``llm_check`` under another name, answering ``answers``."""
    from engine.nodes.base import leaf
    from engine.nodes.llm import LLMCheck

    m = LLMCheck.manifest
    registry = default_registry()

    @leaf("plugin_check", "condition", "A plugin's yes/no check.", params=m.params, required=m.required,
          ports=m.ports, prompt_params=m.prompt_params, template_vars=m.template_vars, llm=True, answers=answers)
    class PluginCheck(LLMCheck):
        """A plugin node."""

    registry.register(PluginCheck.manifest)
    return registry


def _plugin_tree(tmp_path):
    tree = tmp_path / "t.yaml"
    tree.write_text(open("trees/bt_action.yaml").read().replace(
        "{type: llm_check, name: is ambiguous,", "{type: plugin_check, name: is ambiguous,"
    ).replace("prompts: prompts/bt_action.yaml", "prompts: " + str(Path("trees/prompts/bt_action.yaml").resolve())))
    return tree


@pytest.mark.parametrize("answers", ["yes_no", None])
def test_a_plugin_yes_no_node_is_a_calibration_target(tmp_path, answers):
    from engine.evaluation.fit_llm import targets

    with Session(_plugin_tree(tmp_path), "kitchen", ScriptedLLM({}), registry=_plugin_registry(answers),
                 calibration=None) as session:
        found = {t.prompt: t for t in targets(session)}
    if answers == "yes_no":
        assert found["ambiguity"].kind == "yes_no" and found["ambiguity"].path.endswith("is_ambiguous")
        assert found["ambiguity"].yes_means == ("ambiguous",)
    else:
        assert "ambiguity" not in found
    assert found["task_options"].kind == "knowno"


def test_the_oracle_answers_a_plugin_node_by_its_manifest(tmp_path):
    from engine.evaluation import oracle

    registry = _plugin_registry("yes_no")
    tree = load_tree(_plugin_tree(tmp_path), registry)
    llm = oracle.OracleLLM(tree, load_domain("kitchen"), registry=registry)
    path = next(p for p, n in llm.nodes.items() if n.spec.type == "plugin_check")
    case = type("Case", (), {"id": "c"})()
    turn = type("Turn", (), {"user": "I'm hungry", "labels": {},
                             "expect": type("Expect", (), {"category": "ambiguous", "reason_mentions": []})()})()
    llm.begin_turn(case, turn)
    assert llm.raw(path, [{"role": "user", "content": "?"}], max_tokens=5).text.startswith("yes")


def test_a_manifest_with_an_unknown_answer_kind_is_refused():
    from engine.errors import RegistrationError

    with pytest.raises(RegistrationError, match="answers must be one of"):
        _plugin_registry("maybe")


# -- one load pipeline: every file kind reports a schema error at FILE:LINE:COL with its YAML path ----------

BAD_FILES = {
    "domain": ("domain.yaml", "domain: broken\npersona:\n  name: 7\n"),
    "cases": ("cases.yaml", "cases:\n  - id: a\n    turns: 5\n"),
    "calibration": ("calibration.yaml", "examples:\n  - id: a\n    user: 5\n"),
}


@pytest.mark.parametrize("kind", sorted(BAD_FILES))
def test_the_shared_pipeline_locates_a_schema_error_for_each_file_kind(tmp_path, kind):
    import re

    from engine.errors import ConfigErrors
    from engine.evaluation.cases import load_cases
    from engine.evaluation.fit_llm import load_examples

    name, text = BAD_FILES[kind]
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    kitchen = load_domain("kitchen")
    load = {"domain": lambda: load_domain(path), "cases": lambda: load_cases(kitchen, path),
            "calibration": lambda: load_examples(kitchen, path)}[kind]
    with pytest.raises(ConfigErrors) as info:
        load()
    first = str(list(info.value)[0])
    assert re.match(rf"{re.escape(str(path))}:\d+:\d+: error: /\S*", first), first
    assert all(e.line and e.file == str(path) for e in info.value)


def test_the_pipeline_checks_only_a_schema_valid_document(tmp_path):
    from engine.config.pipeline import load_document
    from engine.errors import ConfigErrors

    path = tmp_path / "cases.yaml"
    path.write_text("cases:\n  - id: a\n    turns: 5\n", encoding="utf-8")
    checked = []
    with pytest.raises(ConfigErrors):
        load_document(path, "cases", lambda doc: doc, check=lambda doc: checked.append(doc) or [])
    assert checked == []
