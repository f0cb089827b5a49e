"""The tree/config layer: what a tree file means and every error in it (read, validate, check, build)."""
