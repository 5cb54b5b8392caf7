"""Fig. 21: chaos threshold of the single-well soft Duffing approximation (60), Eqs. (63)-(64);
the layout of Fig. 17 (`fig17.draw_thresholds`), with the full model's heteroclinic threshold."""
from dipteran.figures.fig17 import draw_thresholds

SECTION = "Section 5.3: chaos (Melnikov thresholds)"


def run(cfg: dict, out: dict):
    return draw_thresholds("soft_duffing", cfg, out)
