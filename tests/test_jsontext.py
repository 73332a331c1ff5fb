"""gyrolab.core.jsontext: the indented JSON text is json's own, byte for byte, for any value."""

import json
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gyrolab.core.jsontext import dumps_indented

_SCALARS = st.none() | st.booleans() | st.integers() | st.floats() | st.text()
_VALUES = st.recursive(
    _SCALARS,
    lambda inner: (
        st.lists(inner, max_size=5) | st.tuples(inner, inner) | st.dictionaries(st.text(max_size=8), inner, max_size=5)
    ),
    max_leaves=40,
)


@settings(max_examples=400, deadline=None)
@given(_VALUES, st.booleans())
def test_the_text_is_jsons_for_any_value(value, sort_keys):
    assert dumps_indented(value, sort_keys=sort_keys) == json.dumps(
        value, indent=1, ensure_ascii=False, sort_keys=sort_keys
    )


@pytest.mark.parametrize(
    "value",
    [
        {"b": 1, "a": [True, False, None, 0.1, -0.0, math.inf, -math.inf, math.nan]},
        {"source": ["рядок\n", 'з "лапками"\t\\', "\u2028 \x00"], "metadata": {}, "outputs": []},
        {"x": {2.5: [None], 3: "keys that are not strings"}},  # json's own conversion of such keys
        [[], {}, "", [[]], {"": {}}],
        {"files": {f"для_студентів/{i:02d}.ipynb": {"bytes": i, "sha256": "ab" * 32} for i in range(3)}},
    ],
)
def test_the_text_of_notebook_and_manifest_values_is_jsons(value):
    for sort_keys in (False, True):
        assert dumps_indented(value, sort_keys=sort_keys) == json.dumps(
            value, indent=1, ensure_ascii=False, sort_keys=sort_keys
        )


def test_what_json_refuses_is_refused_as_json_refuses_it():
    with pytest.raises(TypeError, match="not JSON serializable"):
        dumps_indented({"a": [object()]})
    with pytest.raises(TypeError, match="not supported between"):
        dumps_indented({1: 1, "a": 2}, sort_keys=True)
