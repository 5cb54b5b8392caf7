"""Section 5.1: the conservative motion of system (11): exact periods, backbones, elliptic forms."""
