"""The package's own surface: every docstring example runs (doctest), the type stubs name exactly
the public API, and the version matches the Rust crates'."""

import ast
import doctest
import importlib
from pathlib import Path

import pytest

import toposafe

MODULES = ["_features", "_monitor", "_simulate", "_regions", "_rules", "_reproduce", "_checks", "_progress"]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    module = importlib.import_module(f"toposafe.{name}")
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS)
    assert result.failed == 0


def test_public_entry_points_have_examples_or_docs():
    for name in toposafe.__all__:
        obj = getattr(toposafe, name)
        if callable(obj):
            assert (obj.__doc__ or "").strip(), f"{name} has no docstring"


def test_stubs_name_the_public_api():
    stub = Path(toposafe.__file__).with_name("__init__.pyi")
    tree = ast.parse(stub.read_text())
    names = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names.add(node.target.id)
    assert set(toposafe.__all__) <= names, set(toposafe.__all__) - names
    assert (Path(toposafe.__file__).with_name("py.typed")).exists()


def test_version_is_the_crates(root):
    cargo = (root / "Cargo.toml").read_text()
    assert f'version = "{toposafe.__version__}"' in cargo
