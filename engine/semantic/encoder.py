"""The bundled sentence encoder: WordLlama (MIT; static token embeddings, weights inside the wheel).

Loaded once per process, offline: ``WordLlama.load`` is pointed at the package folder and told never to
download (otherwise it looks for its tokenizer config on the hub).
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Protocol

import numpy as np

from ..errors import EngineError


class Encoder(Protocol):
    """Embeds sentences as unit vectors."""

    name: str
    version: str
    dim: int

    def embed(self, texts: list[str]) -> np.ndarray:
        """The texts' unit vectors, one row each (``(len(texts), dim)``, float32)."""
        ...


class WordLlamaEncoder:
    """WordLlama's 256-dimensional model, L2-normalised embeddings."""

    name = "wordllama-l2-256"

    def __init__(self) -> None:
        try:
            import wordllama
            from wordllama import WordLlama
        except ImportError as exc:  # pragma: no cover - installed by ./setup.sh
            raise EngineError("the semantic layer needs wordllama: run ./setup.sh "
                              "(or pip install 'bt-action[semantic]')") from exc
        self.version = getattr(wordllama, "__version__", "unknown")
        self._model = WordLlama.load(cache_dir=Path(wordllama.__file__).parent, disable_download=True, dim=256)
        self.dim = 256

    def embed(self, texts: list[str]) -> np.ndarray:
        """The texts' unit vectors, one row each."""
        if not texts:
            return np.zeros((0, self.dim), dtype=np.float32)
        vectors = np.asarray(self._model.embed(list(texts), norm=True), dtype=np.float32)
        return vectors.reshape(len(texts), self.dim)


@lru_cache(maxsize=1)
def default_encoder() -> Encoder:
    """The encoder every head is fitted with (one instance per process)."""
    return WordLlamaEncoder()


class CachedEncoder:
    """An encoder that remembers the sentences it has embedded (a turn asks about the same text often)."""

    def __init__(self, encoder: Encoder, size: int = 4096):
        self.encoder, self.size = encoder, size
        self.name, self.version, self.dim = encoder.name, encoder.version, encoder.dim
        self._seen: dict[str, np.ndarray] = {}

    def embed(self, texts: list[str]) -> np.ndarray:
        """The texts' vectors, each text embedded once while the cache holds it."""
        missing = [t for t in dict.fromkeys(texts) if t not in self._seen]
        if missing:
            if len(self._seen) + len(missing) > self.size:
                self._seen.clear()
            for text, vector in zip(missing, self.encoder.embed(missing)):
                self._seen[text] = vector
        return np.stack([self._seen[t] for t in texts]) if texts else np.zeros((0, self.dim), np.float32)
