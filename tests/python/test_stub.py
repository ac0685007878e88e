"""The hand-written stub (python/sightline/__init__.pyi) against the module: the same names, the
same kinds (property, static or instance method), the same parameters with the same defaults,
and a docstring on everything."""

import ast
import pathlib

import pytest

import sightline
from conftest import SOURCE_DIR

STUB = SOURCE_DIR / "python" / "sightline" / "__init__.pyi"


def stub_tree():
    return ast.parse(STUB.read_text())


def public(name):
    return not name.startswith("_")


def stub_top_level():
    names = {}
    for node in stub_tree().body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names[node.name] = node
        elif isinstance(node, ast.AnnAssign):
            names[node.target.id] = node
    return names


def split_top_level(text):
    """Splits at commas outside brackets and quotes."""
    parts, depth, quote, current = [], 0, None, ""
    for ch in text:
        if quote:
            quote = None if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(current.strip())
            current = ""
            continue
        current += ch
    if current.strip():
        parts.append(current.strip())
    return parts


NO_DEFAULT = object()  # a parameter without a default (None is a default value)


def literal(text):
    try:
        return ast.literal_eval(text)
    except (ValueError, SyntaxError):
        return ...


def runtime_parameters(function):
    """[(name, kind, default)] from pybind11's signature line; default ... when not a literal."""
    line = function.__doc__.splitlines()[0]
    inside = line[line.index("(") + 1 : line.rindex(") ->")]
    params, kind = [], "positional"
    for part in split_top_level(inside):
        if part == "*":
            kind = "keyword"
            continue
        if part.startswith("**"):
            params.append(("**", "kwargs", NO_DEFAULT))
            continue
        name, _, rest = part.partition(":")
        default = literal(rest.split("=", 1)[1].strip()) if "=" in rest else NO_DEFAULT
        if name.strip() != "self":
            params.append((name.strip(), kind, default))
    return params


def stub_parameters(node):
    a = node.args
    params = []
    positional = a.posonlyargs + a.args
    defaults = [None] * (len(positional) - len(a.defaults)) + a.defaults
    for arg, default in zip(positional, defaults):
        if arg.arg != "self":
            params.append((arg.arg, "positional", NO_DEFAULT if default is None else literal(ast.unparse(default))))
    for arg, default in zip(a.kwonlyargs, a.kw_defaults):
        params.append((arg.arg, "keyword", NO_DEFAULT if default is None else literal(ast.unparse(default))))
    if a.kwarg:
        params.append(("**", "kwargs", NO_DEFAULT))
    return params


def same_parameters(stub, runtime, overload=False):
    """Names and kinds equal; defaults equal where both are literals. An @overload may leave out a
    default (to type a call that passes the argument), a plain stub may not."""
    if [(n, k) for n, k, _ in stub] != [(n, k) for n, k, _ in runtime]:
        return False
    for (_, _, s), (_, _, r) in zip(stub, runtime):
        if s is NO_DEFAULT:
            if not overload and r is not NO_DEFAULT:
                return False
        elif r is NO_DEFAULT or (s is not ... and r is not ... and s != r):
            return False
    return True


def decorators(node):
    return {d.id for d in node.decorator_list if isinstance(d, ast.Name)}


def test_the_build_tree_has_the_sources_stub_and_py_typed():
    package = pathlib.Path(sightline.__file__).parent
    assert (package / "__init__.pyi").read_text() == STUB.read_text()
    assert (package / "py.typed").is_file()


def test_the_stub_names_exactly_the_modules_public_names():
    stub = {name for name in stub_top_level() if public(name)}
    runtime = set(sightline.__all__)
    assert stub == runtime
    assert "__version__" in stub_top_level() and isinstance(sightline.__version__, str)


CLASSES = [name for name, node in stub_top_level().items() if isinstance(node, ast.ClassDef) and public(name)]


@pytest.mark.parametrize("name", CLASSES)
def test_each_class_has_the_stubs_members_of_the_same_kind(name):
    cls = getattr(sightline, name)
    node = stub_top_level()[name]
    members = {}
    for item in node.body:
        if isinstance(item, ast.FunctionDef):
            members.setdefault(item.name, []).append(item)
    # Class-level annotations: an enum's values, an exception's attributes.
    attributes = {item.target.id for item in node.body if isinstance(item, ast.AnnAssign)}
    if issubclass(cls, Exception):
        assert not members
        assert [ast.unparse(base) for base in node.bases] == [base.__name__ for base in cls.__bases__]
        return
    runtime = {n for n in vars(cls) if public(n)}
    assert {n for n in members if public(n)} | attributes == runtime
    if hasattr(cls, "__members__"):  # a pybind11 enum: the annotations are exactly its values
        assert attributes == set(cls.__members__)
    has_constructor = (cls.__init__.__doc__ or "").startswith("__init__(")
    assert ("__init__" in members) == has_constructor
    for member, overloads in members.items():
        attribute = vars(cls).get(member) or getattr(cls, member)
        kinds = decorators(overloads[0])
        if "property" in kinds:
            assert isinstance(attribute, property), member
            continue
        assert isinstance(attribute, staticmethod) == ("staticmethod" in kinds), member
        function = getattr(cls, member)
        for overload in overloads:
            assert same_parameters(stub_parameters(overload), runtime_parameters(function), len(overloads) > 1), (
                member,
                stub_parameters(overload),
                runtime_parameters(function),
            )


def test_module_functions_have_the_stubs_parameters():
    for name, node in stub_top_level().items():
        if isinstance(node, ast.FunctionDef):
            assert same_parameters(stub_parameters(node), runtime_parameters(getattr(sightline, name))), name


def test_everything_public_has_a_docstring():
    assert sightline.__doc__ and sightline._sightline.__doc__
    for name in sightline.__all__:
        obj = getattr(sightline, name)
        if not callable(obj):
            continue
        assert obj.__doc__, name
        if isinstance(obj, type):
            for member, attribute in vars(obj).items():
                if public(member):
                    doc = attribute.__doc__ or ""
                    # pybind11 puts the signature first: a docstring is more than that line.
                    text = doc if isinstance(attribute, property) else "\n".join(doc.splitlines()[1:])
                    assert text.strip(), f"{name}.{member}"
