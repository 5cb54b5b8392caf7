"""Fig. 4: the restoring moment M_s(theta) of Eq. (13b), derived, over theta and alpha."""
from dipteran.statics.landscape import moment
from dipteran.figures.layout.surface_curves import draw

SECTION = "Section 3: statics"


def run(cfg: dict, out: dict):
    return draw(moment, r"$M_s$", cfg, out, mark_at="zero")
