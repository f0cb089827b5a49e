"""What a node may reach: a typed ``Runtime`` (conversation, calibration, services), never the ``Session``;
calibration asks a node through ``Session.probe``."""

import pytest

from engine.config.build import build
from engine.config.load import load_tree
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
