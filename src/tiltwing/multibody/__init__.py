"""Multibody engine in joint coordinates (velocity-transformation method, AIAA 92-0487 section 2.1.1)."""

from .system import MultibodySystem
from .tiltwing_tree import TiltwingMassGeometry, build_tiltwing_tree, coordinate_names, body_names
from .tree import Body, Tree, TreeModel, export_tree, import_tree

__all__ = ["MultibodySystem", "TiltwingMassGeometry", "build_tiltwing_tree", "coordinate_names",
           "body_names", "Body", "Tree", "TreeModel", "export_tree", "import_tree"]
