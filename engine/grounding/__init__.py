"""Catalogue grounding: parse a request against the domain's own names, with no LLM call.

``ground(text, domain)`` finds the known tasks named (tolerant of word order, plurals, typos and
speech-to-text slips), items, quantities, edit words, references to offered options and requested things
the domain lacks. ``decide(grounding, domain)`` turns that into a decision -- clear, modification (with
its :class:`~engine.domain.edit.Edit`), infeasible (with a reason) or ambiguous (with candidates) -- or ``None``
whenever the parse is unsure, so that the LLM nodes decide instead.

Every content word comes from the domain; only grammatical words (articles, prepositions, numbers...)
are written here.
"""

from .decide import Decision, decide
from .lexicon import Lexicon, TaskMention, lexicon
from .parse import Grounding, ground
from .words import similarity, sound, stem, tokenize

__all__ = ["Decision", "Grounding", "Lexicon", "TaskMention", "decide", "ground", "lexicon", "similarity", "sound",
           "stem", "tokenize"]
