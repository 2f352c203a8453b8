"""What every command's machine-readable output shares: the schema version and the error object."""
from __future__ import annotations

from assistant.grounding.errors import GroundingError
from assistant.language.errors import LanguageError
from robot.errors import RobotAssistantError

SCHEMA = 1          # "schema" of every JSON object the CLI prints; raised when a field changes meaning


def error_json(exc: BaseException) -> dict:
    """``{"kind", "message", "word"}`` of an exception (its ``kind`` if it has one, else derived)."""
    kind = getattr(exc, "kind", None)
    word = getattr(exc, "word", None)
    if not kind:
        if isinstance(exc, LanguageError):
            kind = "unknown_word" if word else "not_understood"
        elif isinstance(exc, GroundingError):
            kind = "no_match"
        elif isinstance(exc, RobotAssistantError):
            kind = _snake(type(exc).__name__.removesuffix("Error")) or "error"
        else:
            kind = "internal"
    message = str(exc) if isinstance(exc, RobotAssistantError) else \
        f"internal error ({type(exc).__name__}: {exc}); please report it"
    return {"kind": str(kind), "message": message[:500], "word": word}


def _snake(name: str) -> str:
    return "".join(f"_{c.lower()}" if c.isupper() and i else c.lower() for i, c in enumerate(name))


def error_document(exc: BaseException) -> dict:
    """The ``--json`` answer of a command that failed as a whole: ``{"schema": 1, "error": {...}}``."""
    return {"schema": SCHEMA, "error": error_json(exc)}


def note_model_training(config) -> None:
    """Say so (INFO, stderr) before perception trains the attribute classifiers on first use."""
    import logging

    from perception.attributes import AttributeModels

    path = AttributeModels.cache_path(config, config.perception.attributes.default_models == "quick")
    if not path.exists():
        logging.getLogger(__name__).info(
            "first use of perception: training the attribute classifiers (about 3 minutes on 2 cores); "
            "they are cached in %s", path.parent)
