"""The markdown report of the spoken-command evaluation (docs/SPEECH.md): tables, method, limits.

Kept apart from assistant/speech/evaluate.py, which decodes, scores and calls this; this module only
writes, from the records of assistant/speech/trials.py.
"""
from __future__ import annotations

from assistant.speech.confidence import calibration_path
from assistant.speech.trials import Trial, VoiceResult
from robot.config import Config

# The conversation's figures (measured by assistant/speech/evaluate_turns.py; kept here so a new report keeps them).
CONVERSATION = [
    "## Conversation (questions, undo, corrections, compounds, taught words)",
    "",
    "Since commit d514d5c the grammar also holds the conversation, generated from the lexicon sections the typed readers match (`assistant/speech/grammar_conversation.py`: `questions` with their prefixes, relations, comparatives and attributes, `conversation`, `teach_words`, `numbers`; compound commands from `parser.SEQUENCE_JOINS`), and the user's taught words (names, colours, synonyms; `assistant/speech/listening.py` rebuilds the grammar when the speech session starts and after a word is taught or forgotten). Hypotheses are read as the dialog reads them (`assistant/speech/turns.py`).",
    "",
    "Measured at d514d5c with festival kal-170, speaker-independent (`--enrol 0`), the shipped settings:",
    "",
    "- Conversation set (`tests/assistant/speech/conversation.yaml`, 40 sentences: 14 questions, 14 first-contact / history / undo / correction turns, 4 compound commands, 8 with the taught words keystone, amber and ruby): 30 right and acted on (75.0 %), 6 asked, 4 acted on wrongly (`how many red blocks are there` → `... red box ...`, `undo the last two moves` → `... three moves`, `pick up the keystone` → `... keystones`, `how many ruby blocks` → `... ruby box`), median decode 718 ms. Reproduce: `python -m assistant.speech.evaluate_turns --voice kal-170`.",
    "- Command set (this page's 122 commands + 8 out-of-grammar sentences), before (8533565) and after (d514d5c): 113 right (92.6 %) both; asked 5 and 4, executed wrongly 4 and 5; out-of-grammar rejected 8/8 both; median decode 1047 and 1705 ms (a larger trigram; the machine was shared). Reproduce: `python -m assistant.speech.evaluate --voices kal-170 --enrol 0 --out /tmp/speech.md`.",
    "- Limits: one-word turns (`hello`, `undo`) and `where is the cup` were asked, not acted on, at confidence 0: the grammar-free lattice path gate (`speech.max_free_gap`) and the confidence calibration were fitted on commands only and were not refitted for the conversation. A word never taught is not in the vocabulary, so it cannot be taught by voice the first time: type it once (\"this is a keystone\"), then it can be spoken. A taught word makes the recogniser rebuild its trigram and lattice automaton (tens of seconds here, cached per grammar under `speech.cache_dir`). The enrolled six-voice table above was measured before the conversation grammar (its adaptation sentences are grammar samples) and was not re-run.",
    ""
]

LIMITS = [
    "## Known limits", "",
    "- The figures above are after enrolment: each voice's profile was adapted to 150 sentences spoken by "
    "that voice. A synthetic voice says a word the same way every time, so it gains more from enrolment "
    "than a person will; a person's enrolment has not been measured here (no recordings of people are "
    "available on this machine). Nor was min_confidence or the confidence calibration refitted under "
    "adaptation: both are the speaker-independent ones.",
    "- Without enrolment (`--enrol 0`, the shipped default `speech.adaptation: null`) the wheel's model, "
    "trained on real US-English speech, is far from espeak-ng's formant voices (en+f3 adds breath, roughness "
    "and echo; en-gb has British vowels): see the speaker-independent run above. Its errors are short, "
    "weakly articulated words that change the action frame: `it` / `the`, plural `-s` (`block` / `blocks`, "
    "`box` / `blocks`), `in` / `on` / `onto`, `grab` / `drop`; the right words are often missing from the "
    "lattice altogether.",
    "- One profile for several speakers is a compromise, and it can hurt a speaker it was not adapted to. "
    "Adapted on all six voices together (900 utterances), on the VTLN tuning subset (40 commands + 8 "
    "out-of-grammar sentences per voice) voices outside the profile gave, right / wrong / out-of-grammar "
    "executions, without and with it: festival cmu_us_slt_arctic_hts (an HMM voice, closer to recorded "
    "speech) 40 / 0 / 0 and 33 / 3 / 0, espeak en+m1 at 160 wpm 27 / 6 / 0 and 39 / 1 / 0, espeak en-us+f2 "
    "36 / 4 / 1 and 39 / 1 / 0. So the default stays speaker-independent and a profile belongs to its speakers.",
    "- Tried without gain (tuning set, 6 voices, 720 commands): FSG search over the minimal automaton "
    "(its arcs are uniform; 220 right frames against 485, and half the utterances reached no final state; "
    "with lw 3 / 1 or wider beams still ~45 % on a 20-command probe); FSG-vs-LM agreement as a confidence "
    "signal; lm_weight 6.5 or 15 (473 / 458 right frames against 485 at 10); LM discount 0.02 (468) "
    "and 0.5 (469, the old default) against 0.1 (485); remove_noise off (identical output); a logistic "
    "confidence over n-best-only features (rank, grammar share, score gap: no better than the posterior); "
    "for the lattice rescoring, fwdflat off (515 right frames against 519) and wider beams 1e-60 / 1e-40 "
    "(521, a third slower); lattice_lw 3-30 and filler penalties 0 to -60 were the grid the defaults come from. "
    "Earlier, on subsets of the test set: one global VTLN warp 0.8-1.2 (per-utterance warps: see above), "
    "a wider beam, 300-best, a -50 dBFS floor. With VTLN, on the tuning subset above (right / wrong / "
    "out-of-grammar executions at 0.5 with one unwarped decode: 162 / 28 / 2): the decoder's word insertion "
    "probability 1.0 instead of 0.65 (162 / 29 / 2) and silprob 0.1 instead of 0.005 (163 / 29 / 2) did nothing; "
    "topn 8 instead of 4 Gaussians (168 / 27 / 4, half again as slow; with the 3-warp vote 174 / 27 / 4 at 0.3, "
    "171 / 20 / 3 at 0.4) executes more out-of-grammar speech than the rule allows, so it was not adopted (the "
    "calibration was not refitted for it). cmninit does nothing here: the model's feat.params sets batch CMN "
    "(each utterance's own mean).",
    "- Online speaker adaptation over a session (tried at commit 54cd498: a session warp was not adopted, the "
    "session cepstral mean later was; each voice's VTLN "
    'tuning subset heard in file order as one session, the reference text never used): the subset was '
    'decoded at ten warps 0.80-1.30, and the shipped 1 / 0.88 / 1.12 vote scored from those decodes gives '
    '172 right / 28 wrong / 1 out-of-grammar executions at 0.3 (170 / 27 / 1 when VTLN was tuned). A '
    'session warp chosen online from evidence summed over the utterances heard so far (3, 5 or 8 warm-up '
    'utterances decoded at all ten warps; evidence: calibrated confidence, acoustic log-likelihood per '
    'frame of the first-best, agreement with the voted frame, or the confidence of the agreeing '
    'readings), then a vote over it and its two grid neighbours: 165-173 / 26-40 / 1-5, with 0.25-1.3 '
    "more decodes per utterance; weighting each warp's vote by its session agreement rate: 169-171 / "
    '32-39 / 1. The best centre warp per voice chosen in hindsight, an upper bound for any session warp '
    'choice, gives 176 / 22 / 3, and the right frame is read at any of the ten warps for only 192 of the '
    '240 commands against 186 at the three warps: the remaining errors are not a matter of the warp '
    "(en+f3-140's best single warp is 1.18, 21 right against 19 unwarped). Carrying the cepstral mean "
    "over the session (see How it works) with the batch-mean calibration, scored from decodes at all three "
    "warps: 169 / 22 / 1 at 0.3, 171 / 26 / 1 at 0.27, 164 / 18 / 0 at 0.4, 160 / 9 / 0 at 0.5, no more right "
    "executions than the batch mean; started from the model's default mean instead of the first utterance's own, "
    "163 / 24 / 1 (unwarped, the first command of 5 of the 6 sessions was misread). With the calibration refitted "
    "under it, it was adopted (`speech.cmn: session`). "
    "Speaker adaptation of the acoustic model with sphinxtrain (bw + mllr_solve / map_adapt over sphinx_fe "
    "features), which this bullet once ruled out, is now `robot-assistant adapt`; see How it works.",
    "- Session CMN on this command set, in the run above against the `cmn: utterance` run at ba149c7 (right (wrong) executions per voice): en-us-170 108 (5) against 104 (8), en-us-140 103 (7) against 105 (9), en+m3-170 77 (19) against 75 (18), en+f3-140 51 (18) against 48 (23), en-gb-170 76 (19) against 80 (18), kal-170 113 (4) against 115 (5); 528 / 72 against 527 / 81, but 2 out-of-grammar utterances executed against 0, both at the end of the en+m3-170 session: `please open the window for me` → `please put away them floor` (confidence 0.60) and `play some music` → `please move the cup` (0.36). On the tuning subset session CMN executed no more out-of-grammar sentences (1 against 1 at 0.3, 0 against 1 at 0.4 and 0.5); 8 per voice are too few to tell the two apart, and min_confidence was not changed after this run.",
    "- A right hypothesis whose competitors mean other commands is asked about, which costs accuracy: "
    "that is the price of executing fewer wrong commands (see the trade-off table).", ""]

TRADE_OFF = (0.0, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)


def _executed_at(results: list[VoiceResult], threshold: float) -> tuple[int, int, int]:
    """(right, wrong, out-of-grammar) hypotheses that would be executed at min_confidence ``threshold``."""
    def runs(t: Trial) -> bool:
        h = t.heard
        return not (h.silent or not h.in_grammar or h.parses is False or h.confidence < threshold
                    or t.got is None)

    trials = [t for r in results for t in r.trials if runs(t)]
    right = sum(t.got == t.expected for t in trials)
    oog = sum(runs(t) for r in results for t in r.rejected)
    return right, len(trials) - right, oog


def _enrolment(enrol: int) -> list[str]:
    if not enrol:
        return ["No voice was enrolled (`--enrol 0`): the commands were decoded with the configured "
                "`speech.adaptation` (null: the wheel's speaker-independent model).", ""]
    return [f"Every voice was enrolled first, as a user would be: it spoke {enrol} adaptation sentences (seeded "
            "grammar samples, `assistant/speech/tuneset.py: adaptation_sentences`, none in this command set or the "
            "tuning set), a MAP speech profile was adapted from them (`assistant/speech/adapt.py`, "
            "`robot-assistant adapt`), and its commands were then decoded with that profile. `--enrol 0` "
            "measures the wheel's speaker-independent model instead.", ""]


def _total_row(results: list[VoiceResult]) -> str:
    trials = [t for r in results for t in r.trials]
    right = sum(t.correct for t in trials)
    asked = sum((not t.correct) and t.heard.needs_confirmation for t in trials)
    oog = sum(r.oog_rejected for r in results)
    return (f"| all voices | {len(trials)} | {right} | {100 * right / max(1, len(trials)):.1f} % | {asked} | "
            f"{sum(r.wrong_executions for r in results)} | {oog}/{sum(len(r.rejected) for r in results)} | - |")


def report(results: list[VoiceResult], config: Config, seconds: float, enrol: int = 0) -> str:
    """The markdown accuracy table of docs/SPEECH.md."""
    s = config.speech
    lines = ["# Speech recognition accuracy", "",
             "Generated by `python -m assistant.speech.evaluate` (do not edit by hand).", "",
             *_enrolment(enrol),
             f"Back end `{s.backend}`, search `{s.search}`, rescore `{s.rescore}`, confidence `{s.confidence}`, "
             f"vocabulary `{s.vocabulary}`, vtln `{s.vtln}`"
             + (f" (warps {', '.join(f'{w:g}' for w in s.vtln_warps)}, first pass kept at confidence >= {s.vtln_accept:g})"
                if s.vtln == "grid" else "")
             + f", cmn `{s.cmn}`, min_confidence {s.min_confidence}. A command is right when the parse of the recognised text "
             "has the same action frame (`Command.summary()`: kind, target annotation, plural, destination, "
             "task, criterion) as the typed text and the hypothesis is executed without asking.", "",
             "| voice | commands | right | accuracy | asked (not executed) | executed wrongly | "
             "out-of-grammar rejected | median decode ms |",
             "|---|---|---|---|---|---|---|---|"]
    for r in results:
        asked = sum((not t.correct) and t.heard.needs_confirmation for t in r.trials)
        lines.append(f"| {r.voice.name} ({r.voice.engine} {r.voice.voice}, {r.voice.rate} wpm) | {len(r.trials)} | "
                     f"{sum(t.correct for t in r.trials)} | {100 * r.accuracy:.1f} % | {asked} | "
                     f"{r.wrong_executions} | {r.oog_rejected}/{len(r.rejected)} | {r.median_ms:.0f} |")
    lines.append(_total_row(results))
    lines += ["", "Confidence trade-off over all voices, if `speech.min_confidence` were t (in-grammar, "
              "parsing hypotheses at or above t are executed):", "",
              "| t | " + " | ".join(f"{t:g}" for t in TRADE_OFF) + " |",
              "|---|" + "---|" * len(TRADE_OFF),
              "| commands right and executed | " + " | ".join(str(_executed_at(results, t)[0]) for t in TRADE_OFF) + " |",
              "| commands wrong and executed | " + " | ".join(str(_executed_at(results, t)[1]) for t in TRADE_OFF) + " |",
              "| out-of-grammar executed | " + " | ".join(str(_executed_at(results, t)[2]) for t in TRADE_OFF) + " |"]
    if enrol:
        lines += ["", "Before enrolment (speaker-independent, `--enrol 0`: the run at commit 35b89d2 with the same "
                  "settings, the code path `speech.adaptation: null` still is): en-us-170 88.5 %, en-us-140 84.4 %, "
                  "en+m3-170 63.1 %, en+f3-140 41.8 %, en-gb-170 62.3 %, kal-170 92.6 %, all voices 528 of 732 "
                  "(72.1 %); 72 wrong executions, out-of-grammar rejected 46/48, median decode 408-1182 ms per voice."]
    if s.vtln == "grid":
        lines += ["", "Before VTLN (`speech.vtln: off`, min_confidence 0.5; the run at commit f37b8a3, whose code path "
                  "`vtln: off` still is): en-us-170 81.1 %, en-us-140 79.5 %, en+m3-170 55.7 %, en+f3-140 32.8 %, "
                  "en-gb-170 59.0 %, kal-170 91.8 %; 62 wrong executions, out-of-grammar rejected 47/48, median "
                  "decode 360-581 ms per voice; over all voices 488 right and 62 wrong commands and 1 "
                  "out-of-grammar utterance executed. "
                  + (f"This run at min_confidence {s.min_confidence:g}: "
                     f"{'{} right, {} wrong, {} out-of-grammar'.format(*_executed_at(results, s.min_confidence))}; "
                     if not enrol else "The speaker-independent run at 35b89d2 (above) at min_confidence 0.3: "
                     "528 right, 72 wrong, 2 out-of-grammar; ")
                  + 
                  "VTLN's extra right readings come with extra wrong ones on this command set, although on the "
                  "tuning subset the vote at 0.3 executed no more wrong commands than the single decode at 0.5 "
                  "(see the trade-off table for other thresholds; min_confidence was not chosen on it). The "
                  "trade-off rows are not comparable across the two: with `vtln: grid` the confidence of a voted "
                  "reading is the share of the warps' confidence mass."]
    if s.cmn == "session":
        lines += ["", "Before the session cepstral mean (`speech.cmn: utterance` with its own calibration, "
                  "min_confidence 0.3; the run at commit ba149c7, whose code path `cmn: utterance` still is): "
                  "en-us-170 85.2 %, en-us-140 86.1 %, en+m3-170 61.5 %, en+f3-140 39.3 %, en-gb-170 65.6 %, "
                  "kal-170 94.3 %; 81 wrong executions, out-of-grammar rejected 48/48, median decode 664-1748 ms "
                  "per voice; over all voices 527 right and 81 wrong commands and 0 out-of-grammar utterances "
                  "executed."]
    lines += ["", f"Total evaluation time {seconds:.0f} s (one process; the machine was shared, so decode "
              "times are noisy).", "",
              "## How it works", "",
              f"- Audio: the energy VAD cuts the speech span (silence: no text, no action); then "
              f"{s.pad_ms} ms of silence are padded at both ends and a seeded noise floor at {s.noise_db:g} dBFS "
              "is added (`assistant/speech/audio.py: condition`). espeak-ng starts at sample 0 and writes "
              "digital zeros between words; those frames pulled pocketsphinx's cepstral mean and noise "
              "estimate off, so it dropped the first word and invented a last one.",
              "- The grammar (`assistant/speech/grammar.py`) is generated from `assistant/language/lexicon.yaml` "
              "(verbs, names + plurals, colors, shapes, materials, group words and phrases, binary relations, "
              "relative clauses two levels deep, destinations, task / teaching / control phrases) and "
              "`speech.task_words`; `core` keeps the lexicon's usual words, `full` every synonym.",
              f"- `search: lm` (default): a trigram counted from seeded grammar samples (pocketsphinx's "
              f"`ArpaBoLM`, back-off mass {s.lm_discount:g}, language weight {s.lm_weight:g}). With `rescore: lattice` "
              "(default) the decoder's word lattice (HTK SLF) is intersected with the grammar's minimal DFA, whose "
              "arcs carry probabilities counted from the same grammar sample (`assistant/speech/lattice.py`): "
              f"the {s.lattice_paths} best lattice paths that are grammar sentences score acoustics + "
              f"{s.lattice_lw:g} x DFA log-probability {s.lattice_wip:+g} per word {s.lattice_filler:+g} per "
              "silence / noise segment, and the best is the hypothesis. With `rescore: nbest` (the old "
              "behaviour, also the fallback when the lattice has no grammar path) it is the first n-best "
              "hypothesis that is a grammar sentence. `search: fsg`: the minimal automaton searched directly "
              "(much worse, see below). `search: jsgf`: pocketsphinx's JSGF expansion, seconds per command.",
              f"- Confidence (`confidence: calibrated`): a logistic model (`assistant/speech/{calibration_path(s.cmn).name}`, "
              "written by `python -m assistant.speech.calibrate` under the configured `speech.cmn`; each setting "
              "keeps its own file) over the lattice posterior of the heard action "
              "frame at three softmax sharpnesses, the score margin to the best path with another frame, the "
              "gap to the best grammar-free lattice path per frame, the n-best frame posterior (score ** "
              f"{s.posterior_scale:g}), whether the n-best rescoring chose the same frame, whether the decoder's "
              "first-best is the chosen sentence, and its length. A hypothesis is executed only if it is in the "
              "grammar, parses, and its confidence reaches `speech.min_confidence`; otherwise the dialog repeats "
              "it and asks. `confidence: posterior` uses the n-best frame posterior alone (the old gate). "
              f"Whatever the confidence, a hypothesis is asked about when the best grammar-free lattice path "
              f"beats it by more than {s.max_free_gap:g} log-likelihood per frame (`speech.max_free_gap`): this gate "
              "was added after the first full run of this command set executed one out-of-grammar utterance each "
              "on kal-170 and en+m3-170; on the tuning set it costs 5 right executions for 3 wrong and 1 "
              "out-of-grammar execution fewer.",
              "- Vocal tract length normalisation (`speech.vtln: grid`, `assistant/speech/vtln.py`): every utterance "
              f"is decoded first with the unwarped front end; when its calibrated confidence is below {s.vtln_accept:g} "
              "(`speech.vtln_accept`) it is decoded again with the mel filter bank warped (pocketsphinx "
              "`warp_type inverse_linear`, `warp_params` = "
              f"{', '.join(f'{w:g}' for w in s.vtln_warps[1:])}; `speech.vtln_warps`) and the readings vote: each "
              "parsing grammar reading adds its calibrated confidence to its action frame, the frame with the "
              "largest total wins, its most confident reading is the hypothesis, and the confidence is the total "
              "divided by the number of warps decoded. The calibration itself is unchanged (fitted per decode "
              "without warping). `speech.vtln: off` is the old single decode (use min_confidence 0.5 with it).",
              "- Cepstral mean (`speech.cmn: session`, `assistant/speech/session.py`): the model normalises each "
              "utterance by a cepstral mean. With `utterance` (the old behaviour) it is the utterance's own "
              "(batch) mean; with `session` the recogniser carries it over the session, one mean per warp: the "
              "first utterance at a warp uses its own mean, every later one starts pocketsphinx's live CMN from "
              "the mean the previous utterance at that warp left. A command's own mean depends on its few words; "
              "the running mean is a steadier estimate of speaker and channel. `Recognizer.reset_session()` "
              "starts a new session (the evaluation and the calibration reset it per voice and hear each voice's "
              "commands in file order, then its out-of-grammar sentences; the typed text is never used).",
              "- Speech profiles (`speech.adaptation`, `assistant/speech/adapt.py`, `robot-assistant adapt`): the "
              "wheel's model adapted to its speakers from transcribed recordings with sphinxtrain. Each recording is "
              "conditioned as the recogniser conditions audio (VAD span, padding, noise floor), `sphinx_fe` computes "
              "the model's features (its feat.params), `bw` collects Baum-Welch statistics against the transcripts "
              "(the wheel keeps its mixture weights only as the quantised `sendump`; they are expanded to the float "
              "file bw reads, `assistant/speech/s3files.py`), and `map_adapt` moves each Gaussian mean towards its "
              "data in proportion to how much data it saw (MAP; the profile keeps only the means, the variances, "
              "mixture weights and transitions stay the wheel's). `--method mllr` writes one global MLLR transform "
              "of all means instead. pocketsphinx then loads the profile's `means` (or `mllr_matrix`) over the "
              "wheel model. Building a profile needs the Debian packages sphinxtrain, sphinxbase-utils and "
              "pocketsphinx (`make venv` installs them); using one needs only the wheel.",
              "- Words missing from cmudict get pronunciations from `assistant/speech/domain.dict`, "
              "plural and compound rules, or a letter-to-sound guess (never for the core vocabulary).",
              "- What was tuned on what: `tests/assistant/speech/tuning.yaml` (`python -m assistant.speech.tuneset`: "
              "120 seeded grammar samples that parse, none in commands.yaml, and 8 other out-of-grammar "
              "sentences) chose lm_discount, the lattice weights (lattice_lw, lattice_wip, lattice_filler), the "
              "calibration weights and min_confidence (the largest number of right executions on the tuning "
              "set with no more wrong and out-of-grammar executions than the old gate had there: 489 right / "
              "79 wrong / 3 out-of-grammar at 0.5 against 439 / 79 / 4). The confidence's feature set was "
              "picked from 5 candidates after looking at both the tuning and the test curves (the full set was "
              "best on both); two intermediate configurations were also scored on this command set. pad_ms, "
              "noise_db, lm_weight and posterior_scale are older choices made on subsets of this command set. "
              "VTLN was tuned on every third tuning sentence (40 commands + the 8 out-of-grammar sentences, 6 voices: "
              "240 commands), decoded at warps 0.88, 0.94, 1.0, 1.06 and 1.12; the warp grid, the selection rule, "
              "vtln_accept and min_confidence 0.3 were chosen there by the same rule as before (most right "
              "executions with no more wrong and out-of-grammar executions than the unwarped decode at 0.5: "
              "162 right / 28 wrong / 2 out-of-grammar). Right / wrong / out-of-grammar executions on that subset: "
              "one fixed warp 0.88 162 / 20 / 0, 0.94 170 / 24 / 4, 1.06 163 / 25 / 2, 1.12 159 / 27 / 1; the "
              "textbook choice of the warp whose first-best has the best acoustic log-likelihood per frame "
              "(5 warps) 166 / 26 / 2, the best grammar lattice path per frame 169 / 34 / 6, the most confident "
              "reading 176 / 41 / 6; the frame vote over 5 warps at 0.3 174 / 28 / 2, over 0.94 / 1 / 1.06 "
              "173 / 31 / 3, over 0.88 / 1 / 1.12 170 / 27 / 1 (kept: 3 decodes instead of 5), and with the "
              "first pass kept at confidence >= 0.9 still 170 / 27 / 1 while 35 % of the utterances need one "
              "decode only (>= 0.8: 170 / 30 / 1). The test command set was not decoded until these were fixed. "
              "Session CMN was chosen on the same subset, with its calibration refitted under it on the whole "
              "tuning set (`calibration_session.yaml`; in-sample, one unwarped decode: 489 right / 64 wrong / 0 "
              "out-of-grammar at 0.5 against 489 / 79 / 3 for the batch-mean calibration): with the 3-warp vote, "
              "right / wrong / out-of-grammar executions at 0.3 172 / 22 / 1 against 172 / 29 / 1 with "
              "`cmn: utterance` (both decoded in session order, 2.28 and 2.43 decodes per utterance), at 0.4 "
              "166 / 16 / 0 against 163 / 21 / 1, at 0.5 160 / 10 / 0 against 157 / 15 / 1 (fewer wrong "
              "executions at every threshold, the same or more right ones). min_confidence "
              "stays 0.3: the rule above on a 0.05 grid keeps 0.3 (0.25 executes 2 out-of-grammar sentences); on "
              "a 0.01 grid it would pick 0.27 (176 / 23 / 1), a step too fine for 240 commands, not taken. "
              "The test command set was decoded once with it, after these were fixed. "
              "Adaptation was chosen on the same subset (right / wrong / out-of-grammar executions at 0.3; "
              "unadapted 172 / 22 / 1), each profile adapted from 150 sentences per voice of a first "
              "prototype sample (seed 777): one global MLLR transform for all six voices 190 / 16 / 1; MAP for "
              "all six voices together, means, variances, mixture weights and transitions 232 / 4 / 0, means "
              "only 233 / 2 / 1; MAP means per voice (each voice enrolled alone) 237 / 1 / 0, kept. With the "
              "shipped adaptation sample (`ADAPT_SEED`) per-voice enrolment gives 231 / 5 / 0 there (en-us-170 "
              "38 / 1, en-us-140 38 / 1, en+m3-170 39 / 1, en+f3-140 38 / 2, en-gb-170 38 / 0, kal-170 40 / 0 "
              "of 40), so which 150 sentences a voice reads moves the result by a few commands. How much a "
              "speaker must read, per-voice MAP with the first n shipped adaptation sentences: n = 5 203 / 15 / 0, "
              "n = 20 231 / 5 / 0, n = 150 231 / 5 / 0; per-voice MLLR instead: n = 20 191 / 16 / 0, n = 150 "
              "189 / 17 / 0 (one transform of all means is too coarse for these voices). The test "
              "command set was decoded once with per-voice enrolment, after this choice (and again, with the "
              "same outcome, once the profile cache key also covered the audio conditioning).",
              "", "## Failures", ""]
    for r in results:
        bad = [t for t in r.trials if not t.correct]
        lines.append(f"### {r.voice.name}: {len(bad)} of {len(r.trials)}")
        lines += [f"- `{t.typed}` → `{t.heard.text}` (confidence {t.heard.confidence:.2f}"
                  f"{', asked' if t.heard.needs_confirmation else ''})" for t in bad]
        lines.append("")
    lines += CONVERSATION
    lines += LIMITS
    return "\n".join(lines) + "\n"
