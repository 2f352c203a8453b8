"""Whose frame a direction is said in: the robot's by default, the speaker's for "my left" or after
a leading "from my side, ..." (parser.py sets the grammar's ``speaker_frame``)."""
from __future__ import annotations

from assistant.language.phrase import NounPhrase

SIDES = ("leftmost", "rightmost", "foremost", "backmost")
ROBOT_WORDS = {"you", "your", "yourself", "robot"}


def to_speaker_frame(np: NounPhrase | None) -> None:
    """Every direction of the phrase and its landmarks said from the speaker's side."""
    while np is not None:
        keep = [g for g in np.robot_said if g in np.groups]          # "nearest you" stays the robot's
        turned = [g for g in np.groups if g in SIDES and g not in keep]
        np.speaker_groups += turned
        np.groups = [g for g in np.groups if g not in turned]
        np.layouts = [type(lay)(lay.kind, lay.side, speaker=True)
                      if lay.side in ("left", "right", "front", "back") and not lay.robot_said else lay
                      for lay in np.layouts]
        if np.ordinal_from in SIDES:
            np.ordinal_from = "speaker_" + np.ordinal_from
        if np.landmark2 is not None:
            to_speaker_frame(np.landmark2)
        np = np.landmark


def has_speaker(np: NounPhrase | None) -> bool:
    """True when a direction of the phrase (or of a landmark's) is in the speaker's frame."""
    while np is not None:
        if np.speaker_groups or (np.ordinal_from or "").startswith("speaker_") \
                or any(getattr(lay, "speaker", False) for lay in np.layouts):
            return True
        if np.landmark2 is not None and has_speaker(np.landmark2):
            return True
        np = np.landmark
    return False
