"""The generated report, the front door of the results: what this is, the status of every paper
figure, the verdict counts, a sortable and filterable audit table, the provenance, then every
figure with its caption, data, rule, module and the audit rows it illustrates; and an erratum
page for the paper's readers.

Renderings: results/report/index.html and erratum.html (open in a browser; no network needed:
formulas are MathML rendered from the audit's sympy expressions, the table script is inline),
and results/report/README.md (renders on a code host). Figures are linked, not copied. Every
status and every row is computed from the configured figures, their captions and the audit
table; nothing here is typed beside its evidence.
"""
from __future__ import annotations

import html
import json
import re
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import sympy as sp
from dipteran.pipeline import safeyaml
from docutils.core import publish_parts
from sympy.parsing.sympy_parser import parse_expr

from dipteran.audit.engine import VERDICTS
from dipteran.pipeline.io import write_text
from dipteran.pipeline.provenance import (BENCH_FIGURES, NOT_DRAWN_SERIES, bench_outputs,
                                          check_one_data)

TITLE = "dipteran — Han & Zhang, rebuilt and audited"
INTRO = ("A reproducible, self-verifying replication of Y. Han and Z. Zhang, <i>Nonlinear "
         "vibration of a dipteran flight robot system with rotational geometric "
         "nonlinearity</i>. The mechanism is written once as a Lagrangian; every equation, "
         "number and figure here is derived and computed from it, and every numbered equation "
         "of the paper is checked against that derivation.")
#: figure status, decided from what exists (see `figure_status`)
STATUSES = ("reproduced", "reproduced with differences", "not reproducible", "pending")
#: the caption sentence that says how a figure departs from the paper
DIFFERS = re.compile(r"(^|[.!?]\s+)Differs\b", re.M)
#: the non-agreeing verdicts the erratum lists, most consequential first
ERRATA = ("disagrees", "agrees_up_to")
_FUNCS = {"sin", "cos", "tan", "sqrt", "exp", "log", "tanh", "cosh", "sinh", "sech", "csch",
          "coth", "acos", "asin", "atan", "Abs", "Eq", "Matrix", "Integral", "pi", "Piecewise",
          "sign", "re", "im", "Derivative", "oo", "Rational", "Float", "Integer"}


@dataclass(frozen=True)
class Figure:
    """One built figure: target name, paper number (None for extensions), section, caption."""
    name: str
    number: int | None
    section: str
    caption: str
    module: str

    @property
    def title(self) -> str:
        """The caption's bold first sentence without its 'Fig. N —' prefix."""
        m = re.match(r"\s*\*\*(.+?)\*\*", self.caption, re.S)
        text = " ".join(m.group(1).split()) if m else self.name
        return re.sub(r"^(Fig\.\s*\d+|ext_\w+)\s*[—-]\s*", "", text).rstrip(".")

    @property
    def heading(self) -> str:
        return (f"Fig. {self.number} — {self.title}" if self.number is not None
                else f"{self.name} — {self.title}")

    @property
    def differs(self) -> bool:
        return bool(DIFFERS.search(self.caption))


def _figures(figures: dict[str, str], caption_dir: Path) -> list[Figure]:
    out = []
    for name, section in figures.items():
        m = re.fullmatch(r"fig(\d+)", name)
        out.append(Figure(name, int(m.group(1)) if m else None, section,
                          Path(caption_dir, f"{name}.rst").read_text(),
                          f"workflow/dipteran/figures/{name}.py"))
    return out


def figure_status(number: int, paper: dict, built: dict[int, Figure],
                  audit: pd.DataFrame | None = None) -> tuple[str, str]:
    """(status, remark) of paper figure `number`: built, and with differences where its caption
    names them or an audit row it illustrates does not agree; not built and photographs only;
    or pending."""
    photos = paper.get("photographs", [])
    remark = f"panels ({', '.join(photos)}) are photographs" if photos else ""
    if number in built:
        fig = built[number]
        rows = [] if audit is None else illustrated_rows(audit, fig)
        wrong = audit is not None and audit.loc[audit["equation"].isin(rows), "verdict"].isin(
            ERRATA).any()
        status = STATUSES[1] if fig.differs or wrong else STATUSES[0]
        return status, remark
    return (STATUSES[2], remark) if photos == ["all"] else (STATUSES[3], remark)


# -- formulas ---------------------------------------------------------------------------------
def mathml(text: str) -> str:
    """Presentation MathML of an audit expression (sympy's printed form), or the text in <code>
    where it does not parse."""
    if not text:
        return ""
    names = {t: sp.Symbol(t) for t in re.findall(r"[A-Za-z_]\w*", text) if t not in _FUNCS}
    try:
        expr = parse_expr(text, local_dict=names)
        return f"<math display='block'>{sp.mathml(expr, printer='presentation')}</math>"
    except Exception:  # noqa: BLE001  (any unparsable text is shown as code)
        return f"<code>{html.escape(text)}</code>"


def _rst_to_md(rst: str) -> str:
    return re.sub(r"``([^`]+)``", r"`\1`", rst).replace("\\|", "|")


def _rst_to_html(rst: str) -> str:
    return publish_parts(rst, writer="html5", settings_overrides={"report_level": 5})["body"]


# -- what illustrates what -----------------------------------------------------------------------
def _equations_in(caption: str) -> set[str]:
    """Equation numbers a caption cites: 'Eq. (14)', 'Eqs. (56), (57)', '(13b)'."""
    out = set()
    for group in re.findall(r"Eqs?\.\s*((?:\(\d+[a-z]?\)(?:,\s*|\s*(?:and|–|-)\s*)?)+)", caption):
        out.update(re.findall(r"\((\d+[a-z]?)\)", group))
    return out


def illustrated_rows(audit: pd.DataFrame, fig: Figure) -> list[str]:
    """Audit rows a figure illustrates: rows whose note names the figure, and rows of the
    equations its caption cites."""
    cited = _equations_in(fig.caption)
    named = audit["note"].str.contains(rf"\b{fig.name}\b", regex=True)
    base = audit["equation"].str.extract(r"^(\d+[a-z]?)", expand=False)
    return audit.loc[named | base.isin(cited), "equation"].tolist()


def errata(audit: pd.DataFrame, figs: list[Figure]) -> pd.DataFrame:
    """Every row that disagrees or agrees only up to something, with the figures it affects,
    ordered by consequence: disagrees first, then by how many figures it affects, then in the
    paper's order."""
    rows = audit[audit["verdict"].isin(ERRATA)].copy()
    affects = {r: [] for r in rows["equation"]}
    for fig in figs:
        for eq in illustrated_rows(rows, fig):
            affects[eq].append(fig.name)
    rows["figures"] = [", ".join(affects[e]) for e in rows["equation"]]
    rows["rank_verdict"] = rows["verdict"].map(ERRATA.index)
    rows["rank_figures"] = [-len(affects[e]) for e in rows["equation"]]
    rows["order"] = range(len(rows))
    return rows.sort_values(["rank_verdict", "rank_figures", "order"]).drop(
        columns=["rank_verdict", "rank_figures", "order"])


# -- notebooks ------------------------------------------------------------------------------------
def notebook_sections(notebook_dir: Path) -> dict[str, list[str]]:
    """notebook file -> the paper sections its title names ('Sections 3–4', 'Section 5.2')."""
    out = {}
    for nb in sorted(Path(notebook_dir).glob("*.py")):
        head = next((ln for ln in nb.read_text().splitlines() if ln.startswith("# # ")), "")
        m = re.search(r"Sections?\s+([\d.,\s–-]+(?:and\s+[\d.]+)?)", head)
        if not m:
            continue
        secs = []
        for part in re.split(r",|\band\b", m.group(1)):
            lo_hi = [p.strip() for p in re.split(r"[–-]", part) if p.strip()]
            if len(lo_hi) == 2 and lo_hi[0].isdigit() and lo_hi[1].isdigit():
                secs += [str(s) for s in range(int(lo_hi[0]), int(lo_hi[1]) + 1)]
            else:
                secs += lo_hi
        out[nb.name] = secs
    return out


def notebooks_for(section: str, sections: dict[str, list[str]]) -> list[str]:
    """Notebooks that cover a figure section such as 'Section 5.1: free vibration'."""
    m = re.search(r"Section\s+([\d.]+)", section)
    if not m:
        return []
    num = m.group(1)
    return [nb for nb, secs in sections.items()
            if any(num == s or num.startswith(s + ".") or s.startswith(num + ".") for s in secs)]


# -- the pages ------------------------------------------------------------------------------------
_STYLE = """
body{font-family:DejaVu Sans,sans-serif;max-width:72em;margin:auto;padding:1em;line-height:1.35}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #bbb;padding:.2em .4em;
vertical-align:top;font-size:85%}th{background:#eee}th.sortable{cursor:pointer}
.disagrees{background:#fcc}.agrees_up_to{background:#ffd}.agrees{background:#dfd}
.pending{background:#eef}.definition{background:#f4f4f4}
.status-reproduced{background:#dfd}.status-reproduced-with-differences{background:#ffd}
.status-not-reproducible{background:#eee}.status-pending{background:#eef}
.provenance code{font-size:85%}#audit code{white-space:pre-wrap;word-break:break-all}
#audit td{max-width:22em;overflow-wrap:anywhere}figure{margin:1em 0}img{max-width:100%}
nav ul{columns:2}.counts span{margin-right:1em}
"""
_SCRIPT = """
function sortTable(th){const t=th.closest('table'),i=[...th.parentNode.children].indexOf(th),
b=t.tBodies[0],asc=th.dataset.asc!=='1';[...t.querySelectorAll('th')].forEach(h=>delete h.dataset.asc);
th.dataset.asc=asc?'1':'0';const key=r=>r.children[i].dataset.key??r.children[i].textContent;
const cmp=(x,y)=>{const a=key(x),c=key(y),na=parseFloat(a),nc=parseFloat(c);
return (!isNaN(na)&&!isNaN(nc)&&na!==nc)?na-nc:a.localeCompare(c,undefined,{numeric:true});};
[...b.rows].sort((x,y)=>asc?cmp(x,y):cmp(y,x)).forEach(r=>b.appendChild(r));}
function filterTable(){const q=document.getElementById('audit-filter').value.toLowerCase(),
v=document.getElementById('audit-verdict').value;let n=0;
document.querySelectorAll('#audit tbody tr').forEach(r=>{const ok=(!v||r.dataset.verdict===v)&&
r.textContent.toLowerCase().includes(q);r.style.display=ok?'':'none';n+=ok;});
document.getElementById('audit-shown').textContent=n;}
"""


def _page(title: str, body: list[str], script: bool = False) -> str:
    js = f"<script>{_SCRIPT}</script>" if script else ""
    return (f"<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'>"
            f"<title>{html.escape(title)}</title><style>{_STYLE}</style>{js}</head><body>\n"
            + "\n".join(body) + "\n</body></html>\n")


def _counts(audit: pd.DataFrame) -> dict[str, int]:
    c = audit["verdict"].value_counts()
    return {v: int(c.get(v, 0)) for v in VERDICTS}


def _status_rows(paper: dict, figs: list[Figure], audit: pd.DataFrame):
    built = {f.number: f for f in figs if f.number is not None}
    for number in sorted(paper):
        status, remark = figure_status(number, paper[number], built, audit)
        link = built[number].name if number in built else None
        yield number, paper[number], status, remark, link


def machine_line(m: dict) -> str:
    """The numeric profile the results were made under (`pipeline.machine.effective`), one
    line: what decides their bits, the same on every machine of the byte-identical layer."""
    np_ = m["numpy_dispatch"]
    blas = "; ".join(f"{b['library']} {b['version']} {b['core']} kernels, {b['threads']} thread"
                     for b in m["blas"])
    return (f"{m['system']} {m['architecture']}, {m['libc']}; numpy loops: baseline "
            f"{'+'.join(np_['baseline'])}, dispatched {'+'.join(np_['in_effect']) or 'none'}; "
            f"BLAS: {blas}; numba target {m['numba_cpu']}; libm "
            f"{m['libm_hwcaps'] or 'as the machine chooses'}; machine pins {m['pins']}")


def _provenance_html(prov: dict) -> list[str]:
    pkgs = ", ".join(f"{k} {v}" for k, v in prov["packages"].items())
    return ["<h2 id='provenance'>Provenance</h2><ul class='provenance'>",
            f"<li>source tree: <code>sha256 {prov['source']}</code> (every file the pipeline "
            "reads, results/ excluded; <code>python -m dipteran.pipeline.provenance</code> "
            "prints it for a checkout)</li>",
            f"<li>config: <code>sha256 {prov['config']}</code></li>",
            f"<li>pinned packages (requirements.lock): {html.escape(pkgs)}</li>",
            f"<li>numeric profile (<code>dipteran.pipeline.machine</code>): "
            f"{html.escape(machine_line(prov['machine']))}</li>",
            "<li>rebuild everything: <code>make</code>; one figure: "
            "<code>.venv/bin/snakemake --cores 2 fig05</code> (any target name below); "
            "check: <code>make test</code></li></ul>"]


def _audit_table_html(audit: pd.DataFrame) -> list[str]:
    cols = ["equation", "verdict", "printed", "derived", "counterexample", "note"]
    opts = "".join(f"<option value='{v}'>{v}</option>" for v in VERDICTS)
    out = ["<h2 id='audit-table'>Audit of the printed equations</h2>",
           "<p><label>filter <input id='audit-filter' type='search' oninput='filterTable()'>"
           "</label> <label>verdict <select id='audit-verdict' onchange='filterTable()'>"
           f"<option value=''>all</option>{opts}</select></label> "
           f"<span id='audit-shown'>{len(audit)}</span> of {len(audit)} rows shown; click a "
           "heading to sort.</p>",
           "<table id='audit'><thead><tr>" +
           "".join(f"<th class='sortable' onclick='sortTable(this)'>{c}</th>" for c in cols) +
           "</tr></thead><tbody>"]
    for i, r in enumerate(audit.itertuples()):
        cells = [f"<td data-key='{i:04d}'>{html.escape(r.equation)}</td>",
                 f"<td class='{r.verdict}'>{r.verdict}</td>"]
        cells += [f"<td><code>{html.escape(str(getattr(r, c)))}</code></td>"
                  for c in ("printed", "derived")]
        cells += [f"<td>{html.escape(str(getattr(r, c)))}</td>" for c in ("counterexample", "note")]
        out.append(f"<tr data-verdict='{r.verdict}'>" + "".join(cells) + "</tr>")
    return out + ["</tbody></table>"]


def _figure_html(fig: Figure, audit: pd.DataFrame, rule_of: dict, sections: dict) -> list[str]:
    rows = illustrated_rows(audit, fig)
    rest = " ".join(re.sub(r"^\s*\*\*.+?\*\*", "", fig.caption, flags=re.S).split())
    first = re.split(r"(?<=\.)\s", re.sub(r"[*`\\]", "", rest))[0] if rest else ""
    alt = f"{fig.heading}. {first}".strip()
    nbs = notebooks_for(fig.section, sections)
    return [f"<section id='{fig.name}'><h3>{html.escape(fig.heading)}</h3><figure>",
            f"<img src='../figures/{fig.name}.png' alt='{html.escape(alt, quote=True)}'>",
            "</figure>", _rst_to_html(fig.caption),
            f"<p>Data: <a href='../data/{fig.name}.csv'>{fig.name}.csv</a> · "
            f"vector: <a href='../figures/{fig.name}.svg'>{fig.name}.svg</a> · rule "
            f"<code>{rule_of.get(fig.name, fig.name)}</code> · module <code>{fig.module}</code>"
            + (" · notebook " + ", ".join(f"<code>notebooks/{n}</code>" for n in nbs) if nbs else "")
            + "</p>",
            "<p>Audit rows it illustrates: " + (", ".join(
                f"<a href='#row-{html.escape(e)}'>{html.escape(e)}</a>" for e in rows)
                if rows else "none") + "</p></section>"]


def build(figures: dict[str, str], caption_dir: Path, audit_csv: Path, derivations: Path,
          out_html: Path, out_md: Path, out_erratum: Path | None = None,
          paper_figures: Path | None = None, provenance: dict | None = None,
          notebook_dir: Path | None = None, extra_sections: list[tuple[str, str, str]] = ()):
    """Write the report. figures: target name -> paper section (the grouping, in order);
    extra_sections: (anchor, title, html body) appended before the audit table (e.g. the
    comparison of theory with bench data)."""
    audit = pd.read_csv(audit_csv, keep_default_na=False)
    experiment = experiment_section(Path(audit_csv).parent)
    if experiment:
        extra_sections = [*extra_sections, experiment[:3]]
    figs = _figures(figures, caption_dir)
    paper = safeyaml.load_file(paper_figures) if paper_figures else {}
    sections = notebook_sections(notebook_dir) if notebook_dir else {}
    counts = _counts(audit)
    rule_of = {f.name: f.name for f in figs}
    err = errata(audit, figs)

    body = [f"<h1>{html.escape(TITLE)}</h1>", f"<p>{INTRO}</p>",
            "<p class='counts'><b>Verdicts</b> on the paper's printed equations: " +
            "".join(f"<span class='{v}'>{n} {v}</span>" for v, n in counts.items()) +
            f" — <a href='#audit-table'>the table</a>, <a href='erratum.html'>the erratum</a>, "
            "<a href='../derivations/derivations.md'>every derivation</a>, "
            "<a href='../tables/equation_audit.csv'>CSV</a>.</p>"]
    if paper:
        body += ["<h2 id='status'>The paper's figures</h2><table><thead><tr><th>Fig.</th>"
                 "<th>paper section</th><th>title</th><th>status</th><th>remark</th></tr>"
                 "</thead><tbody>"]
        for number, info, status, remark, link in _status_rows(paper, figs, audit):
            cell = f"<a href='#{link}'>{number}</a>" if link else str(number)
            body.append(f"<tr><td>{cell}</td><td>{info['section']}</td>"
                        f"<td>{html.escape(info['title'])}</td><td class='status-"
                        f"{status.replace(' ', '-')}'>{status}</td><td>{html.escape(remark)}"
                        "</td></tr>")
        body.append("</tbody></table>")
    if provenance:
        body += _provenance_html(provenance)
    body.append("<nav><h2>Contents</h2><ul>" + "".join(
        f"<li><a href='#{f.name}'>{html.escape(f.heading)}</a></li>" for f in figs) +
        "".join(f"<li><a href='#{a}'>{html.escape(t)}</a></li>" for a, t, _ in extra_sections) +
        "<li><a href='#audit-table'>Audit of the printed equations</a></li></ul></nav>")
    for section in dict.fromkeys(figures.values()):
        nbs = notebooks_for(section, sections)
        body.append(f"<h2>{html.escape(section)}</h2>" + (
            "<p>Inspect it in " + ", ".join(f"<code>notebooks/{n}</code>" for n in nbs) +
            " (<code>make lab</code>).</p>" if nbs else ""))
        for fig in (f for f in figs if f.section == section):
            body += _figure_html(fig, audit, rule_of, sections)
    for anchor, title, inner in extra_sections:
        body += [f"<h2 id='{anchor}'>{html.escape(title)}</h2>", inner]
    table = _audit_table_html(audit)
    table = [re.sub(r"<tr data-verdict='(\w+)'><td data-key='(\d+)'>([^<]+)</td>",
                    lambda m: f"<tr id='row-{m.group(3)}' data-verdict='{m.group(1)}'>"
                              f"<td data-key='{m.group(2)}'>{m.group(3)}</td>", ln)
             for ln in table]
    write_text(out_html, _page(TITLE, body + table, script=True))
    if out_erratum is not None:
        write_text(out_erratum, _erratum_page(err))
    write_text(out_md, _markdown(figs, audit, counts, paper, err, provenance,
                                 experiment[3] if experiment else ()))


# -- theory against experiment (tables written by workflow/rules/experiment.smk) -------------
EXPERIMENT_ANCHOR, EXPERIMENT_TITLE = "experiment", "Theory against experiment"


#: the model classes a bench folder is fitted with (its sidecars' `model`)
MODELS = {"dipteran": "the mechanism of Fig. 1(c) with its geometry, system (10)",
          "duffing": "the cubic double well x'' + c x' + k1 x + k3 x^3 = -a_b(t) (SI units), "
                     "for a bench without this geometry"}
SHIPPED = "data/experimental"


def _not_drawn(data_dir: Path) -> dict[str, str]:
    """Bench figure -> why it was not drawn from the folder (its table says so)."""
    out = {}
    for name in BENCH_FIGURES:
        f = data_dir / f"{name}.csv"
        if f.exists():
            series = pd.read_csv(f, usecols=["series"])["series"]
            why = [v[len(NOT_DRAWN_SERIES):] for v in series
                   if str(v).startswith(NOT_DRAWN_SERIES)]
            if why:
                out[name] = why[0]
    return out


def experiment_section(tables_dir: Path):
    """(anchor, title, html, markdown lines) of the bench comparison, read from
    TABLES/experiment_residuals.csv, ../experiment/fit.csv, records.csv and meta.json; None if
    the bench rules did not run.  Only files marked synthetic in their sidecars are labelled
    SYNTHETIC; the model class of the fits, every poor fit (identify.quality), every parameter
    the data leave open and every figure that could not be drawn are stated."""
    res_csv = Path(tables_dir) / "experiment_residuals.csv"
    results = Path(tables_dir).parent
    fit_csv = results / "experiment" / "fit.csv"
    if not (res_csv.exists() and fit_csv.exists()):
        return None
    if (bench := bench_outputs(results)) is not None:   # once they record it
        check_one_data(bench)             # outputs of different bench data: ValueError
    res, fit = pd.read_csv(res_csv), pd.read_csv(fit_csv)
    meta = json.loads((results / "experiment" / "meta.json").read_text())
    records = results / "experiment" / "records.csv"
    rec = pd.read_csv(records) if records.exists() else pd.DataFrame()
    n_syn, n_all = len(meta["synthetic"]), len(meta["files"])
    tag = ("SYNTHETIC data (virtual prototype)" if n_syn == n_all else
           f"bench data, {n_syn} of {n_all} files SYNTHETIC" if n_syn else "bench data")
    kinds = ", ".join(f"{n} {k}" for k, n in meta["kinds"].items() if n)
    lead = [f"Folder {meta['folder']} (data hash {meta['data_hash']}): {kinds}; {tag}.",
            f"Model class: {meta['model']} — {MODELS[meta['model']]}."]
    if n_syn == n_all:
        lead.append("The data are SYNTHETIC: they exercise the pipeline and validate nothing "
                    "about the paper.")
    if meta["folder"] != SHIPPED:
        lead.append(f"The captions of Figs. 22–24 describe the shipped set ({SHIPPED}), not "
                    "this folder; the figures and tables here are drawn from this folder.")
    poor = res[res["quality"] != "good"]
    lead += [f"{r.data_set} against {r.fit}: {r.quality} ({r.flags})." for r in poor.itertuples()]
    open_ = fit[~fit["determined"].astype(str).str.startswith(("yes", "held"))]
    lead += [f"{r.parameter} ({r.data_set} fit) is not determined by the data: {r.determined}; "
             f"most correlated with {r.correlation}." for r in open_.itertuples()]
    lead += [f"{name} is not drawn: {why}." for name, why in _not_drawn(results / "data").items()]
    r_cols = ["data_set", "fit", "n", "rmse", "r2", "chi2_dof", "runs_z", "quality", "flags"]
    f_cols = ["data_set", "parameter", "value", "stderr_covariance", "stderr_bootstrap", "truth",
              "determined", "correlation"]
    c_cols = ["file", "Omega", "level", "amplitude", "u_amplitude", "phase", "motion", "well",
              "samples_per_period", "channels_disagree"]

    def fmt(v):
        return f"{v:.4g}" if isinstance(v, float) else str(v)

    def table_html(frame, cols):
        return ("<table><thead><tr>" + "".join(f"<th>{c}</th>" for c in cols) + "</tr></thead>"
                "<tbody>" + "".join("<tr>" + "".join(f"<td>{html.escape(fmt(getattr(r, c)))}</td>"
                                                     for c in cols) + "</tr>"
                                    for r in frame.itertuples()) + "</tbody></table>")

    def table_md(frame, cols):
        return ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)] + [
            "| " + " | ".join(fmt(getattr(r, c)) for c in cols) + " |" for r in frame.itertuples()]

    res, fit = res.fillna(""), fit.fillna({"correlation": ""})
    title = f"{EXPERIMENT_TITLE} ({'SYNTHETIC' if n_syn == n_all else 'bench'} data)"
    units = ("RMSE in the units of system (10) (moment: 2kl²; angle: rad)"
             if meta["model"] == "dipteran" else "RMSE in SI units (m)")
    body = ("".join(f"<p>{html.escape(x)}</p>" for x in lead) +
            f"<p>{units}, R², χ²/dof with each reading's uncertainty, the runs z of the "
            "residuals' signs; quality by the thresholds of dipteran.experiment.identify.</p>" +
            table_html(res, r_cols) +
            "<h3>Fitted parameters (standard errors: covariance, bootstrap)</h3>" +
            table_html(fit, f_cols))
    md = [f"## {title}", "", *[x + "  " for x in lead], "", *table_md(res, r_cols), "",
          "Fitted parameters (standard errors from the covariance and a bootstrap" +
          ("; `truth`: the virtual prototype's value" if n_syn else "") + "):", "",
          *table_md(fit, f_cols), ""]
    if len(rec):
        body += "<h3>Raw forced records</h3>" + table_html(rec, c_cols)
        md += ["Raw forced records:", "", *table_md(rec, c_cols), ""]
    return EXPERIMENT_ANCHOR, title, body, md


def _erratum_page(err: pd.DataFrame) -> str:
    body = ["<h1>Erratum to Han &amp; Zhang, generated from the audit</h1>",
            "<p>Every numbered equation whose printed form disagrees with the derivation, or "
            "agrees only up to a named change, with the printed and the corrected (derived) "
            "form, a numeric counterexample and the figures it affects; most consequential "
            "first (disagreements, then by the number of figures affected). "
            "<a href='index.html'>Back to the report</a>.</p>"]
    for r in err.itertuples():
        figs = ", ".join(f"<a href='index.html#{f}'>{f}</a>" for f in r.figures.split(", ") if f)
        body += [f"<section id='eq-{html.escape(r.equation)}'><h2>Eq. ({html.escape(r.equation)})"
                 f" — <span class='{r.verdict}'>{r.verdict.replace('_', ' ')}</span></h2>",
                 "<p>As printed:</p>", mathml(r.printed), "<p>Corrected (derived):</p>",
                 mathml(r.derived),
                 f"<p>Counterexample: {html.escape(r.counterexample)}</p>",
                 f"<p>Why: {html.escape(r.note)}</p>",
                 f"<p>Figures affected: {figs or 'none'}</p></section>"]
    return _page("Erratum — Han & Zhang", body)


def _markdown(figs, audit, counts, paper, err, provenance, experiment=()) -> str:
    md = [f"# {TITLE}", "", re.sub(r"</?i>", "*", INTRO), "",
          "**Verdicts:** " + ", ".join(f"{n} {v}" for v, n in counts.items()) +
          ". Full table: [equation_audit.md](../tables/equation_audit.md) "
          "([CSV](../tables/equation_audit.csv)); every derived expression: "
          "[derivations.md](../derivations/derivations.md); the erratum: "
          "[erratum.html](erratum.html).", ""]
    if paper:
        md += ["## The paper's figures", "", "| Fig. | section | title | status | remark |",
               "|---|---|---|---|---|"]
        md += [f"| {n} | {i['section']} | {i['title']} | {s} | {r} |"
               for n, i, s, r, _ in _status_rows(paper, figs, audit)]
        md.append("")
    if provenance:
        md += ["## Provenance", "", f"- source tree sha256 `{provenance['source']}`",
               f"- config sha256 `{provenance['config']}`",
               "- packages: " + ", ".join(f"{k} {v}" for k, v in provenance["packages"].items()),
               f"- numeric profile: {machine_line(provenance['machine'])}", ""]
    for section in dict.fromkeys(f.section for f in figs):
        md += [f"## {section}", ""]
        for fig in (f for f in figs if f.section == section):
            md += [f"### {fig.heading}", "", f"![{fig.heading}](../figures/{fig.name}.png)", "",
                   _rst_to_md(fig.caption).strip(), "",
                   f"Data: [{fig.name}.csv](../data/{fig.name}.csv) · vector: "
                   f"[{fig.name}.svg](../figures/{fig.name}.svg)", ""]
    md += list(experiment)
    md += ["## Erratum (most consequential first)", "", "| eq. | verdict | figures | why |",
           "|---|---|---|---|"]
    md += [f"| {r.equation} | {r.verdict} | {r.figures} | {r.note.replace('|', '/')} |"
           for r in err.itertuples()]
    return "\n".join(md) + "\n"
