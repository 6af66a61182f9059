"""HTML templates shared by the run report (scripts/report.py) and the sweep report
(scripts/batch/report.py): the page, its style sheet (screen and print), tables of the model
with one column group per run and a difference column, figures and videos.
Plain Python string templates; nothing is fetched when the page is viewed. Standard library.
"""

import html
from string import Template

from reporting.tables import MISSING, is_number

STYLE = """
:root{--ok:#1b7f3b;--bad:#b3261e;--rule:#c8c8c8;--muted:#555}
body{font:14px/1.4 system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;
 margin:1em auto;max-width:1300px;padding:0 .8em;color:#111}
h1{font-size:1.45em;margin:.2em 0}h2{font-size:1.2em;margin:1.2em 0 .4em;
 border-bottom:1px solid var(--rule)}h3{font-size:1em;margin:.8em 0 .3em}
table{border-collapse:collapse;margin:.3em 0 .8em;font-variant-numeric:tabular-nums}
td,th{border:1px solid var(--rule);padding:2px 7px;text-align:right;white-space:nowrap}
th{background:#f2f2f2;font-weight:600}tbody th,thead th:first-child{text-align:left}
tbody th{font-weight:normal}
thead th.run{background:#e4ecf7}thead th.delta,td.delta{background:#fbf3e0}
td.txt{text-align:left;white-space:normal;min-width:6em}
thead th.run,thead th.delta{white-space:normal}
table.compact td,table.compact th{padding:1px 4px;font-size:12px}
caption{caption-side:top;text-align:left;font-weight:600;
 padding-bottom:.2em}.note{color:var(--muted);font-size:.92em}
.verdict{border:2px solid var(--ok);border-radius:6px;padding:.6em 1em;margin-bottom:1em}
.verdict.fail{border-color:var(--bad);background:#fdf1f0}
.badge{display:inline-block;padding:0 .5em;border-radius:4px;color:#fff;font-weight:700;
 background:var(--ok)}.badge.fail,td.fail{background:var(--bad);color:#fff}
td.pass{color:var(--ok);font-weight:600}p.fail{color:var(--bad);font-weight:600}.summary{font-size:1.05em;margin:.3em 0}
.pair{display:flex;flex-wrap:wrap;gap:1.2em;align-items:flex-start}
.pair>.tables{flex:0 1 auto;max-width:100%;min-width:0;overflow-x:auto}
.pair>figure{flex:1 1 420px;margin:0;max-width:100%;min-width:0}
figure img,figure video{max-width:100%;height:auto;border:1px solid #ddd}
figcaption{font-size:.9em;color:var(--muted)}.media{display:flex;flex-wrap:wrap;gap:1em}
.media figure{flex:1 1 480px;margin:0}.frames img{width:24%;min-width:200px}
code{font-size:.95em}details>summary{cursor:pointer;font-weight:600;margin:.6em 0}
@media print{body{max-width:none;margin:0;font-size:10pt}video{display:none}
 .print-only{display:block!important}.pair{display:block}h2{break-after:avoid}
 table,figure{break-inside:avoid}details{display:block}a{color:inherit;text-decoration:none}
 .verdict{background:none!important}.media figure{flex:1 1 40%}}
.print-only{display:none}.scroll{max-width:100%;overflow-x:auto}
"""

DOCUMENT = Template("""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>$title</title><style>$style</style></head>
<body>
$body
</body></html>
""")


def esc(value):
    return html.escape("" if value is None else str(value))


def document(title, body):
    return DOCUMENT.substitute(title=esc(title), style=STYLE, body=body)


def cell_html(cell):
    """A model cell: `code` as <code>, **FAIL** as a red cell, words left-aligned."""
    t = cell.text
    if t.startswith("`") and t.endswith("`"):
        return "txt", f"<code>{esc(t[1:-1])}</code>"
    if t == "**FAIL**":
        return "fail", "FAIL"
    if t == "pass":
        return "pass", "pass"
    return ("" if is_number(cell.value) or t == MISSING else "txt"), esc(t)


def difference(first, last):
    """last − first, printed with the cells' decimals; '' when either is not a number."""
    if first is None or last is None or not (is_number(first.value) and is_number(last.value)):
        return ""
    d = max(first.decimals, last.decimals)
    text = f"{last.value - first.value:+.{d}f}"
    return f"{0:.{d}f}" if float(text) == 0 else text  # neither "+0.000" nor "-0.000"


def td(text, run, col, cls=""):
    cls_attr = f' class="{cls}"' if cls else ""
    return f'<td data-run="{run}" data-col="{esc(col)}"{cls_attr}>{text}</td>'


def merged_table(key, tables, labels, columns=None, caption="", delta=True):
    """One table of the model for several runs: the rows of all runs by label, a column group
    per run, and with several runs a difference column group (last − first) unless `delta` is
    false. tables: one Table (or None) per run; columns: the header names to show (default:
    all). Every cell names its run and column (data-run, data-col) for the checks."""
    present = [t for t in tables if t is not None]
    if not present:
        return ""
    header = present[0].header
    cols = columns or header[1:]
    index = [header.index(c, 1) for c in cols]  # header[0] names the rows (may be "")
    labels_in_order = []
    for t in present:
        for r in t.rows:
            if r[0].text not in labels_in_order:
                labels_in_order.append(r[0].text)
    by_run = [{r[0].text: r for r in t.rows} if t else {} for t in tables]
    several = len(tables) > 1
    compact = ' class="compact"' if several else ""
    out = [f'<div class="scroll"><table data-table="{esc(key)}"{compact}>']
    if caption:
        out.append(f"<caption>{esc(caption)}</caption>")
    out.append(head_html(header[0], cols, labels, several, delta))
    out.append("<tbody>")
    for label in labels_in_order:
        cells = [f'<tr data-row="{esc(label)}"><th scope="row">{esc(label)}</th>']
        for run, rows in enumerate(by_run):
            r = rows.get(label)
            for col, i in zip(cols, index):
                cls, text = cell_html(r[i]) if r else ("", "")
                cells.append(td(text, run, col, cls))
        if several and delta:
            first, last = by_run[0].get(label), by_run[-1].get(label)
            for col, i in zip(cols, index):
                d = difference(first[i] if first else None, last[i] if last else None)
                cells.append(td(esc(d), "delta", col, "delta"))
        out.append("".join(cells) + "</tr>")
    out.append("</tbody></table></div>")
    return "\n".join(out)


# Column names in the column groups of several runs (HTML; units in the table's caption).
SHORT = {"precision": "prec.", "E_θ avg (deg)": "E_θ<br>avg", "E_θ std (deg)": "E_θ<br>std",
         "E_v avg (m/s)": "E_v<br>avg", "E_v std (m/s)": "E_v<br>std", "moving TP": "moving<br>TP",
         "heading avg (deg)": "heading<br>avg", "heading std (deg)": "heading<br>std",
         "velocity avg (m/s)": "velocity<br>avg", "velocity std (m/s)": "velocity<br>std"}


def head_html(row_name, cols, labels, several, with_delta):
    delta = f"Δ {labels[-1]} − {labels[0]}" if several else ""
    groups_n = len(labels) + (1 if with_delta else 0)
    if not several:
        return ("<thead><tr><th>" + esc(row_name) + "</th>"
                + "".join(f"<th>{esc(c)}</th>" for c in cols) + "</tr></thead>")
    if len(cols) == 1:  # figure | value tables: the run names are the column names
        return ("<thead><tr><th>" + esc(row_name) + "</th>"
                + "".join(f'<th class="run">{esc(lab)}</th>' for lab in labels)
                + (f'<th class="delta">{esc(delta)}</th>' if with_delta else "")
                + "</tr></thead>")
    groups = "".join(f'<th class="run" colspan="{len(cols)}">{esc(lab)}</th>' for lab in labels)
    if with_delta:
        groups += f'<th class="delta" colspan="{len(cols)}">{esc(delta)}</th>'
    names = "".join(f"<th>{SHORT.get(c, esc(c))}</th>" for c in cols) * groups_n
    return (f'<thead><tr><th rowspan="2">{esc(row_name)}</th>{groups}</tr>'
            f"<tr>{names}</tr></thead>")


def simple_table(headers, rows):
    """A plain table of already-escaped cells (the sweep report's grid points and failures)."""
    head = "".join(f"<th>{esc(h)}</th>" for h in headers)
    body = "".join("<tr>" + "".join(f"<td>{cell}</td>" for cell in row) + "</tr>"
                   for row in rows)
    return (f'<div class="scroll"><table><thead><tr>{head}</tr></thead><tbody>{body}</tbody>'
            "</table></div>")


def figure(src, caption, alt=None):
    return (f'<figure><img src="{esc(src)}" alt="{esc(alt or caption)}">'
            f"<figcaption>{esc(caption)}</figcaption></figure>")


def pair(tables_html, figures_html):
    return f'<div class="pair"><div class="tables">{tables_html}</div>{figures_html}</div>'


def video(src, poster, caption):
    poster_attr = f' poster="{esc(poster)}"' if poster else ""
    still = (f'<img class="print-only" src="{esc(poster)}" alt="{esc(caption)}, first frame">'
             if poster else "")
    return (f'<figure><video controls muted loop preload="metadata" src="{esc(src)}"'
            f"{poster_attr}></video>{still}<figcaption>{esc(caption)}</figcaption></figure>")
