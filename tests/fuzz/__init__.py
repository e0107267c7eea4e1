"""Differential fuzzing of GL call sequences: glfixed against Mesa's own fixed function.

Random sequences of GL 1.x calls (hypothesis draws them and shrinks a failing one)
run on a glfixed context and on a compatibility-profile Mesa context
(:mod:`glfixed.contexts.compat`) side by side.  After every call both must record
the same ``glGetError``; after the sequence every piece of state glfixed can query
must read back the same, and the framebuffers must match at the usual 1 LSB.

The modules, in the order data flows:

    values.py      printable argument values (GL enums by name, floats, arrays)
                   and the strategies that draw valid, boundary and invalid ones
    families.py    THE TABLE: one entry per command family (commands, arguments,
                   the state they touch and the queries that read it back)
    queries.py     the state dump: every query of every family, run on both sides
    sides.py       a glfixed side and a Mesa side that run a call and report
                   its result and error
    rules.py       the only exemptions: the documented deliberate differences
    runner.py      one sequence on both sides, compared; the first mismatch
    snippet.py     a mismatch as a runnable Python program (both sides)
    __main__.py    ``make fuzz``: an open-ended search with a time limit

``make test`` runs a fixed-seed budget (tests/test_fuzz_state.py).
"""
