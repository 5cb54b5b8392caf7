"""Audit evidence of the chaos thresholds, Eqs. (53), (54), (58), (59), (63), (64).

Pending until the chaos work (dipteran.chaos) computes the Melnikov integrals: it replaces
these Pending specs with Audited ones (see dipteran.audit.engine for the API)."""
from __future__ import annotations

from dipteran.audit.engine import Pending
from dipteran.core import printed

NEEDS = "needs the Melnikov integrals and simulation (chaos work)"


def evidence() -> list:
    return [Pending(p.name, NEEDS) for e in ("53", "54", "58", "59", "63", "64")
            for p in printed.EQUATIONS[e].parts]
