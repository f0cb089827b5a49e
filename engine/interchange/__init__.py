"""Interchange with other behaviour-tree formats: BehaviorTree.CPP v4 XML (``btcpp``), which Groot2 edits."""

from __future__ import annotations

from .btcpp import FORMATS, export_btcpp, import_btcpp, tree_yaml

__all__ = ["FORMATS", "export_btcpp", "import_btcpp", "tree_yaml"]
