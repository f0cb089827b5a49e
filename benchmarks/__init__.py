"""Benchmarks (``python benchmarks/bench_*.py``), and the helpers they share with the tests: ``common`` (the
repository root, the figure table), ``plan_mutations``, ``file_mutations``, ``hardening``, ``scripted_server``
and ``grounding_cases``. Tests import these from here; nothing here imports the tests."""
