"""report.md: written from the table model (reporting.tables) and read back.

render() gives the text sim/output/report.cpp writes; parse_tables() reads any
report.md's pipe tables; run_facts() takes from it what metrics.json lacks.
Standard library only.
"""

import os

from reporting.tables import Table

VERDICT_HEADER = ["metric", "min", "max", "value", "verdict"]


def table_lines(table):
    lines = ["| " + " | ".join(table.header) + " |" if any(table.header) else "| | |",
             "|" + "---|" * len(table.header)]
    lines += ["| " + " | ".join(c.text for c in r) + " |" for r in table.rows]
    return "\n".join(lines) + "\n"


def block_text(block):
    return table_lines(block) if isinstance(block, Table) else block + "\n"


def render(sections):
    return "\n".join(s.heading + "\n\n" + "\n".join(block_text(b) for b in s.blocks)
                     for s in sections)


def split_row(line):
    return [c.strip() for c in line.strip()[1:-1].split(" | ")]


def parse_tables(text):
    """[(heading, header, rows)] for every pipe table, rows as lists of cell texts."""
    tables, heading, lines = [], "", text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("#"):
            heading = line.lstrip("#").strip()
        if line.startswith("|") and i + 1 < len(lines) and lines[i + 1].startswith("|---"):
            header = [] if line.strip() == "| | |" else split_row(line)
            rows, i = [], i + 2
            while i < len(lines) and lines[i].startswith("|"):
                rows.append(split_row(lines[i]))
                i += 1
            tables.append((heading, header, rows))
            continue
        i += 1
    return tables


def run_facts(out_dir):
    """The perception source and the expect verdicts from OUT_DIR/report.md."""
    path = os.path.join(out_dir, "report.md")
    facts = {"perception": "–", "verdicts": []}
    if not os.path.isfile(path):
        return facts
    with open(path, encoding="utf-8") as f:
        for heading, header, rows in parse_tables(f.read()):
            if header == VERDICT_HEADER:
                facts["verdicts"] = rows
            for r in rows:
                if not header and r[0] == "perception":
                    facts["perception"] = r[1]
    return facts
