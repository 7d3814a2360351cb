"""The package's layers: no module imports one above it (the declared order
below), and every public name carries a docstring."""

import ast
import re
import inspect
from pathlib import Path

import pytest

import crpfb

PACKAGE = Path(crpfb.__file__).resolve().parent

# Bottom first: a module may import only modules listed before it.
LAYERS = [
    "_checks", "constants", "philox",   # no library, no numpy model
    "signals", "reference",             # the numpy reference model
    "_lib",                             # the library, its signatures and struct mirrors
    "noise", "gev", "thresholds",       # one header each
    "events",                           # crpfb_events.h
    "stream",                           # crpfb_stream.h (uses thresholds)
    "binding",                          # Config, Detector (uses thresholds, stream)
    "calibration",                      # crpfb_calibrate.h (uses binding)
    "hull", "recordings", "archive",    # on top
    "plot",                             # pictures (uses recordings)
    "gnuradio",                         # the GNU Radio block (uses archive, stream)
    "__init__", "__main__",
]


def package_imports(path):
    """(imported module, line) of every import of a crpfb module in the file,
    function-level ones included."""
    tree = ast.parse(path.read_text(), str(path))
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom):
            if node.level == 1 or (node.level == 0 and (node.module or "").split(".")[0] == "crpfb"):
                base = node.module if node.level == 1 else node.module.partition(".")[2]
                if base:
                    out.append((base.split(".")[0], node.lineno))
                else:  # from . import x, y: submodules (or names of __init__)
                    out += [(a.name, node.lineno) for a in node.names]
            elif node.level > 1:
                out.append(("..", node.lineno))
        elif isinstance(node, ast.Import):
            for a in node.names:
                parts = a.name.split(".")
                if parts[0] == "crpfb":
                    out.append((parts[1] if len(parts) > 1 else "__init__", node.lineno))
    return out


def test_every_module_has_a_layer():
    modules = {p.stem for p in PACKAGE.glob("*.py")}
    assert modules == set(LAYERS), f"place these in LAYERS: {sorted(modules - set(LAYERS))}"


@pytest.mark.parametrize("module", LAYERS)
def test_no_upward_import(module):
    rank = {m: i for i, m in enumerate(LAYERS)}
    bad = []
    for target, line in package_imports(PACKAGE / f"{module}.py"):
        if target not in rank:
            bad.append(f"line {line}: {target} (not a module of the package)")
        elif rank[target] >= rank[module]:
            bad.append(f"line {line}: {target}")
    assert not bad, f"{module} imports upward: " + "; ".join(bad)


def test_the_checker_sees_an_upward_import(tmp_path):
    p = tmp_path / "m.py"
    p.write_text("def f():\n    from .binding import Detector\n    import crpfb.archive\n"
                 "from . import stream, _lib\nfrom crpfb.gev import gev_fit\n")
    assert sorted(package_imports(p)) == [("_lib", 4), ("archive", 3), ("binding", 2),
                                          ("gev", 5), ("stream", 4)]


def public_objects():
    """Every public name of the package and every public attribute of its classes."""
    out = []
    for name in crpfb.__all__:
        obj = getattr(crpfb, name)
        if inspect.ismodule(obj) or not (inspect.isclass(obj) or callable(obj)):
            continue
        out.append((name, obj))
        if inspect.isclass(obj):
            for attr, member in vars(obj).items():
                if attr.startswith("_") and attr != "__init__":
                    continue
                if attr == "__init__" and not inspect.isfunction(member):
                    continue
                if isinstance(member, (classmethod, staticmethod)):
                    member = member.__func__
                if inspect.isfunction(member) or isinstance(member, property):
                    out.append((f"{name}.{attr}", member))
    return out


def _cases():
    for name, obj in public_objects():
        if name.endswith(".__init__"):
            continue  # the class's docstring tells its arguments
        yield pytest.param(name, obj, id=name)


@pytest.mark.parametrize("name,obj", list(_cases()))
def test_public_names_have_docstrings(name, obj):
    doc = obj.__doc__ if not isinstance(obj, property) else obj.fget.__doc__ or obj.__doc__
    assert doc and doc.strip(), f"{name} has no docstring"


def test_help_shows_no_section_comments():
    """pydoc shows the comment above a def without a docstring: none remain."""
    import pydoc
    for cls in (crpfb.Detector, crpfb.Config, crpfb.Stream, crpfb.Library):
        text = pydoc.render_doc(cls, renderer=pydoc.plaintext)
        assert not re.search(r"^[ |]*#", text, re.M), cls


def test_public_api_has_type_hints():
    for name in ("Detector", "Config", "Stream"):
        cls = getattr(crpfb, name)
        hints = inspect.signature(cls.__init__).parameters
        assert any(p.annotation is not inspect.Parameter.empty for p in hints.values()), name
    for fn in (crpfb.Detector.process, crpfb.Detector.set_threads, crpfb.threshold_lookup,
               crpfb.gev_fit, crpfb.gev_threshold, crpfb.table_threshold):
        assert inspect.signature(fn).return_annotation is not inspect.Signature.empty, fn
