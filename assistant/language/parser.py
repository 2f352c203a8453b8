"""parse(text) -> Command: utterance patterns, verb routing and the target/destination split.

Order: whole-utterance forms of the dialog (cancel, yes/no, teaching closers, "what does sort
mean?"), then the command grammar: an action verb (pick/put/move wordings from the lexicon) or
an unknown leading verb (a task word, "sort"), then the target reference and, for put/move, the
destination. Where the target ends and the destination begins is found by trying every split
and keeping the latest one that parses completely ("move [the red block on the right] [to the
brown box]"), so no single spaCy parse decides it. A bare reference is a clarification answer.
"""
from __future__ import annotations

import functools
import re

from assistant.language.command import Command, Destination, Reference
from assistant.language.lexicon import Lexicon, load_lexicon
from assistant.language.openers import VOCATIVES, WHAT_IS, not_this_but_that, reference_section_words, strip_openers
from assistant.language.rules import Grammar
from assistant.language.spelling import Speller
from assistant.language.tokens import CONTENT_POS, Tok, match, normalise, spacy_model, strip_phrases, tokenize
from assistant.language.errors import LanguageError

MAX_CHARS = 400          # longer input is refused with a sentence (parsing time stays bounded)
MAX_WORDS = 60
_TASK_SLOT = (r"(?P<task>[a-z]+(?: (?:away|together|aside|out|up|in order))?)"
              r"(?P<surface> (?:off |from )?(?:the )?(?:table|floor|ground))?")   # "what does clear the table mean"
_NOT_TASKS = {"it", "this", "that", "do", "the", "a", "an", "you", "me", "them", "so", "now", "all", "done",
              "in", "on", "inside", "under", "behind", "between", "near", "at", "to", "of", "there", "here",
              "where", "your", "my", "there", "left", "right", "next"}   # "what is in the box" asks no task
_CRITERION_PREPS = {"by", "according to", "based on", "in terms of", "with respect to", "per"}
_NOT_VERB_POS = {"PRON", "DET", "ADP", "SCONJ", "CCONJ", "AUX", "PART", "INTJ", "NUM", "PUNCT", "SYM"}
_WH_WORDS = {"which", "what", "where", "who", "whom", "whose", "why", "when", "how"}
_RECIPIENTS = {"me", "us", "to me", "to us"}
_CRITERION_DETS = {"the", "their", "its", "his", "her", "our"}


@functools.lru_cache(maxsize=8)
def _grammar(lexicon: Lexicon) -> Grammar:
    return Grammar(lexicon)


def _patterns(lexicon: Lexicon, section: str) -> list[re.Pattern]:
    """Regexes of an utterance section, longest first; "{task}" captures the task word."""
    out = []
    for phrase in sorted(lexicon.list(section), key=len, reverse=True):
        body = re.escape(phrase).replace(re.escape("{task}"), _TASK_SLOT)
        if phrase.endswith("{task}"):
            body += r"(?: .*)?"
        out.append(re.compile(body))
    return out


def task_lemma(word: str) -> str:
    """sorting -> sort, putting away -> put away, stacks -> stack (task words are verb lemmas)."""
    first, _, rest = word.partition(" ")
    if first.endswith("ing") and len(first) > 5:
        first = first[:-3]
        if len(first) > 2 and first[-1] == first[-2] and first[-1] not in "ls":
            first = first[:-1]
    elif first.endswith("es") and first[:-2].endswith(("sh", "ch", "x")):
        first = first[:-2]
    elif first.endswith("s") and not first.endswith("ss") and len(first) > 3:
        first = first[:-1]
    return (first + " " + rest).strip()


_SURFACE_NOT_VERBS = {"the", "a", "an", "this", "that", "my", "your", "our", "off", "from", "on", "in", "onto", "to"}


class Parser:
    """The command parser for one lexicon and spaCy model (see module docstring)."""

    def __init__(self, lexicon: Lexicon, model: str) -> None:
        self.lex = lexicon
        self.model = model
        self.g = _grammar(lexicon)
        self.fillers = set(lexicon.list("fillers")) | set(lexicon.list("polite"))
        self.verbs = {p: kind for kind, ps in lexicon.table("verbs").items() for p in ps}
        for kind, ps in lexicon.table("polite_verbs").items():     # "pass me", "hand over" (typed only)
            for phrase in ps:
                self.verbs.setdefault(phrase, kind)
        self.wants = set(lexicon.list("wants"))
        self.task_particles = set(lexicon.list("task_particles"))
        self.criteria = {p: kind for kind, ps in lexicon.table("criterion").items() for p in ps}
        self.section = {s: set(lexicon.list(s)) for s in ("cancel", "affirm", "deny")}
        self.teach_end = _patterns(lexicon, "teach_end")
        self.query = _patterns(lexicon, "query")
        self.vocab = lexicon.vocabulary()
        self.np_words = lexicon.reference_words()
        self.ground_words = set(lexicon.list("ground"))
        self.speller = Speller(self.vocab, preferred=self.np_words | reference_section_words(lexicon))
        self.speaker_frame = set(lexicon.list("speaker_frame"))

    # -- entry point ---------------------------------------------------------------------------
    def parse(self, text: str) -> Command:
        """The action frame of ``text``; typos read as lexicon words are in ``corrections``."""
        if len(text) > MAX_CHARS or len(text.split()) > MAX_WORDS:
            raise LanguageError(f"That is too long for me ({len(text):,} characters, {len(text.split()):,} words; "
                                f"I read at most {MAX_CHARS} characters and {MAX_WORDS} words): "
                                "please say it in shorter steps.", kind="too_long")
        words, fixes = self.speller.correct(normalise(text).split())
        try:
            cmd = self._parse(" ".join(words), text)
        finally:
            self.g.speaker_frame = False
        cmd.corrections = fixes
        return cmd

    def _parse(self, norm: str, text: str) -> Command:
        words = norm.split()
        while words and words[0] in VOCATIVES:          # "robot, pick up ..." / "hey robot ..."
            words = words[1:]
        norm = " ".join(words)
        kept_words = strip_openers([words[i] for i in strip_phrases(words, self.fillers)], self)
        kept = " ".join(kept_words)
        for candidate in dict.fromkeys((norm, kept)):
            cmd = self._utterance(candidate, text)
            if cmd is not None:
                return cmd
        kw = kept.split()
        while len(kw) > 1 and (kw[0] in self.section["affirm"] or kw[0] in self.section["deny"]):
            kw = kw[1:]                                  # "no, the red one" / "yes, the left one"
        want = match(kw, 0, self.wants)                   # "I'd like the red cup": pick it up
        if want and len(kw) > want[2]:
            kw = kw[want[2]:]
        toks = tokenize(" ".join(kw), spacy_model(self.model))
        if not toks:
            return Command("unknown", "", text=text)
        cmd = self._command(toks, text)
        if want and cmd.kind == "answer" and cmd.target is not None:
            return Command("pick", "pick up", target=cmd.target, text=text, references=cmd.references)
        return cmd

    def _utterance(self, s: str, text: str) -> Command | None:
        for kind in ("cancel", "affirm", "deny"):
            if s in self.section[kind]:
                return Command(kind, "", text=text)
        for kind, pats in (("teach_end", self.teach_end), ("query_task", self.query)):
            for pat in pats:
                m = pat.fullmatch(s)
                if m is None:
                    continue
                task = m.groupdict().get("task")
                surface = m.groupdict().get("surface")         # a task over a surface: its verb may be a label word
                if task is not None:
                    first = task.split()[0]
                    if first in _NOT_TASKS or (not surface and self.lex.kind_of(first) is not None):
                        if kind == "query_task":
                            continue
                        task = None
                    else:
                        task = task_lemma(task)
                return Command(kind, "", task=task, text=text)
        return None

    # -- command grammar -----------------------------------------------------------------------
    def _command(self, toks: list[Tok], text: str) -> Command:
        w = [t.text for t in toks]
        criterion, keep = self._criterion(w)
        toks = [toks[i] for i in keep]
        w = [t.text for t in toks]
        if not toks:                                   # "by colour" alone: an answer naming a criterion
            return Command("answer", "", criterion=criterion, text=text)
        verb_hit = match(w, 0, self.verbs)
        if verb_hit is None and w[0].endswith(("ing", "ed")) and toks[0].lemma != w[0]:   # "handing me": the lemma
            verb_hit = match([toks[0].lemma] + w[1:], 0, self.verbs)
        if verb_hit is None:
            np = self.g.full_reference(w, 0, len(w)) or self.g.bare_group(w)
            if np is None and w[0] == "not":               # "not that mug, the other white one"
                np = not_this_but_that(w, self.g)
            what = match(w, 0, WHAT_IS)
            if np is None and what and len(w) > what[2]:        # "what's between the cup and the bowl": all that fit
                w = ["the", "things"] + w[what[2]:]
                np = self.g.full_reference(w, 0, len(w))
            if np is not None:
                ref = self.g.to_reference(w, np)
                return Command("answer", "", target=ref, text=text, references=[ref])
            first = toks[0]
            if self._surface_phrase(w, 1) and w[0] not in _SURFACE_NOT_VERBS | self.ground_words | _WH_WORDS:
                # "clear the table": a task over what stands on it
                return self._task(toks, task_lemma(first.lemma or first.text), 1, criterion, text)
            if self._is_task_verb(toks):
                self._check_unknown(toks[1:], text)
                return self._task(toks, task_lemma(first.lemma or first.text), 1, criterion, text)
            self._check_unknown(toks, text)
            if not any(t.pos in CONTENT_POS for t in toks):
                return Command("unknown", "", text=text)
            self._check_unknown(toks, text, any_pos=True)
            raise LanguageError(f"I did not understand '{' '.join(w)}'.")
        verb, kind, n = verb_hit
        hit = match(w, n, _RECIPIENTS)
        recipient = bool(hit)
        if hit:                                        # "bring me the apple", "give us the cup"
            toks = toks[:n] + toks[n + hit[2]:]
            w = [t.text for t in toks]
        if recipient and kind == "move" and match(w, n, _RECIPIENTS) is None:
            kind = "pick"                              # "bring me X": hand it over, i.e. pick it up
        if n < len(w) and w[n] in self.task_particles - {"up"}:
            self._check_unknown(toks[n + 1:], text)
            return self._task(toks, f"{w[0]} {w[n]}", n + 1, criterion, text)
        self._check_unknown(toks[n:], text)
        return self._action(toks, kind, verb, n, criterion, text)

    def _is_task_verb(self, toks: list[Tok]) -> bool:
        """An unknown first word is a task word when a phrase follows or spaCy sees a verb.

        (spaCy tags a lone imperative such as "sort" as ADV, so that counts too.)"""
        first = toks[0]
        known = first.text in self.np_words or first.lemma in self.np_words
        if known or first.pos in _NOT_VERB_POS or first.text in _WH_WORDS:
            return False
        return len(toks) > 1 or first.pos in ("VERB", "ADV")

    def _surface_phrase(self, w: list[str], start: int) -> bool:
        """Is ``w[start:]`` the surface itself ("the table", "off the floor"): a task's place, not its objects?"""
        rest = w[start:]
        if rest[:1] and rest[0] in ("off", "from"):
            rest = rest[1:]
        if rest[:1] and rest[0] in ("the", "this", "that", "my", "your", "our"):
            rest = rest[1:]
        return bool(rest) and " ".join(rest) in self.ground_words

    def _criterion(self, w: list[str]) -> tuple[str | None, list[int]]:
        """Find and remove "by colour" / "according to their shape"; returns (kind, kept indices)."""
        for i in range(len(w)):
            prep = match(w, i, _CRITERION_PREPS)
            if not prep:
                continue
            j = i + prep[2]
            if j < len(w) and w[j] in _CRITERION_DETS:
                j += 1
            crit = match(w, j, self.criteria)
            if crit:
                end = j + crit[2]
                return crit[1], [k for k in range(len(w)) if not i <= k < end]
        return None, list(range(len(w)))

    def _check_unknown(self, toks: list[Tok], text: str, any_pos: bool = False) -> None:
        """Raise LanguageError naming the first content word (any word: ``any_pos``) the lexicon lacks."""
        for t in toks:
            if (any_pos or t.pos in CONTENT_POS) and t.text not in self.vocab and t.lemma not in self.vocab:
                raise LanguageError(f"I don't know the word '{t.text}'.", word=t.text)

    def _split(self, w: list[str], start: int, prefer_destination: bool, restrict_places: bool = True):
        """(target NP | None, Destination | None, particles) for w[start:], or None if nothing fits."""
        n = len(w)
        self.g.place_free = start if restrict_places else None   # the target leaves "on/in/next to X" to the destination
        try:
            return self._split_at(w, start, prefer_destination, n)
        finally:
            self.g.place_free = None

    def _split_at(self, w: list[str], start: int, prefer_destination: bool, n: int):
        with_dest = []
        for s in range(n - 1, start - 1, -1):
            got = self.g.destination(w, s, n)
            if got is None:
                continue
            if s == start:
                with_dest.append((None, got))
                continue
            np = self.g.full_reference(w, start, s)
            if np is not None:
                with_dest.append((np, got))
        no_dest = self.g.full_reference(w, start, n) if start < n else None
        options = []
        if no_dest is not None or start == n:
            options.append((no_dest, (None, [])))
        options = (with_dest + options) if prefer_destination else (options + with_dest)
        if not options:
            return None
        np, (dest, particles) = options[0]
        return np, dest, particles

    def _action(self, toks: list[Tok], kind: str, verb: str, start: int, criterion, text: str) -> Command:
        w = [t.text for t in toks]
        if kind == "locate":
            np = self.g.full_reference(w, start, len(w))
            if np is None:
                self._check_unknown(toks[start:], text, any_pos=True)
                raise LanguageError(f"I did not understand '{' '.join(w[start:])}' after '{verb}'.")
            ref = self.g.to_reference(w, np)
            return Command("locate", verb, target=ref, text=text, references=[ref])
        got = self._split(w, start, prefer_destination=kind != "pick", restrict_places=kind != "pick")
        if got is None:
            away = [i for i in range(start, len(w)) if w[i] in self.task_particles - {"up"}]
            if away:                                   # "put the fruit away": a phrasal task word
                i = away[0]
                rest = toks[:i] + toks[i + 1:]
                return self._task(rest, f"{w[0]} {w[i]}", start, criterion, text)
            self._check_unknown(toks[start:], text, any_pos=True)
            raise LanguageError(f"I did not understand '{' '.join(w[start:])}' after '{verb}'.")
        np, dest, _ = got
        target = self.g.to_reference(w, np) if np is not None else None
        if kind == "pick" and dest is not None:
            if dest.relation == "ground" and dest.spatial is None and dest.landmark is not None:
                raise LanguageError("I can find objects to the left of, right of, in front of or behind "
                                    "another object, but not next to it: please say which side.")
            kind = "move"
        if verb == "put down" and dest is None:
            dest = Destination("ground")
        refs = [r for r in (target, dest.landmark if dest else None) if r is not None]
        return Command(kind, verb, target=target, destination=dest, criterion=criterion, text=text,
                       references=refs)

    def _task(self, toks: list[Tok], task: str, start: int, criterion, text: str) -> Command:
        w = [t.text for t in toks]
        if start < len(w) and w[start] in self.task_particles and " " not in task:
            task, start = f"{task} {w[start]}", start + 1
        if start < len(w) and self._surface_phrase(w, start):     # "clear the table": every object on it
            return Command("task", task, destination=Destination("ground"), task=task, criterion=criterion,
                           text=text)
        got = self._split(w, start, prefer_destination=False)
        if got is None:
            self._check_unknown(toks[start:], text, any_pos=True)
            raise LanguageError(f"I did not understand '{' '.join(w[start:])}' after '{task}'.")
        np, dest, _ = got
        target = self.g.to_reference(w, np) if np is not None else None
        refs = [r for r in (target, dest.landmark if dest else None) if r is not None]
        return Command("task", task, target=target, destination=dest, task=task, criterion=criterion,
                       text=text, references=refs)


@functools.lru_cache(maxsize=8)
def _parser(lexicon: Lexicon, model: str) -> Parser:
    return Parser(lexicon, model)


def parse(text: str, lexicon: Lexicon | None = None, config=None) -> Command:
    """The action frame of an utterance; LanguageError names an unknown word."""
    config = config or _default_config()
    lexicon = lexicon or load_lexicon(config)
    return _parser(lexicon, config.language.spacy_model).parse(text)


@functools.lru_cache(maxsize=1)
def _default_config():
    from robot.config import load_config

    return load_config()


# Words that join the steps of a compound command before the next verb, longest first (the
# speech grammar says the same: assistant/speech/grammar.py).
SEQUENCE_JOINS = ("and then", "and", "then")


def parse_sequence(text: str, lexicon: Lexicon | None = None, config=None) -> list[Command]:
    """Several commands in one utterance, split before an action verb after "and" / "then" / ",":
    "pick up the red block and put it on the green block" -> [pick ..., put ...]."""
    config = config or _default_config()
    lexicon = lexicon or load_lexicon(config)
    parser = _parser(lexicon, config.language.spacy_model)
    verbs = sorted(parser.verbs, key=len, reverse=True)
    joins = "|".join(map(re.escape, SEQUENCE_JOINS))
    pattern = r"\s*(?:,\s*)?\b(?:%s)\b\s*(?=(?:%s)\b)" % (joins, "|".join(map(re.escape, verbs)))
    parts = [p for p in re.split(pattern, normalise(text)) if p.strip()]
    return [parser.parse(p) for p in parts] or [parser.parse(text)]


def parse_reference(text: str, lexicon: Lexicon | None = None, config=None) -> Reference:
    """Parse a bare noun phrase ("the cup that is to the right of the leftmost block")."""
    cmd = parse(text, lexicon, config)
    if cmd.kind != "answer" or cmd.target is None:
        raise LanguageError(f"'{text}' is not a description of an object.")
    return cmd.target
