"""dipteran.pipeline.report's decisions on small inputs built here: figure status from what
exists, the erratum's order of consequence, the notebooks of a section, formulas as MathML."""
import pandas as pd

from dipteran.pipeline.report import (Figure, errata, figure_status, illustrated_rows, mathml,
                                      notebook_sections, notebooks_for)

CAPTION_SAME = "**Fig. 2 — the potential.** Drawn.\n\nReproduced. As the paper.\n"
CAPTION_DIFF = CAPTION_SAME + "\nDiffers. The paper's caption gives the wrong beta; Eq. (17).\n"


def fig(name, number, caption, section="Section 3: statics"):
    return Figure(name, number, section, caption, f"workflow/dipteran/figures/{name}.py")


def test_status_follows_what_exists():
    built = {2: fig("fig02", 2, CAPTION_SAME), 3: fig("fig03", 3, CAPTION_DIFF)}
    assert figure_status(2, {}, built)[0] == "reproduced"
    assert figure_status(3, {}, built)[0] == "reproduced with differences"
    assert figure_status(4, {}, built)[0] == "pending"
    assert figure_status(22, {"photographs": ["a"]}, built) == ("pending",
                                                               "panels (a) are photographs")
    assert figure_status(1, {"photographs": ["all"]}, built)[0] == "not reproducible"


def test_a_figure_heading_comes_from_its_caption():
    f = fig("fig02", 2, CAPTION_SAME)
    assert f.heading == "Fig. 2 — the potential"
    assert fig("ext_x", None, "**ext_x — Extension: more.** Text.").heading == \
        "ext_x — Extension: more"


AUDIT = pd.DataFrame({
    "equation": ["12", "17.theta3", "22", "24.B2", "31"],
    "verdict": ["agrees", "disagrees", "agrees_up_to", "disagrees", "disagrees"],
    "printed": ["x"] * 5, "derived": ["y"] * 5, "counterexample": ["c"] * 5,
    "note": ["", "see fig06", "", "fig10 and fig06", ""]})


def test_rows_a_figure_illustrates():
    f = fig("fig06", 6, "**Fig. 6 — equilibria.** From Eqs. (15), (22) and (31).")
    assert illustrated_rows(AUDIT, f) == ["17.theta3", "22", "24.B2", "31"]


def test_the_erratum_puts_the_most_consequential_first():
    figs = [fig("fig06", 6, "**Fig. 6 — e.** Eq. (31)."), fig("fig10", 10, "**Fig. 10 — b.**")]
    err = errata(AUDIT, figs)
    # disagreements first, by the number of figures affected, then in paper order; then up-to
    assert err["equation"].tolist() == ["24.B2", "17.theta3", "31", "22"]
    assert err.set_index("equation").loc["24.B2", "figures"] == "fig06, fig10"
    assert "12" not in err["equation"].tolist()


def test_notebook_sections_from_titles(tmp_path):
    (tmp_path / "statics.py").write_text("# %% [markdown]\n# # Statics (Han & Zhang, Sections 3–4)\n")
    (tmp_path / "free.py").write_text("# # Free vibration (Han & Zhang, Sections 3.3, 5.1 and 5.3)\n")
    (tmp_path / "other.py").write_text("# # No section named\n")
    secs = notebook_sections(tmp_path)
    assert secs == {"free.py": ["3.3", "5.1", "5.3"], "statics.py": ["3", "4"]}
    assert notebooks_for("Section 4: bifurcation", secs) == ["statics.py"]
    assert notebooks_for("Section 5.1: free vibration", secs) == ["free.py"]
    assert sorted(notebooks_for("Section 3: statics", secs)) == ["free.py", "statics.py"]
    assert notebooks_for("Section 5.3: chaos (approximations)", secs) == ["free.py"]


def test_formulas_render_as_mathml_or_fall_back_to_code():
    out = mathml("Eq(KE, I*thetadot**2)")
    assert out.startswith("<math") and "<mi>KE</mi>" in out and "&#953;" not in out
    assert "<mi>I</mi>" in out            # I is a symbol here, not the imaginary unit
    assert mathml("this is (not a formula") == "<code>this is (not a formula</code>"
    assert mathml("") == ""


def test_a_figure_that_illustrates_a_wrong_equation_differs():
    f = fig("fig06", 6, "**Fig. 6 — equilibria.** Drawn from Eq. (17).\n\nReproduced.\n")
    g = fig("fig02", 2, "**Fig. 2 — potential.** Eq. (12).\n\nReproduced.\n")
    built = {6: f, 2: g}
    assert figure_status(6, {}, built, AUDIT)[0] == "reproduced with differences"   # 17.theta3
    assert figure_status(2, {}, built, AUDIT)[0] == "reproduced"                    # 12 agrees
    mid = fig("fig22", 22, "**Fig. 22 — m.** Data. Differs. The paper prints nine readings.")
    assert figure_status(22, {}, {22: mid})[0] == "reproduced with differences"
