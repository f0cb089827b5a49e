"""The LLM layer. litellm is imported lazily, and never before its cost map is pinned to the local copy
(otherwise it reaches for the network and the process may abort at exit)."""

import os

os.environ.setdefault("LITELLM_LOCAL_MODEL_COST_MAP", "True")
