"""Domains: the robot's persona, actions (typed parameters and effects), items and known tasks, and the
plans over them.

A domain is a folder holding ``domain.yaml`` (see ``schemas/domain.schema.json``). Loading runs the usual
phases: ``read`` (positions), ``validate`` (JSON Schema), ``check_domain`` (what a schema cannot check:
references between sections, bounds, every known task's steps) and only then builds the frozen model.

``calls`` is the call grammar, ``model`` the frozen model, ``checks`` the semantic checks, ``load`` loading a
domain file, ``find`` discovery; ``simulation``, ``plan``, ``planner`` and ``edit`` work on plans over a
domain. This package re-exports the names of the first five; nothing here knows about any particular domain.
"""

from .calls import PLACEHOLDER, Arg, CallProblem, parse_call
from .checks import check_document, check_domain
from .find import (DOMAIN_ENTRY_POINTS, DOMAIN_FILE, DOMAIN_PATH_VAR, FoundDomain, available_domains, domain_file,
                   find_domains, resolve_domain)
from .load import check_domain_file, load_domain
from .model import (DEFAULT_MAX_QUANTITY, DEFAULT_MAX_STEPS, Action, Domain, Effects, Item, Limits, Param, Persona,
                    Step, Task, allowed_items, or_list, resolve_item_ref)

__all__ = ["DEFAULT_MAX_QUANTITY", "DEFAULT_MAX_STEPS", "DOMAIN_ENTRY_POINTS", "DOMAIN_FILE", "DOMAIN_PATH_VAR",
           "PLACEHOLDER", "Action", "Arg", "CallProblem", "Domain", "Effects", "FoundDomain", "Item", "Limits", "Param",
           "Persona", "Step", "Task", "allowed_items", "available_domains", "check_document", "check_domain",
           "check_domain_file", "domain_file", "find_domains", "load_domain", "or_list", "parse_call",
           "resolve_domain", "resolve_item_ref"]
