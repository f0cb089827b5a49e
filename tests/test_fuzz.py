"""Fuzzing the loaders in CI: hostile specials and seeded mutations of every shipped YAML file end in
located errors or success, never a traceback, within the time and memory bounds of benchmarks/file_mutations.py.

Budget: about 15 s on 2 cores (300 mutations and the small specials); benchmarks/bench_fuzz.py runs
10,000+ inputs, the near-limit ones included.
"""

import pytest

from benchmarks.file_mutations import MEGABYTES, ROOT, SECONDS, SHIPPED, check, mutations, specials

MUTATIONS = 300


def _assert_kept(outcome):
    assert not outcome.problem, f"{outcome.case.name}:\n{outcome.problem}"
    assert outcome.seconds < SECONDS, f"{outcome.case.name} took {outcome.seconds:.1f} s"
    assert outcome.megabytes is None or outcome.megabytes < MEGABYTES, \
        f"{outcome.case.name} allocated {outcome.megabytes:.0f} MB"


@pytest.mark.parametrize("case", specials(big=False), ids=lambda c: c.name)
def test_hostile_input_ends_in_located_errors(case, tmp_path):
    _assert_kept(check(case, tmp_path, trace_memory=True))


@pytest.mark.parametrize("name", ["bomb-7-levels", "recursive-alias", "flow-depth-1001", "nested-nodes-200",
                                  "key-1", "value-2001-13-45", "file-fifo.yaml", "file-big.yaml"])
def test_over_a_limit_is_refused(name, tmp_path):
    assert check(next(c for c in specials(big=False) if c.name == name), tmp_path).errors


def test_mutations_of_every_shipped_file_end_in_located_errors_or_success(tmp_path):
    cases = list(mutations(MUTATIONS, seed=12))
    assert {c.name.split("#")[0] for c in cases} == {str(p.relative_to(ROOT)) for p in SHIPPED}
    refused = 0
    for index, case in enumerate(cases):
        folder = tmp_path / str(index)
        folder.mkdir()
        outcome = check(case, folder)
        _assert_kept(outcome)
        refused += bool(outcome.errors)
    assert MUTATIONS // 4 < refused < MUTATIONS, "the mutations must break some files and leave others valid"
