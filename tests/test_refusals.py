"""Every refusal listed in workflow/scripts/refusals.py happens before a run and names a key."""
import re
import sys

sys.path.insert(0, "workflow/scripts")
import refusals  # noqa: E402

KEY = re.compile(r"\b(resolution|physics|tank|fluid|run|parts|probes)(\.[a-z_0-9\[\]]+)+")


def test_every_listed_refusal_is_refused_with_a_key(tmp_path):
    df = refusals.main(tmp_path / "r.csv", tmp_path / "r.md")
    assert len(df) == len(refusals.CASES) >= 20
    not_refused = df[~df.refused]
    assert not len(not_refused), not_refused[["refusal", "message"]].to_string()
    for what, msg in zip(df.refusal, df.message):
        assert KEY.search(msg), (what, msg)
    # the limits are in the messages
    by = dict(zip(df.refusal, df.message))
    assert "-0.3903 m/s" in by["an opposing current past blocking"]
    assert "0.1714 m" in by["a wave that breaks (Miche)"]
    assert "(0, 0.5]" in by["a time step that cannot be stable (CFL above the bound)"]
