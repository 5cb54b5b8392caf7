"""The generated report: figures with captions, the verdict summary and the audit table.

Two renderings of the same content: results/report/index.html (opens in a browser) and
results/report/README.md (renders on a code host).  Figures are linked, not copied.
"""
from __future__ import annotations

import html
import re
from pathlib import Path

import pandas as pd
from docutils.core import publish_parts

from dipteran.audit.engine import VERDICTS
from dipteran.pipeline.io import write_text

TITLE = "dipteran — Han & Zhang, rebuilt and audited"


def _rst_to_md(rst: str) -> str:
    return re.sub(r"``([^`]+)``", r"`\1`", rst).replace("\\|", "|")


def _rst_to_html(rst: str) -> str:
    return publish_parts(rst, writer="html5",
                         settings_overrides={"report_level": 5})["body"]


def _verdict_lines(audit: pd.DataFrame) -> list[str]:
    counts = audit["verdict"].value_counts()
    lines = [f"{len(audit)} printed parts audited: " +
             ", ".join(f"{int(counts.get(v, 0))} {v}" for v in VERDICTS) + "."]
    for verdict in ("disagrees", "agrees_up_to"):
        eqs = audit.loc[audit["verdict"] == verdict, "equation"].tolist()
        if eqs:
            lines.append(f"{verdict}: " + ", ".join(eqs) + ".")
    return lines


def build(figures: dict[str, str], caption_dir: Path, audit_csv: Path, derivations: Path,
          out_html: Path, out_md: Path):
    """Write the report; figures maps target name -> paper section (the grouping)."""
    audit = pd.read_csv(audit_csv, keep_default_na=False)
    captions = {f: Path(caption_dir, f"{f}.rst").read_text() for f in figures}
    summary = _verdict_lines(audit)
    md = [f"# {TITLE}", "", "## Verdicts so far", ""] + [f"- {s}" for s in summary]
    md += ["", "Full table: [equation_audit.md](../tables/equation_audit.md) "
           "([CSV](../tables/equation_audit.csv)); every derived expression: "
           "[derivations.md](../derivations/derivations.md).", ""]
    body = [f"<h1>{html.escape(TITLE)}</h1>", "<h2>Verdicts so far</h2><ul>"]
    body += [f"<li>{html.escape(s)}</li>" for s in summary] + ["</ul>"]
    for section in dict.fromkeys(figures.values()):
        md += [f"## {section}", ""]
        body.append(f"<h2>{html.escape(section)}</h2>")
        for fig in (f for f, s in figures.items() if s == section):
            md += [f"### {fig}", "", f"![{fig}](../figures/{fig}.png)", "",
                   _rst_to_md(captions[fig]).strip(), "",
                   f"Data: [{fig}.csv](../data/{fig}.csv) · vector: [{fig}.svg](../figures/{fig}.svg)", ""]
            body += [f'<h3 id="{fig}">{fig}</h3>',
                     f'<img src="../figures/{fig}.png" alt="{fig}" style="max-width:100%">',
                     _rst_to_html(captions[fig]),
                     f'<p>Data: <a href="../data/{fig}.csv">{fig}.csv</a> · '
                     f'<a href="../figures/{fig}.svg">SVG</a></p>']
    md += ["## Audit of the printed equations", "",
           "| eq. | verdict | note |", "|---|---|---|"]
    md += [f"| {r.equation} | {r.verdict} | {r.note.replace('|', '/')} |"
           for r in audit.itertuples()]
    cols = ["equation", "verdict", "printed", "derived", "counterexample", "note"]
    body += ["<h2>Audit of the printed equations</h2>",
             '<table border="1" cellspacing="0" cellpadding="3"><tr>' +
             "".join(f"<th>{c}</th>" for c in cols) + "</tr>"]
    body += ["<tr>" + "".join(
        f"<td class='{getattr(r, 'verdict')}'>{html.escape(str(getattr(r, c)))}</td>"
        if c == "verdict" else f"<td><code>{html.escape(str(getattr(r, c)))}</code></td>"
        if c in ("printed", "derived") else f"<td>{html.escape(str(getattr(r, c)))}</td>"
        for c in cols) + "</tr>" for r in audit.itertuples()]
    body.append("</table>")
    style = ("body{font-family:sans-serif;max-width:70em;margin:auto;padding:1em}"
             "td{vertical-align:top;font-size:80%}.disagrees{background:#fcc}"
             ".agrees_up_to{background:#ffd}.agrees{background:#dfd}")
    page = (f"<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>{html.escape(TITLE)}"
            f"</title><style>{style}</style></head><body>\n" + "\n".join(body) +
            "\n</body></html>\n")
    write_text(out_html, page)
    write_text(out_md, "\n".join(md) + "\n")
