"""junit.xml: one testcase per run (name = scenario + id), a failure per broken bound.

A crashed run is an error; baseline regressions and broken aggregate bounds are failures too,
so CI systems (Jenkins, GitLab, GitHub) show a sweep as a test suite.
"""

import xml.etree.ElementTree as ET

from batch import atomic


def build(name, rows, regressions, aggregate_failures):
    suite = ET.Element("testsuite", name=name)
    failures = errors = 0
    for row in rows:
        case = ET.SubElement(suite, "testcase", classname=f"{name}.{row['scenario']}",
                             name=f"{row['scenario']}:{row['id']}",
                             time=f"{row['wall_s'] or 0:.3f}")
        if row["status"] == "failed":
            errors += 1
            ET.SubElement(case, "error", message=f"run failed (exit status {row['exit_status']})"
                          ).text = f"rerun: {row['command']}"
            continue
        broken = [b for b in row["failed_bounds"].split("; ") if b]
        if row["status"] == "bound_failed" and not broken:
            broken = ["a bound failed (see the run's report.md)"]
        broken += [r.describe() for r in regressions.get(row["id"], [])]
        for message in broken:
            ET.SubElement(case, "failure", message=message).text = f"rerun: {row['command']}"
        failures += 1 if broken else 0
    for label, figure, bound, limit, value in aggregate_failures:
        case = ET.SubElement(suite, "testcase", classname=f"{name}.aggregate",
                             name=f"aggregate:{label}:{figure}", time="0")
        ET.SubElement(case, "failure", message=f"{figure} {bound} {limit}: got {value}")
        failures += 1
    suite.set("tests", str(len(suite)))
    suite.set("failures", str(failures))
    suite.set("errors", str(errors))
    return suite


def write(path, name, rows, regressions, aggregate_failures):
    suites = ET.Element("testsuites")
    suites.append(build(name, rows, regressions, aggregate_failures))
    ET.indent(suites)
    atomic.write_text(path, '<?xml version="1.0" encoding="UTF-8"?>\n'
                      + ET.tostring(suites, encoding="unicode") + "\n")
