"""``python -m assistant.language "sentence" ...``: print each sentence's action frame (debugging aid).

With ``--json`` prints Command.to_dict() per line; otherwise the summary and the Alg. 3 chain.
"""
from __future__ import annotations

import argparse
import json
import sys

from assistant.language.parser import parse
from assistant.language.errors import LanguageError


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m assistant.language", description=__doc__.splitlines()[0])
    ap.add_argument("sentences", nargs="+")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    status = 0
    for text in args.sentences:
        try:
            cmd = parse(text)
        except LanguageError as err:
            print(f"{text!r}: {err}", file=sys.stderr)
            status = 2
            continue
        if args.json:
            print(json.dumps(cmd.to_dict()))
            continue
        print(f"{text!r} -> {cmd.summary()}")
        for ref in cmd.references:
            if ref.chain is None:
                continue
            for n in ref.chain.nodes:
                rel = f" {n.relation}({n.landmark})" if n.relation else ""
                mark = "  <- target" if n.variable == ref.chain.target else ""
                print(f"    {n.variable}: {n.labels}{rel}{mark}")
    return status


if __name__ == "__main__":
    sys.exit(main())
