"""bt-action: a declarative behaviour-tree engine for understanding robot instructions with LLMs."""

from .errors import ConfigError, ConfigErrors, EngineError, NodeExecutionError, RegistrationError

__all__ = ["ConfigError", "ConfigErrors", "EngineError", "NodeExecutionError", "RegistrationError"]
