"""The semantic layer: evidence for decisions that does not come from the generative LLM.

A bundled sentence encoder (:mod:`.encoder`) embeds the user's message; :mod:`.features` joins that
embedding with domain-free grounding features (a task named, edit words, unknown words, similarity to the
task texts, the robot's last offer, reply intent); :mod:`.heads` holds small linear classifiers over those
features, fitted per domain from ``calibration.yaml`` by ``bt-action calibrate`` and stored as plain data;
:mod:`.knowno` gives P(task | request) by similarity for KNOWNO; :mod:`.intent` reads an answer to a
proposal (accept, reject, accept with a change). :mod:`.scorers` is what a session's nodes ask.
"""

from .encoder import Encoder, default_encoder
from .intent import Intent, read_intent

__all__ = ["Encoder", "Intent", "default_encoder", "read_intent"]
