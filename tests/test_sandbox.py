"""Authored templates run in Jinja's sandbox: a reach into Python internals is refused at load when it is
written out, and at render (nothing runs) when it is built at run time."""

import os

import pytest

from engine.config.load import check_file
from engine.config.prompts import TemplateRefused, environment, render, variables
from engine.llm.scripted import ScriptedLLM
from engine.runtime.session import Session

PAYLOADS = [
    "{{ ''.__class__.__mro__[1].__subclasses__() }}",
    "{{ cycler.__init__.__globals__.os.popen('id').read() }}",
    "{{ joiner.__init__.__globals__['os'] }}",
    "{{ self.__init__.__globals__ }}",
    "{{ lipsum|attr('__globals__') }}",
    "{{ namespace['__init__'] }}",
]
BUILT_AT_RUN_TIME = [
    "{{ lipsum|attr('__glo' ~ 'bals__') }}",             # the name is computed: only the sandbox sees it
    "{{ 'x' * 1000000000 }}",                           # a 1 GB string
    "{{ range(1000000000)|list }}",                     # over the sandbox's range limit
    "{{ 2 ** 100000000 }}",                             # minutes of CPU
    "{{ user_input.split().append('x') }}",             # a mutating method
]


def test_environment_is_the_immutable_sandbox_and_keeps_its_settings():
    from jinja2 import StrictUndefined
    from jinja2.sandbox import ImmutableSandboxedEnvironment

    env = environment()
    assert isinstance(env, ImmutableSandboxedEnvironment)
    assert env.undefined is StrictUndefined and env.trim_blocks and env.lstrip_blocks and not env.autoescape
    assert render("{{ 'ab' * 2 }} {{ 2 ** 10 }} {% for i in range(3) %}{{ i }}{% endfor %}", {}) == "abab 1024 012"


@pytest.mark.parametrize("template", PAYLOADS)
def test_a_written_out_reach_into_internals_is_refused_at_load_and_at_render(template):
    with pytest.raises(Exception, match="templates cannot reach Python internals"):
        variables(template)
    with pytest.raises(TemplateRefused):
        render(template, {})


@pytest.mark.parametrize("template", BUILT_AT_RUN_TIME)
def test_a_reach_built_at_run_time_is_refused_at_render(template):
    variables(template)  # nothing to see statically
    with pytest.raises(TemplateRefused, match="refused by the sandbox"):
        render(template, {"user_input": "a b"})


def test_a_say_payload_fails_validate_and_a_run_time_one_ends_the_turn_without_running(tmp_path, monkeypatch):
    tree = tmp_path / "t.yaml"
    text = "tree: t\non_error: Sorry.\nroot: {type: say, text: \"%s\"}\n"
    tree.write_text(text % "{{ cycler.__init__.__globals__.os.popen('touch pwned').read() }}", encoding="utf-8")
    assert [e.message for e in check_file(tree)] == [
        "template line 1: '__globals__' is not allowed: templates cannot reach Python internals "
        "(names starting with '_')"]

    ran = []
    monkeypatch.setattr(os, "popen", lambda *a, **k: ran.append(a))
    tree.write_text(text % "{{ (cycler|attr('__in' ~ 'it__')|attr('__glo' ~ 'bals__')).os.popen('id') }}",
                    encoding="utf-8")
    assert check_file(tree) == []
    reply = Session(tree, "kitchen", ScriptedLLM({}), transcript=None).send("hello")
    assert ran == [] and reply.text == "Sorry." and "__globals__" in reply.error  # the sandbox gave an undefined: nothing ran
