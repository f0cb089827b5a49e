"""The runtime layer: one conversation (session), what nodes see of a turn, and how each node decides."""
