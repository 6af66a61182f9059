"""YAML with the line and column of every key and value, for located error messages.

Errors read `FILE:LINE:COL: key 'a.b': message`, as the scenario loader's do.
"""

import yaml


class SweepError(Exception):
    """Bad input: a sweep file, a command-line value or a scenario that does not validate."""


class Mark:
    """A 1-based line and column in a file (yaml's marks are 0-based)."""

    def __init__(self, file, line=0, column=0):
        self.file = file
        self.line = line
        self.column = column

    @staticmethod
    def of(file, yaml_mark):
        return Mark(file, yaml_mark.line + 1, yaml_mark.column + 1)

    def __str__(self):
        return f"{self.file}:{self.line}:{self.column}" if self.line > 0 else self.file


def fail(mark, key, message):
    raise SweepError(f"{mark}: key '{key}': {message}")


class MarkedMap(dict):
    """A mapping that remembers where each key and each value stood."""

    def __init__(self, mark):
        super().__init__()
        self.mark = mark
        self.key_marks = {}
        self.value_marks = {}


class MarkedList(list):
    def __init__(self, mark):
        super().__init__()
        self.mark = mark
        self.item_marks = []


def mark_of(container, key):
    """Where a value stands: its own mark when it is a map or list, else the recorded one."""
    value = container[key]
    if isinstance(value, (MarkedMap, MarkedList)):
        return value.mark
    if isinstance(container, MarkedMap):
        return container.value_marks[key]
    return container.item_marks[key]


def load(path):
    """The document at path as MarkedMap / MarkedList / scalars; SweepError when malformed."""
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise SweepError(f"{path}: cannot read: {e.strerror}") from e
    loader = yaml.SafeLoader(text)
    try:
        node = loader.get_single_node()
        if node is None:
            raise SweepError(f"{path}: the sweep file is empty")
        return _convert(loader, node, path, "")
    except yaml.MarkedYAMLError as e:
        mark = Mark.of(path, e.problem_mark) if e.problem_mark else Mark(path)
        raise SweepError(f"{mark}: {e.problem}") from e
    finally:
        loader.dispose()


def _convert(loader, node, path, key_path):
    if isinstance(node, yaml.MappingNode):
        out = MarkedMap(Mark.of(path, node.start_mark))
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            if not isinstance(key, (str, int, float)):
                fail(Mark.of(path, key_node.start_mark), key_path, "keys must be scalars")
            key = str(key)
            child_path = f"{key_path}.{key}" if key_path else key
            if key in out:
                fail(Mark.of(path, key_node.start_mark), child_path,
                     f"duplicate key (first at line {out.key_marks[key].line})")
            out[key] = _convert(loader, value_node, path, child_path)
            out.key_marks[key] = Mark.of(path, key_node.start_mark)
            out.value_marks[key] = Mark.of(path, value_node.start_mark)
        return out
    if isinstance(node, yaml.SequenceNode):
        out = MarkedList(Mark.of(path, node.start_mark))
        for index, item in enumerate(node.value):
            out.append(_convert(loader, item, path, f"{key_path}[{index}]"))
            out.item_marks.append(Mark.of(path, item.start_mark))
        return out
    return loader.construct_object(node, deep=True)
