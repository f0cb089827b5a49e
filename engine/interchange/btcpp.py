"""BehaviorTree.CPP v4 XML, the format Groot2 opens and edits, to and from bt-action trees.

``export_btcpp(tree)`` turns a checked ``TreeSpec`` into ``<root BTCPP_format="4">`` text: a ``<BehaviorTree>``
for the root and one per subtree, ``<SubTree ID=... _autoremap="true"/>`` where a subtree is used, and a
``<TreeNodesModel>`` entry, ports included, for every node ID used. ``import_btcpp(text)`` reads such a file
back into tree data; ``tree_yaml`` writes that data as YAML. The mapping (docs/authoring.md, "Interchange with
BehaviorTree.CPP and Groot2"):

- a composite or decorator becomes BT.CPP's own node where one behaves the same (``NATIVE``), otherwise a
  custom node, like every leaf, named in CamelCase (``llm_check`` -> ``LlmCheck``);
- a port parameter is a ``{key}`` reference; a text parameter is written as it is; any other value as JSON,
  unless it is a plain string that JSON would not read;
- what BT.CPP has no port for is an attribute starting with ``_``, which BT.CPP keeps and ignores:
  ``_description`` on any node; ``_prompts`` and ``_on_error`` on the main ``<BehaviorTree>`` (whose ID is the
  tree's name); ``_synchronise`` on a parallel. Declared blackboard keys are the main tree's ports in the model:
  ``<SubTree ID=TREE><inout_port name=KEY default=VALUE>description</inout_port></SubTree>``.

The XML is read with expat and any DOCTYPE is refused, so no entity, internal or external, is ever expanded;
every problem is a ``ConfigError`` at the element's line and column.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any
from xml.etree import ElementTree as ET

import yaml

from ..config.spec import NodeSpec, TreeSpec
from ..errors import ConfigError, ConfigErrors, EngineError, did_you_mean, shorten
from ..registry import NodeManifest, NodeRegistry, default_registry
from .btcpp_nodes import BTCPP_DEFAULTS, NATIVE, REFERENCE, Native, custom_ids, decode, encode, text_only
from .safexml import Element, parse_xml

FORMATS = ("btcpp",)
MODEL_TAG = {"composite": "Control", "decorator": "Decorator", "condition": "Condition", "action": "Action"}
EXPLICIT_TAGS = tuple(MODEL_TAG.values())  # <Action ID="X"/>, the long form of <X/>
TREE_ATTRIBUTES = ("_description", "_prompts", "_on_error")  # on the main <BehaviorTree>
_PORT_TAG = {"in": "input_port", "out": "output_port"}
_CPP_TYPE = {"string": "std::string", "integer": "int", "number": "double", "boolean": "bool"}


# ---------------------------------------------------------------------------------------------- export


class _Writer:
    """Turns node specs into elements and collects a model entry per node ID used."""

    def __init__(self, tree: TreeSpec, registry: NodeRegistry):
        self.tree, self.registry, self.ids = tree, registry, custom_ids(registry)
        self.model: dict[str, ET.Element] = {}
        self.external: dict[str, ET.Element] = {}  # FILE#NAME -> its definition, embedded for viewing
        self.prefix = ""  # "FILE#" while writing another file's subtree

    def definition(self, tree_id: str, body: NodeSpec, parent: ET.Element, **attributes: str) -> None:
        """A ``<BehaviorTree>`` for a subtree definition, and the model of the parameters it declares."""
        self.node(body, ET.SubElement(parent, "BehaviorTree", {"ID": tree_id, **attributes}))
        declares = getattr(body, "declares", None) or {}  # subtree parameters (`params:` on its top node)
        if declares:
            entry = self.model[tree_id] = ET.Element("SubTree", {"ID": tree_id})
            for param in declares.values():
                port = ET.SubElement(entry, "input_port", {"name": param.name})
                if param.has_default:
                    port.set("default", encode(param.default, {}))
                port.text = param.description or None

    def _subtree_id(self, spec: NodeSpec) -> str:
        ref = str(spec.params.get("ref"))
        if "#" not in ref and self.prefix:
            return self.prefix + ref  # a local subtree of the other file
        if "#" not in ref and ref not in self.tree.subtrees:
            raise EngineError(f"{spec.path}: subtree '{ref}' is not defined under `subtrees:`")
        if "#" in ref and ref not in self.external:
            self._embed(spec, ref)
        return ref

    def _embed(self, spec: NodeSpec, ref: str) -> None:
        from ..config.load import load_tree
        from ..config.resources import trees_dir

        file, name = ref.split("#", 1)
        self.external[ref] = holder = ET.Element("external")  # reserved first: a cycle ends here
        path = (Path(self.tree.doc.path).parent / file) if file.endswith((".yaml", ".yml")) else \
            trees_dir() / f"{file}.yaml"
        body = load_tree(path, self.registry).subtrees.get(name)
        if body is None:
            raise EngineError(f"{spec.path}: {file} has no subtree '{name}'")
        saved, self.prefix = self.prefix, f"{file}#"
        self.definition(ref, body, holder, _file=file)
        self.prefix = saved

    def _bindings(self, spec: NodeSpec) -> dict[str, str]:
        """A subtree use's parameters (``with``) as constant ports, its remapped keys as ``{key}`` ports."""
        given = spec.params.get("with") or {}
        remap = spec.params.get("remap") or {}
        if set(given) & set(remap):
            raise EngineError(f"{spec.path}: {sorted(set(given) & set(remap))} both a parameter and a remapped key")
        return {**{name: encode(value, {}) for name, value in given.items()},
                **{inner: "{%s}" % outer for inner, outer in remap.items()}}

    def node(self, spec: NodeSpec, parent: ET.Element) -> None:
        manifest = self.registry.get(spec.type)
        if manifest is None:
            raise EngineError(f"{spec.path}: node type '{spec.type}' is not registered")
        head = {"name": spec.name} if spec.named else {}
        if spec.description:
            head["_description"] = spec.description
        if manifest.kind == "subtree":
            ET.SubElement(parent, "SubTree", {"ID": self._subtree_id(spec), **head, "_autoremap": "true",
                                              **self._bindings(spec)})
            return
        tag, attributes = self._native(spec, manifest) or self._custom(spec, manifest)
        element = ET.SubElement(parent, tag, {**head, **attributes})
        for child in spec.children:
            self.node(child, element)

    def _native(self, spec: NodeSpec, manifest: NodeManifest) -> tuple[str, dict[str, str]] | None:
        filled = {name: schema["default"] for name, schema in manifest.params.items() if "default" in schema}
        filled.update(spec.params)
        native = next((n for n in NATIVE if n.type == spec.type and all(filled.get(k) == v for k, v in n.when)), None)
        if native is None:
            return None
        attributes, done = dict(native.fixed), {k for k, _ in native.when}
        for param, port in native.rename:
            if param in spec.params:
                attributes[port] = _whole(spec, param, native.scale)
                done.add(param)
        attributes.update({f"_{param}": encode(value, manifest.params[param])
                           for param, value in spec.params.items() if param not in done})
        if native.id not in self.model:
            entry = self.model[native.id] = ET.Element(MODEL_TAG[manifest.kind], {"ID": native.id})
            for port, value in native.fixed:
                ET.SubElement(entry, "input_port", {"name": port, "default": value})
            for param, port in native.rename:
                ET.SubElement(entry, "input_port", {"name": port}).text = manifest.params[param].get("description")
        return native.id, attributes

    def _custom(self, spec: NodeSpec, manifest: NodeManifest) -> tuple[str, dict[str, str]]:
        ports = {p.name: p for p in manifest.ports}
        attributes = {param: "{%s}" % value if param in ports else encode(value, manifest.params.get(param, {}))
                      for param, value in spec.params.items()}
        node_id = self.ids[spec.type]
        if node_id not in self.model:
            entry = self.model[node_id] = ET.Element(MODEL_TAG[manifest.kind], {"ID": node_id})
            for param, schema in manifest.params.items():
                port = ports.get(param)
                element = ET.SubElement(entry, _PORT_TAG[port.direction] if port else "input_port", {"name": param})
                cpp = None if port else "std::string" if text_only(schema) else _CPP_TYPE.get(str(schema.get("type")))
                if cpp:
                    element.set("type", cpp)
                if port and port.default:
                    element.set("default", "{%s}" % port.default)
                elif "default" in schema:
                    element.set("default", encode(schema["default"], schema))
                element.text = schema.get("description")
        return node_id, attributes


def _whole(spec: NodeSpec, param: str, scale: int) -> str:
    value = round(spec.params[param] * scale, 6)
    if value != int(value):
        raise EngineError(f"{spec.path}: {param} {spec.params[param]} is not a whole number of 1/{scale}, "
                          "which BT.CPP needs")
    return str(int(value))


def export_btcpp(tree: TreeSpec, registry: NodeRegistry | None = None) -> str:
    """The tree as BehaviorTree.CPP v4 XML text with a ``TreeNodesModel`` for Groot2.

    A subtree of another file (``ref: FILE#NAME``) is embedded as ``<BehaviorTree ID="FILE#NAME" _file=FILE>``
    for Groot2 to show; ``import_btcpp`` keeps the reference and skips the copy. Raises ``EngineError`` for
    what the format cannot hold: a timeout that is not whole milliseconds, a subtree named like the tree.
    """
    writer = _Writer(tree, registry or default_registry())
    root = ET.Element("root", {"BTCPP_format": "4", "main_tree_to_execute": tree.name})
    main = ET.SubElement(root, "BehaviorTree", {"ID": tree.name})
    fields = {"description": tree.description, "prompts": tree.doc.data.get("prompts"),
              "on_error": tree.doc.data.get("on_error")}
    for name, value in fields.items():
        if value:
            main.set(f"_{name}", encode(value, {"type": "string"} if name != "prompts" else {}))
    writer.node(tree.root, main)
    for name, body in tree.subtrees.items():
        if name == tree.name:
            raise EngineError(f"subtree '{name}' has the tree's own name; BT.CPP needs distinct tree IDs")
        writer.definition(name, body, root)
    for holder in writer.external.values():
        root.extend(holder)
    model = ET.SubElement(root, "TreeNodesModel")
    if tree.blackboard:
        ports = ET.SubElement(model, "SubTree", {"ID": tree.name})
        for key in tree.blackboard.values():
            port = ET.SubElement(ports, "inout_port", {"name": key.name})
            if key.has_default:
                port.set("default", encode(key.default, {}))
            port.text = key.description or None
    model.extend(writer.model.values())
    ET.indent(root, space="  ")
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


# ---------------------------------------------------------------------------------------------- import



class _Reader:
    """Turns parsed elements into tree data, collecting every located error."""

    def __init__(self, source: str, registry: NodeRegistry):
        self.source, self.registry = source, registry
        ids = custom_ids(registry)
        self.types = {**{t: t for t in ids}, **{i: t for t, i in ids.items()}}  # the type name is read too
        self.known_ids = sorted({*ids.values(), *(native.id for native in NATIVE), "SubTree"})
        self.native: dict[str, list[Native]] = {}
        for native in NATIVE:
            self.native.setdefault(native.id, []).append(native)
        self.errors: list[ConfigError] = []
        self.tree_ids: set[str] = set()

    def error(self, element: Element, message: str, hint: str = "") -> None:
        self.errors.append(ConfigError(self.source, element.line, element.column, element.path, message, hint))

    def tree(self, root: Element) -> dict[str, Any]:
        if root.tag != "root":
            self.error(root, f"the document element is <{root.tag}>, not <root>", 'a BT.CPP file is <root BTCPP_format="4">')
            return {}
        if root.attrib.get("BTCPP_format", "4") != "4":
            self.error(root, f"BTCPP_format '{shorten(root.attrib['BTCPP_format'])}' is not supported",
                       "this reads BehaviorTree.CPP v4 files (Groot2)")
        trees: dict[str, Element] = {}
        model = None
        for element in root.children:
            if element.tag == "BehaviorTree" and element.attrib.get("ID"):
                if element.attrib["ID"] in trees:
                    self.error(element, f"a second <BehaviorTree ID=\"{shorten(element.attrib['ID'])}\">")
                trees.setdefault(element.attrib["ID"], element)
            elif element.tag == "BehaviorTree":
                self.error(element, "<BehaviorTree> without an ID")
            elif element.tag == "TreeNodesModel" and model is None:
                model = element
            elif element.tag == "TreeNodesModel":
                self.error(element, "a second <TreeNodesModel>", "BT.CPP reads one")
            elif element.tag.lower() == "include":
                self.error(element, "<include> is not supported", "put the included trees in this file")
            else:
                self.error(element, f"unexpected <{element.tag}> under <root>",
                           "expected <BehaviorTree> and at most one <TreeNodesModel>")
        main_id = root.attrib.get("main_tree_to_execute") or (next(iter(trees)) if len(trees) == 1 else None)
        if main_id not in trees:
            self.error(root, f"main_tree_to_execute '{shorten(main_id)}' names no <BehaviorTree>" if main_id else
                       "no main tree: give <root> a main_tree_to_execute", did_you_mean(str(main_id), trees))
            return {}
        self.tree_ids = set(trees) - {main_id}
        main = trees.pop(main_id)
        data: dict[str, Any] = {"tree": main_id}
        for name, value in main.attrib.items():
            if name in TREE_ATTRIBUTES:
                data[name[1:]] = decode(value, {} if name == "_prompts" else {"type": "string"})
            elif name != "ID":
                self.error(main, f"unsupported attribute '{shorten(name)}' on the main <BehaviorTree>",
                           f"known: {', '.join(TREE_ATTRIBUTES)}")
        ports = self._tree_ports(model) if model is not None else {}
        if ports.get(main_id):
            data["blackboard"] = ports[main_id]
        data["root"] = self._body(main)
        local = {name: element for name, element in trees.items() if "#" not in name}  # not FILE#NAME copies
        if local:
            data["subtrees"] = {name: self._body(element) for name, element in local.items()}
            for name, body in data["subtrees"].items():
                if ports.get(name):
                    body["params"] = ports[name]
        return data

    def _tree_ports(self, model: Element) -> dict[str, dict[str, Any]]:
        """Tree ID -> its ports in the model: the main tree's blackboard keys, a subtree's parameters."""
        found: dict[str, dict[str, Any]] = {}
        for entry in model.children:
            if entry.tag != "SubTree":
                continue  # a node type's model: our registry describes our node types
            keys = found.setdefault(entry.attrib.get("ID", ""), {})
            for port in entry.children:
                name = port.attrib.get("name")
                if port.tag not in ("inout_port", "input_port", "output_port") or not name:
                    self.error(port, f"<{port.tag}> is not a port with a name", '<inout_port name="KEY">')
                    continue
                keys[name] = {"description": port.text.strip()} if port.text.strip() else {}
                if "default" in port.attrib:
                    keys[name]["default"] = decode(port.attrib["default"], {})
        return found

    def _body(self, tree: Element) -> dict[str, Any]:
        if len(tree.children) != 1:
            self.error(tree, f"a <BehaviorTree> holds exactly one node, not {len(tree.children)}")
        return self._node(tree.children[0]) if tree.children else {}

    def _node(self, element: Element) -> dict[str, Any]:
        attrib = dict(element.attrib)
        if element.tag in EXPLICIT_TAGS:
            node_id = attrib.pop("ID", "")
            if not node_id:
                self.error(element, f"<{element.tag}> without an ID")
                return {}
        else:
            node_id = element.tag
        node: dict[str, Any] = {}
        if attrib.get("name"):
            node["name"] = attrib["name"]
        if attrib.get("_description"):
            node["description"] = attrib["_description"]
        attrib = {k: v for k, v in attrib.items() if k not in ("name", "_description")}
        if node_id == "SubTree":
            return {"type": "subtree", **node, **self._subtree(element, attrib)}
        if node_id in self.native:
            type_name, params = self._native(element, node_id, attrib)
        elif node_id in self.types:
            type_name = self.types[node_id]
            params = self._custom(element, self.registry.manifest(type_name), attrib)
        else:
            self.error(element, f"unknown node '{shorten(node_id)}'",
                       did_you_mean(node_id, self.known_ids))
            return {}
        node = {"type": type_name, **node, **params}
        low, high = self.registry.manifest(type_name).children_range
        if not low <= len(element.children) <= (len(element.children) if high is None else high):
            wanted = f"at least {low}" if high is None else str(low) if low == high else f"{low} to {high}"
            self.error(element, f"<{element.tag}> ({type_name}) takes {wanted} children, not {len(element.children)}")
        children = [self._node(child) for child in element.children]
        if children:
            node["children"] = children
        return node

    def _subtree(self, element: Element, attrib: dict[str, str]) -> dict[str, Any]:
        ref = attrib.pop("ID", "")
        if ref not in self.tree_ids and "#" not in ref:  # FILE#NAME: another file's, found when loading
            self.error(element, f"<SubTree ID=\"{shorten(ref)}\"> names no other <BehaviorTree> of this file",
                       did_you_mean(ref, self.tree_ids))
        if element.children:
            self.error(element, "a <SubTree> takes no children")
        given, remap = {}, {}
        for name, value in attrib.items():
            if name.startswith("_"):
                if name != "_autoremap":
                    self.error(element, f"unsupported attribute '{shorten(name)}' on a <SubTree>")
            elif match := REFERENCE.fullmatch(value.strip()):
                remap[name] = match[1]
            else:
                given[name] = decode(value, {})
        return {"ref": ref, **({"with": given} if given else {}), **({"remap": remap} if remap else {})}

    def _native(self, element: Element, node_id: str, attrib: dict[str, str]) -> tuple[str, dict[str, Any]]:
        given = {**BTCPP_DEFAULTS.get(node_id, {}), **attrib}
        natives = self.native[node_id]
        native = next((n for n in natives if all(given.get(k, "").strip().lower() == v for k, v in n.fixed)), None)
        if native is None:
            shown = " ".join(f'{k}="{shorten(given.get(k, ""))}"' for k, _ in natives[0].fixed)
            self.error(element, f"<{element.tag}> with {shown} has no bt-action equivalent", "supported: " + "; ".join(
                " ".join(f'{k}="{v}"' for k, v in n.fixed) for n in natives))
            return natives[0].type, {}
        manifest = self.registry.manifest(native.type)
        params = {k: v for k, v in native.when if manifest.params[k].get("default") != v}
        renamed = {port: param for param, port in native.rename}
        fixed = {k for k, _ in native.fixed}
        for name, value in attrib.items():
            if name in renamed:
                params[renamed[name]] = self._number(element, name, value, native.scale)
            elif name.startswith("_") and name[1:] in manifest.params and name[1:] not in params and \
                    name[1:] not in dict(native.when):
                params[name[1:]] = decode(value, manifest.params[name[1:]])
            elif name not in fixed:
                self.error(element, f"<{element.tag}>: unsupported attribute '{shorten(name)}'",
                           did_you_mean(name, [*renamed, *fixed]))
        for param, port in native.rename:
            if param in manifest.required and param not in params:
                self.error(element, f"<{element.tag}> needs {port}")
        return native.type, params

    def _number(self, element: Element, name: str, value: str, scale: int) -> Any:
        try:
            number = int(value.strip())
        except ValueError:
            self.error(element, f"{name}=\"{shorten(value)}\" is not a whole number")
            return value
        return number if scale == 1 else number // scale if number % scale == 0 else number / scale

    def _custom(self, element: Element, manifest: NodeManifest, attrib: dict[str, str]) -> dict[str, Any]:
        ports = {p.name for p in manifest.ports}
        params: dict[str, Any] = {}
        for name, value in attrib.items():
            schema = manifest.params.get(name)
            if schema is None:
                self.error(element, f"<{element.tag}> ({manifest.type}) has no parameter '{shorten(name)}'",
                           did_you_mean(name, manifest.params))
            elif name in ports:
                match = REFERENCE.fullmatch(value.strip())
                if match is None:
                    self.error(element, f"port '{name}' must be a blackboard reference like {{{name}}}, "
                                        f"not '{shorten(value)}'")
                else:
                    params[name] = name if match[1] == "=" else match[1]
            else:
                params[name] = decode(value, schema)
        return params


def import_btcpp(text: str | bytes, source: str = "<xml>", registry: NodeRegistry | None = None) -> dict[str, Any]:
    """Tree data (what a tree YAML file holds) from BehaviorTree.CPP v4 XML text.

    Raises ``ConfigErrors`` with every problem found, each at its element's line and column.
    """
    reader = _Reader(source, registry or default_registry())
    data = reader.tree(parse_xml(text, source))
    if reader.errors:
        raise ConfigErrors(reader.errors)
    return data


def tree_yaml(data: dict[str, Any], source: str = "") -> str:
    """Tree data as the text of a tree YAML file (comments and key order of the original are not kept)."""
    header = f"# Imported from {source} by `bt-action import`.\n" if source else ""
    return header + yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=110)
