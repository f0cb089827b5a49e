"""XML read with expat into located elements, refusing any DOCTYPE (so no entity is ever expanded)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NoReturn
from xml.parsers import expat

from ..errors import ConfigError, ConfigErrors

MAX_DEPTH = 100  # elements nested; BT.CPP allows 256, a bt-action tree nests at most about 30 nodes


@dataclass
class Element:
    """One parsed XML element with where it is: 1-based line and column and an XPath."""

    tag: str
    attrib: dict[str, str]
    line: int
    column: int
    path: str
    children: list[Element] = field(default_factory=list)
    text: str = ""


class _Refused(Exception):
    pass


def parse_xml(text: str | bytes, source: str = "<xml>") -> Element:
    """Parse XML with expat into ``Element``s, refusing any DOCTYPE (hence every entity) and deep nesting.

    Raises ``ConfigErrors`` with one located error.
    """
    parser = expat.ParserCreate()
    stack: list[Element] = []
    top: list[Element] = []
    counts: list[dict[str, int]] = [{}]

    def refuse(*_: Any) -> NoReturn:
        raise _Refused("a DOCTYPE is not accepted (no DTDs, no entities)")

    def start(tag: str, attrib: dict[str, str]) -> None:
        if len(stack) >= MAX_DEPTH:
            raise _Refused(f"elements nest deeper than {MAX_DEPTH} levels")
        counts[-1][tag] = counts[-1].get(tag, 0) + 1
        element = Element(tag, attrib, parser.CurrentLineNumber, parser.CurrentColumnNumber + 1,
                          f"{stack[-1].path if stack else ''}/{tag}[{counts[-1][tag]}]")
        (stack[-1].children if stack else top).append(element)
        stack.append(element)
        counts.append({})

    def end(_tag: str) -> None:
        stack.pop()
        counts.pop()

    def characters(data: str) -> None:
        if stack:
            stack[-1].text += data

    parser.StartElementHandler, parser.EndElementHandler = start, end
    parser.CharacterDataHandler = characters
    parser.StartDoctypeDeclHandler = parser.EntityDeclHandler = refuse
    parser.ExternalEntityRefHandler = refuse  # unreachable without a DOCTYPE: a second lock
    parser.SetParamEntityParsing(expat.XML_PARAM_ENTITY_PARSING_NEVER)
    try:
        parser.Parse(text, True)
    except expat.ExpatError as exc:
        raise ConfigErrors([ConfigError(source, exc.lineno, exc.offset + 1, "",
                                        f"not well-formed XML: {expat.ErrorString(exc.code)}")]) from None
    except _Refused as exc:
        raise ConfigErrors([ConfigError(source, parser.CurrentLineNumber, parser.CurrentColumnNumber + 1, "",
                                        str(exc), "export the tree again, or remove the declaration")]) from None
    return top[0]
