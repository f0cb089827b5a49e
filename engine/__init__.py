"""bt-action: a declarative behaviour-tree engine for understanding robot instructions with LLMs."""

from .errors import ConfigError, ConfigErrors, EngineError, NodeExecutionError, RegistrationError

__all__ = ["ConfigError", "ConfigErrors", "EngineError", "NodeExecutionError", "RegistrationError", "Reply",
           "Session"]


def __getattr__(name: str):
    """``engine.Session`` and ``engine.Reply`` without importing the runtime for ``validate``."""
    if name in ("Session", "Reply"):
        from .runtime import session

        return getattr(session, name)
    raise AttributeError(name)
