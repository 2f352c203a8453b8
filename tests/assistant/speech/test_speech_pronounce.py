"""Pronunciations: cmudict, the domain dictionary, plural and compound derivations."""
from __future__ import annotations

import pytest

from assistant.speech.pronounce import Pronouncer, letter_to_sound
from assistant.speech.errors import SpeechError


def test_lookup_order_and_derivations(tmp_path):
    domain = tmp_path / "d.dict"
    domain.write_text("blockz B L AA K Z\ncuboid K Y UW B OY D\n")
    p = Pronouncer(domain=domain)
    assert p.pronunciations("blockz") == ["B L AA K Z"]              # domain dictionary
    assert p.pronunciations("block") == ["B L AA K"]                 # cmudict
    assert p.pronunciations("leftmost") == ["L EH F T M OW S T"]     # compound left + most
    assert p.pronunciations("cuboids") == ["K Y UW B OY D Z"]         # plural: +Z after a voiced phone
    assert p.pronunciations("glassboxes") == ["G L AE S B AA K S AH Z"]   # compound glass + boxes


def test_letter_to_sound_is_the_last_resort():
    p = Pronouncer()
    assert letter_to_sound("shelf") == "SH EH L F"
    assert letter_to_sound("crate") == "K R AE T"
    assert p.pronunciations("zorbix") == ["Z AA R B IH K S"] and p.guessed == {"zorbix"}


def test_unpronounceable_word_is_named():
    with pytest.raises(SpeechError, match="'x-9'.*domain.dict"):
        Pronouncer().pronunciations("x-9")
