"""Shared machinery for the engine's own leaf behaviours: spec, ports and run-time injection."""

from __future__ import annotations

from typing import Any

import py_trees
from py_trees.common import Access, Status

from ..config.spec import NodeSpec
from ..errors import NodeExecutionError
from ..registry import NodeManifest, Port
from ..runtime.context import Runtime

PROMPT = {"type": "string", "description": "Name of a prompt in the tree's prompt file."}


def key_param(description: str, default: str | None = None) -> dict[str, Any]:
    """The parameter schema of a blackboard key (lower_snake_case), with its default if any."""
    schema: dict[str, Any] = {"type": "string", "pattern": r"^[a-z][a-z0-9_]*$", "description": description}
    if default:
        schema["default"] = default
    return schema


class EngineBehaviour(py_trees.behaviour.Behaviour):
    """A leaf built from a node spec. ``__init__`` does no I/O; run-time services come in ``setup``.

    Subclasses set ``MANIFEST`` fields through :func:`leaf` and implement ``run()``.
    """

    manifest: NodeManifest

    def __init__(self, spec: NodeSpec, context: Any):
        super().__init__(name=spec.name)
        self.spec = spec
        self.path = spec.path
        self.params = spec.params
        self.context = context
        self._runtime: Runtime | None = None
        self.bb = self.attach_blackboard_client(name=spec.path, namespace=context.namespace)
        for port in self.manifest.ports:
            key = self.port_key(port)
            if key:
                self.bb.register_key(key, access=Access.READ if port.direction == "in" else Access.WRITE)
                if port.direction == "in":
                    self.bb.register_key(key, access=Access.WRITE)  # inputs may be cleared by the tree

    def port_key(self, port: Port) -> str | None:
        """The blackboard key the port uses: the node's parameter, else the port's default."""
        return self.params.get(port.name, port.default)

    def read(self, port_name: str, default: Any = None) -> Any:
        """The value at the port's key, or ``default`` when the key is unset."""
        key = self.params.get(port_name, _port(self.manifest, port_name).default)
        return self.bb.get(key) if key and self.bb.exists(key) else default

    def write(self, port_name: str, value: Any) -> None:
        """Write ``value`` to the port's key (nothing when the port has no key)."""
        key = self.params.get(port_name, _port(self.manifest, port_name).default)
        if key:
            self.bb.set(key, value)

    def setup(self, **kwargs: Any) -> None:
        """Receive the run-time services (``runtime=``: the session's LLM, domain, history...)."""
        self._runtime = kwargs.get("runtime")

    @property
    def runtime(self) -> Runtime:
        """What the node sees of its session (the conversation, calibration, LLM, domain), once set up."""
        if self._runtime is None:
            raise NodeExecutionError(self.path, self.manifest.type,
                                     "ticked before setup(runtime=...); run it through a Session")
        return self._runtime

    def update(self) -> Status:
        """py_trees' tick: ``run`` the node (set up with a runtime first)."""
        _ = self.runtime  # raises before setup(runtime=...)
        return self.run()

    def run(self) -> Status:  # pragma: no cover - every registered leaf overrides it
        """One tick of the node, with its runtime; its status."""
        raise NotImplementedError


def _port(manifest: NodeManifest, name: str) -> Port:
    for port in manifest.ports:
        if port.name == name:
            return port
    raise KeyError(name)


def leaf(type_name: str, kind: str, description: str, *, params: dict[str, dict] | None = None,
         required: tuple[str, ...] = (), ports: tuple[Port, ...] = (), prompt_params: tuple[str, ...] = (),
         template_params: tuple[str, ...] = (), template_vars: tuple[str, ...] = (), llm: bool = False,
         answers: str | None = None):
    """Class decorator: attach a manifest to an ``EngineBehaviour`` subclass."""

    def decorate(cls: type[EngineBehaviour]) -> type[EngineBehaviour]:
        all_params = dict(params or {})
        for port in ports:
            all_params.setdefault(port.name, key_param(port.description, port.default))
        cls.manifest = NodeManifest(
            type=type_name, kind=kind, description=description,
            build=lambda spec, children, context: cls(spec, context),
            params=all_params, required=required, ports=ports, prompt_params=prompt_params,
            template_params=template_params, template_vars=template_vars, llm=llm, answers=answers)
        return cls

    return decorate
