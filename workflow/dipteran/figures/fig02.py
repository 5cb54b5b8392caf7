"""Fig. 2: the potential energy PEN(theta) of Eq. (12), derived, over theta and alpha."""
from dipteran.statics.landscape import potential
from dipteran.figures.layout.surface_curves import draw

SECTION = "Section 3: statics"


def run(cfg: dict, out: dict):
    return draw(potential, r"$PEN$", cfg, out, mark_at="value")
